/**
 * @file Tools/Module/Module.h
 *
 * MODULE declares the base class of a module:
 * @code
 * MODULE(MyProvider,
 * {,
 *   REQUIRES(FieldBall),      // const FieldBall& theFieldBall; its provider runs first
 *   USES(ObstacleModel),      // same member, no ordering constraint
 *   PROVIDES(MyRep),          // protected: virtual void update(MyRep&) = 0;
 *   DEFINES_PARAMETERS(       // or LOADS_PARAMETERS: read from myProvider.cfg on the search path
 *   {,
 *     (float)(1000.f) distance,
 *   }),
 * });
 * class MyProvider : public MyProviderBase { void update(MyRep& myRep) override; };
 * MAKE_MODULE(MyProvider, behaviorControl);
 * @endcode
 */

#pragma once

#include "Tools/Module/Blackboard.h"
#include "Tools/Module/EntryMacros.h"
#include <string>
#include <vector>

class ModuleBase
{
public:
  ENUM(Category,
  {,
    infrastructure,
    perception,
    communication,
    modeling,
    behaviorControl,
    sensing,
    motionControl,
  });

  /** One entry of a module's interface. */
  struct Info
  {
    enum Kind
    {
      required,
      used,
      provided,
      providedWithoutModify,
      modified,
    };
    Kind kind;
    const char* representation;
    void (*update)(ModuleBase& module, Streamable& representation); /**< For provided representations: calls update(X&). */
    Streamable& (*target)(Blackboard& blackboard); /**< For provided representations: the blackboard's X. */
  };

  ModuleBase() = default;
  ModuleBase& operator=(const ModuleBase&) = delete;
  virtual ~ModuleBase() = default;

  /** Host extension: called once per frame before the module's update methods. */
  virtual void beforeUpdates() {}

protected:
  /**
   * Host extension (whole-match snapshots, Docs/Snapshots.md): a module is copied with its copy
   * constructor while the copy's blackboard is current; the references of REQUIRES, USES and
   * MODIFIES are bound anew to that blackboard, everything else is copied member by member.
   */
  ModuleBase(const ModuleBase&) = default;
};

/** The static description of a module type, registered by MAKE_MODULE. */
struct ModuleDescriptor
{
  const char* name;
  ModuleBase::Category category;
  ModuleBase* (*create)();
  ModuleBase* (*copy)(const ModuleBase& module); /**< A copy on the current blackboard (MatchSnapshot). */
  void (*getModuleInfo)(std::vector<ModuleBase::Info>& info);
  void (*extraInfo)(std::vector<ModuleBase::Info>& info); /**< Optional (3rd argument of MAKE_MODULE). */

  /** All modules linked into this program, in registration order. */
  static std::vector<const ModuleDescriptor*>& all();
  /** A module by name or nullptr. */
  static const ModuleDescriptor* find(const std::string& name);
  /** The complete interface (static entries plus extra info). */
  std::vector<ModuleBase::Info> getInfo() const;
};

/** Registers a module type during static initialisation. */
struct ModuleRegistration
{
  ModuleRegistration(const ModuleDescriptor& descriptor);
};

/**
 * Reads parameters from "<lowerFirst(moduleName)>.cfg" (or fileName) on the configuration search
 * path, with an optional folder prefix such as "BehaviorControl/". A missing file, any error
 * in it or a value that breaks the rules registered for moduleName (Tools/Module/
 * ParameterRulesRegistry.h) throws ConfigError.
 */
void loadModuleParameters(Streamable& parameters, const char* moduleName, const char* fileName, const char* prefix = nullptr);

/** "LEDHandler" -> "ledHandler", "FieldBallProvider" -> "fieldBallProvider". */
std::string lowerFirstName(const std::string& name);

// Pass "update": the pure virtual update methods of provided representations.
#define MCSDA_PP_ENTRY_update_MCSDA_E_REQUIRES(X)
#define MCSDA_PP_ENTRY_update_MCSDA_E_USES(X)
#define MCSDA_PP_ENTRY_update_MCSDA_E_PROVIDES(X) virtual void update(X&) = 0;
#define MCSDA_PP_ENTRY_update_MCSDA_E_PROVIDES_WITHOUT_MODIFY(X) virtual void update(X&) = 0;
#define MCSDA_PP_ENTRY_update_MCSDA_E_DEFINES_PARAMETERS(...)
#define MCSDA_PP_ENTRY_update_MCSDA_E_LOADS_PARAMETERS(...)

// Pass "moduleInfo": the interface of the module.
#define MCSDA_PP_ENTRY_moduleInfo_MCSDA_E_REQUIRES(X) MCSDA_PP_ENTRY_dependencies_MCSDA_E_REQUIRES(X)
#define MCSDA_PP_ENTRY_moduleInfo_MCSDA_E_USES(X) MCSDA_PP_ENTRY_dependencies_MCSDA_E_USES(X)
#define MCSDA_PP_ENTRY_moduleInfo_MCSDA_E_PROVIDES(X) \
  info.push_back({ModuleBase::Info::provided, #X, [](ModuleBase& m, Streamable& r) { static_cast<ThisBase&>(m).update(static_cast<X&>(r)); }, \
    [](Blackboard& b) -> Streamable& { return b.alloc<X>(#X); }});
#define MCSDA_PP_ENTRY_moduleInfo_MCSDA_E_PROVIDES_WITHOUT_MODIFY(X) \
  info.push_back({ModuleBase::Info::providedWithoutModify, #X, [](ModuleBase& m, Streamable& r) { static_cast<ThisBase&>(m).update(static_cast<X&>(r)); }, \
    [](Blackboard& b) -> Streamable& { return b.alloc<X>(#X); }});
#define MCSDA_PP_ENTRY_moduleInfo_MCSDA_E_DEFINES_PARAMETERS(...)
#define MCSDA_PP_ENTRY_moduleInfo_MCSDA_E_LOADS_PARAMETERS(...)

#define MODULE(Name, header, ...) \
  namespace Name##Module \
  { \
    MCSDA_PP_PARAMETERS_STRUCT(__VA_ARGS__); \
  } \
  class Name##Base : public ModuleBase, public Name##Module::Parameters \
  { \
    using ThisBase = Name##Base; \
\
  public: \
    explicit Name##Base(const char* fileName = nullptr) \
    { \
      bool mcsdaLoadParameters = false; \
      MCSDA_PP_L1_FOR_EACH_BUT_LAST(MCSDA_PP_ENTRY, load, __VA_ARGS__) \
      if(mcsdaLoadParameters) \
        loadModuleParameters(static_cast<Name##Module::Parameters&>(*this), #Name, fileName); \
    } \
    /* A copy: the parameters copied, the references bound to the current blackboard by their initialisers. */ \
    Name##Base(const Name##Base& other) : ModuleBase(other), Name##Module::Parameters(other) {} \
    static void getModuleInfo(std::vector<ModuleBase::Info>& info) \
    { \
      static_cast<void>(info); \
      MCSDA_PP_L1_FOR_EACH_BUT_LAST(MCSDA_PP_ENTRY, moduleInfo, __VA_ARGS__) \
    } \
\
  protected: \
    MCSDA_PP_L1_FOR_EACH_BUT_LAST(MCSDA_PP_ENTRY, ref, __VA_ARGS__) \
    MCSDA_PP_L1_FOR_EACH_BUT_LAST(MCSDA_PP_ENTRY, update, __VA_ARGS__) \
  }

/** MAKE_MODULE(Name, category[, extraInfo]) registers a module in the .cpp file. */
#define MAKE_MODULE(...) MCSDA_PP_L1_CAT(MCSDA_PP_MAKE_MODULE_, MCSDA_PP_COUNT(__VA_ARGS__))(__VA_ARGS__)
#define MCSDA_PP_MAKE_MODULE_2(Name, category) MCSDA_PP_MAKE_MODULE_3(Name, category, nullptr)
#define MCSDA_PP_MAKE_MODULE_3(Name, category, extra) \
  static const ModuleDescriptor the##Name##Descriptor = {#Name, ModuleBase::category, []() -> ModuleBase* { return new Name; }, \
    [](const ModuleBase& module) -> ModuleBase* { return new Name(static_cast<const Name&>(module)); }, &Name::getModuleInfo, extra}; \
  static ModuleRegistration the##Name##Module(the##Name##Descriptor)
