/**
 * @file Tools/BehaviorControl/Framework/Card/CardRegistryBase.h
 *
 * The cards of one robot. A registry creates every registered card type at construction (as
 * B-Human does: all cards, in a deck or not), counts frames and records which cards were played.
 */

#pragma once

#include "Tools/BehaviorControl/Framework/Card/CardBase.h"
#include "Tools/Module/Module.h"
#include <atomic>
#include <memory>
#include <string>
#include <vector>

/** The static description of a card type, registered by MAKE_CARD or MAKE_TEAM_CARD. */
struct CardDescriptor
{
  const char* name;
  CardBase* (*create)();
  CardBase* (*copy)(const CardBase& card); /**< A copy on the current blackboard and skill registry (MatchSnapshot). */
  void (*getInfo)(std::vector<ModuleBase::Info>& info);
};

/** One entry of the activation graph: a card played in this frame, with its depth and state. */
struct CardActivation
{
  const char* card;
  int depth;
  const char* state;
};

class CardRegistryBase
{
public:
  CardRegistryBase() : id(nextId()) {}
  virtual ~CardRegistryBase() = default;
  CardRegistryBase& operator=(const CardRegistryBase&) = delete;

  /** A card by name, or nullptr. */
  CardBase* getCard(const std::string& name) const;

  /** Starts a frame: counts it, sets its time and calls every card's preProcess() that is overridden. */
  void preProcess(unsigned time);
  /** Ends a frame: calls every card's postProcess() that is overridden. */
  void postProcess();

  const unsigned long long id; /**< Unique among all registries ever created (decks cache their cards per registry). */
  unsigned currentFrameTime = 0; /**< The time of the current frame (ms). */
  unsigned frame = 0; /**< Frames started so far. */
  std::vector<CardActivation> activations; /**< The cards played in this frame, in calling order. */

private:
  static unsigned long long nextId()
  {
    static std::atomic<unsigned long long> counter{0};
    return ++counter;
  }

protected:
  /** Host extension (whole-match snapshots): the frame counters copied, no cards yet (see copyCards), an id of its own. */
  CardRegistryBase(const CardRegistryBase& other) : id(nextId()), currentFrameTime(other.currentFrameTime), frame(other.frame), activations(other.activations), depth(other.depth)
  {}

  /** Creates the cards (to be called by the derived registry once it is current). */
  void createCards(const std::vector<const CardDescriptor*>& descriptors);
  /** Copies the cards of another registry (to be called by the derived registry once it is current). */
  void copyCards(const CardRegistryBase& other);

private:
  friend class CardBase;
  std::vector<std::unique_ptr<CardBase>> cards;
  std::vector<const CardDescriptor*> cardTypes; /**< The descriptor of each card. */
  std::vector<CardBase*> preProcessing; /**< The cards that override preProcess(). */
  std::vector<CardBase*> postProcessing; /**< The cards that override postProcess(). */
  int depth = 0;

  /** Fills preProcessing and postProcessing from cards. */
  void findFrameHooks();
};

/**
 * A registry for one kind of card (cards or team cards): its own list of card types and a
 * thread-local current instance, as in CardRegistry::theInstance->currentFrameTime.
 */
template<typename Derived> class CardRegistryOf : public CardRegistryBase
{
public:
  /** The registry of the robot whose behaviour is built or executed on this thread. */
  static inline thread_local Derived* theInstance = nullptr;

  /** Makes a registry current for the lifetime of the scope. */
  class Scope
  {
  public:
    explicit Scope(Derived& registry) : previous(theInstance) { theInstance = &registry; }
    ~Scope() { theInstance = previous; }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

  private:
    Derived* previous;
  };

  /** Creates every registered card of this kind. */
  CardRegistryOf()
  {
    Scope scope(static_cast<Derived&>(*this));
    createCards(descriptors());
  }

  /** A copy of another registry, every card copied (while the copy's blackboard and skill registry are current). */
  CardRegistryOf(const CardRegistryOf& other) : CardRegistryBase(other)
  {
    Scope scope(static_cast<Derived&>(*this));
    copyCards(other);
  }

  /** All card types of this kind linked into the program. */
  static std::vector<const CardDescriptor*>& descriptors()
  {
    static std::vector<const CardDescriptor*> all;
    return all;
  }

  /** Whether a card type of this name exists. */
  static bool isKnown(const std::string& name)
  {
    for(const CardDescriptor* descriptor : descriptors())
      if(name == descriptor->name)
        return true;
    return false;
  }

  /** The names of all card types, comma separated. */
  static std::string listOfNames()
  {
    std::string names;
    for(const CardDescriptor* descriptor : descriptors())
      names += (names.empty() ? "" : ", ") + std::string(descriptor->name);
    return names;
  }

  /** The representations that all cards require (for the module graph). */
  static void collectInfo(std::vector<ModuleBase::Info>& info)
  {
    for(const CardDescriptor* descriptor : descriptors())
      descriptor->getInfo(info);
  }

  /** Registers a card type during static initialisation (MAKE_CARD). */
  struct Registration
  {
    Registration(const CardDescriptor& descriptor) { descriptors().push_back(&descriptor); }
  };
};
