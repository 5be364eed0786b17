/**
 * @file Tools/BehaviorControl/Framework/Card/Card.h
 *
 * Cards in the form of B-Human 2021:
 * @code
 * CARD(MyDefenderCard,
 * {,
 *   CALLS(Activity),          // Skills::ActivitySkill& theActivitySkill
 *   REQUIRES(FieldBall),      // const FieldBall& theFieldBall (added to BehaviorControl's requirements)
 *   USES(TeamData),           // same member, no requirement
 *   DEFINES_PARAMETERS(       // or LOADS_PARAMETERS: BehaviorControl/myDefenderCard.cfg
 *   {,
 *     (float)(1000.f) distanceToGoal,
 *   }),
 * });
 * class MyDefenderCard : public MyDefenderCardBase { bool preconditions() const override; ... };
 * MAKE_CARD(MyDefenderCard);
 * @endcode
 */

#pragma once

#include "Tools/BehaviorControl/Framework/Card/CardRegistryBase.h"
#include "Tools/BehaviorControl/Framework/Skill/SkillRegistryBase.h"
#include "Tools/Module/EntryMacros.h"

/** The base of all behaviour cards. */
class Card : public CardBase
{
public:
  using CardBase::CardBase;

protected:
  /** Names the current state of the card in the activation graph. */
  void setState(const char* state) { setCardState(state); }
};

/** The cards of one robot (all types registered with MAKE_CARD). */
class CardRegistry : public CardRegistryOf<CardRegistry>
{};

#define MCSDA_PP_CARD(Name, CardClass, folder, ...) \
  namespace Name##Card \
  { \
    MCSDA_PP_PARAMETERS_STRUCT(__VA_ARGS__); \
  } \
  class Name##Base : public Name##Card::Parameters, protected CardClass \
  { \
  public: \
    Name##Base() : CardClass(#Name) \
    { \
      bool mcsdaLoadParameters = false; \
      MCSDA_PP_L1_FOR_EACH_BUT_LAST(MCSDA_PP_ENTRY, load, __VA_ARGS__) \
      if(mcsdaLoadParameters) \
        loadModuleParameters(static_cast<Name##Card::Parameters&>(*this), #Name, nullptr, folder); \
    } \
    /* A copy: the parameters copied, the references bound to the current blackboard and skill registry by their initialisers. */ \
    Name##Base(const Name##Base& other) : Name##Card::Parameters(other), CardClass(other) {} \
    static void getCardInfo(std::vector<ModuleBase::Info>& info) \
    { \
      static_cast<void>(info); \
      MCSDA_PP_L1_FOR_EACH_BUT_LAST(MCSDA_PP_ENTRY, dependencies, __VA_ARGS__) \
    } \
    template<typename T> static CardBase* mcsdaCreate() { return new T; } \
    template<typename T> static CardBase* mcsdaCopy(const CardBase& card) { return new T(static_cast<const T&>(static_cast<const Name##Base&>(card))); } \
\
  protected: \
    MCSDA_PP_L1_FOR_EACH_BUT_LAST(MCSDA_PP_ENTRY, ref, __VA_ARGS__) \
  }

#define CARD(Name, header, ...) MCSDA_PP_CARD(Name, Card, "BehaviorControl/", __VA_ARGS__)

#define MAKE_CARD(Name) \
  static const CardDescriptor the##Name##Descriptor = {#Name, &Name::mcsdaCreate<Name>, &Name::mcsdaCopy<Name>, &Name::getCardInfo}; \
  static CardRegistry::Registration the##Name(the##Name##Descriptor)
