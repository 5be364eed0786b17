/**
 * @file Tools/BehaviorControl/Framework/Skill/SkillRegistryBase.h
 *
 * The run-time side of skills: interfaces (what a card calls, theXSkill(args)), implementations
 * (SKILL_IMPLEMENTATION classes) and the per-robot registry that creates every implementation,
 * links each called interface to its implementation and counts behaviour frames.
 */

#pragma once

#include "Tools/Module/Module.h"
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <typeindex>
#include <vector>

class SkillRegistry;

/** Common part of every skill implementation. */
class SkillImplementationBase
{
public:
  explicit SkillImplementationBase(const char* name) : implementationName(name) {}
  virtual ~SkillImplementationBase() = default;
  SkillImplementationBase& operator=(const SkillImplementationBase&) = delete;

  /** Called for every implementation before and after each behaviour frame. */
  virtual void preProcess() {}
  virtual void postProcess() {}

  const char* const implementationName;

protected:
  /** Host extension (whole-match snapshots): a copy, which the copying registry then owns. */
  SkillImplementationBase(const SkillImplementationBase& other) : implementationName(other.implementationName) {}
};

/** The part of an implementation that serves one skill interface with parameters P. */
template<typename P> class SkillImplementationOf
{
public:
  virtual ~SkillImplementationOf() = default;
  virtual void execute(const P& p) = 0;
  virtual bool isDone(const P&) const { return false; }
  virtual bool isAborted(const P&) const { return false; }
  /** Called before execute when the skill was not executed in the previous frame. */
  virtual void reset(const P&) {}
  virtual void preProcess(const P&) {}
  virtual void postProcess(const P&) {}
};

/** Common part of every skill interface object. */
class SkillInterfaceBase
{
public:
  SkillInterfaceBase(const std::string& name, SkillRegistry& registry) : skillName(name), registry(registry) {}
  virtual ~SkillInterfaceBase() = default;
  SkillInterfaceBase(const SkillInterfaceBase&) = delete;
  SkillInterfaceBase& operator=(const SkillInterfaceBase&) = delete;

  virtual bool hasImplementation() const = 0;
  /** Links the implementation (nullptr if it does not implement this interface). */
  virtual bool link(SkillImplementationBase& implementation) = 0;
  /** Host extension (whole-match snapshots): a copy of this interface and its state for another registry (not linked yet). */
  virtual std::unique_ptr<SkillInterfaceBase> copyFor(SkillRegistry& registry) const = 0;

  const std::string skillName;

protected:
  SkillRegistry& registry;
  unsigned lastFrame = 0; /**< The frame in which the skill was executed last (0: never). */

  /** Whether the skill was executed neither in this nor in the previous frame. */
  bool needsReset() const;
  void markExecuted();
};

/** The interface object of a skill with parameters P; the generated XSkill adds operator(). */
template<typename P> class SkillInterfaceOf : public SkillInterfaceBase
{
public:
  using SkillInterfaceBase::SkillInterfaceBase;

  bool hasImplementation() const override { return implementation != nullptr; }
  bool link(SkillImplementationBase& candidate) override
  {
    implementation = dynamic_cast<SkillImplementationOf<P>*>(&candidate);
    return implementation != nullptr;
  }

  /** Whether the implementation says that the last call is done. */
  /** The state of another interface of this skill: when it ran last, with which parameters. */
  void copyStateFrom(const SkillInterfaceOf& other)
  {
    lastFrame = other.lastFrame;
    lastParameters = other.lastParameters;
  }

  bool isDone() const { return implementation && lastFrame && implementation->isDone(lastParameters); }
  bool isAborted() const { return implementation && lastFrame && implementation->isAborted(lastParameters); }

protected:
  void call(const P& p)
  {
    if(!implementation)
      throw std::logic_error("skill '" + skillName + "' is called but has no implementation");
    if(needsReset())
      implementation->reset(p);
    markExecuted();
    lastParameters = p;
    implementation->preProcess(p);
    implementation->execute(p);
    implementation->postProcess(p);
  }

private:
  SkillImplementationOf<P>* implementation = nullptr;
  P lastParameters;
};

/** A link between an implementation type and an interface it implements. */
struct SkillImplementsEntry
{
  const char* skill;
};

/** The static description of a skill implementation, registered by MAKE_SKILL_IMPLEMENTATION. */
struct SkillImplementationDescriptor
{
  const char* name;
  SkillImplementationBase* (*create)();
  SkillImplementationBase* (*copy)(const SkillImplementationBase& implementation); /**< A copy on the current blackboard and registry (MatchSnapshot). */
  void (*getInfo)(std::vector<ModuleBase::Info>& info); /**< Representations it requires, uses and modifies. */
  void (*getImplements)(std::vector<SkillImplementsEntry>& skills);

  static std::vector<const SkillImplementationDescriptor*>& all();
};

struct SkillImplementationRegistration
{
  SkillImplementationRegistration(const SkillImplementationDescriptor& descriptor);
};

/**
 * The skills of one robot. Constructing it creates every registered implementation; interfaces
 * are created when somebody calls them (CALLS) and are linked to their implementation. Where
 * an interface has several implementations, skills.cfg chooses one.
 */
class SkillRegistry
{
public:
  /** The registry of the robot whose behaviour is built or executed on this thread. */
  static thread_local SkillRegistry* theInstance;

  /** Makes a registry current for the lifetime of the scope. */
  class Scope
  {
  public:
    explicit Scope(SkillRegistry& registry) : previous(theInstance) { theInstance = &registry; }
    ~Scope() { theInstance = previous; }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

  private:
    SkillRegistry* previous;
  };

  /**
   * @param chosenImplementations From skills.cfg: interface name -> implementation name.
   * @param source Name of skills.cfg for error messages.
   */
  SkillRegistry(const std::map<std::string, std::string>& chosenImplementations, const std::string& source);
  /** Host extension (whole-match snapshots): a copy of every interface and implementation, made while the copy's blackboard is current. */
  SkillRegistry(const SkillRegistry& other);
  SkillRegistry& operator=(const SkillRegistry&) = delete;
  ~SkillRegistry();

  /** The interface object of a skill (created and linked on first use). */
  template<typename T> T& getSkill(const char* name)
  {
    auto i = interfaces.find(name);
    if(i == interfaces.end())
    {
      i = interfaces.emplace(name, std::make_unique<T>(name, *this)).first;
      linkInterface(*i->second);
    }
    T* skill = dynamic_cast<T*>(i->second.get());
    if(!skill)
      throw std::logic_error(std::string("skill '") + name + "' is used with two different types");
    return *skill;
  }

  /** Throws std::runtime_error naming every called skill that has no implementation. */
  void checkImplemented() const;

  /** Starts a behaviour frame (calls every implementation's preProcess() that is overridden). */
  void preProcess(unsigned time);
  /** Ends a behaviour frame (calls every implementation's postProcess() that is overridden). */
  void postProcess();

  unsigned frame = 0; /**< Behaviour frames started so far. */
  unsigned currentFrameTime = 0; /**< The time of the current frame (ms). */

  /** The representations that all implementations require (for the module graph). */
  static void collectInfo(std::vector<ModuleBase::Info>& info);

private:
  std::vector<std::unique_ptr<SkillImplementationBase>> implementations;
  std::vector<const SkillImplementationDescriptor*> implementationTypes; /**< The descriptor of each implementation. */
  std::map<std::string, SkillImplementationBase*> implementationOf; /**< Interface name -> chosen implementation. */
  std::map<std::string, std::unique_ptr<SkillInterfaceBase>> interfaces;
  std::vector<SkillImplementationBase*> preProcessing; /**< The implementations that override preProcess(). */
  std::vector<SkillImplementationBase*> postProcessing; /**< The implementations that override postProcess(). */

  void linkInterface(SkillInterfaceBase& skill);
  /** Fills preProcessing and postProcessing from implementations. */
  void findFrameHooks();
};
