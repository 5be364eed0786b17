/**
 * @file Tools/BehaviorControl/Framework/Skill/Skill.h
 *
 * Skills in the form of B-Human 2021:
 * @code
 * namespace Skills { SKILL_INTERFACE(Stand, (bool)(false) high); }   // Skills::Stand, Skills::StandSkill
 *
 * SKILL_IMPLEMENTATION(StandImpl,
 * {,
 *   IMPLEMENTS(Stand),           // using Stand = Skills::Stand;
 *   REQUIRES(MotionInfo),
 *   MODIFIES(MotionRequest),     // MotionRequest& theMotionRequest
 *   CALLS(LookForward),          // Skills::LookForwardSkill& theLookForwardSkill
 * });
 * class StandImpl : public StandImplBase { void execute(const Stand& p) override; };
 * MAKE_SKILL_IMPLEMENTATION(StandImpl);
 * @endcode
 * A card or skill with CALLS(Stand) calls theStandSkill(true) and may ask theStandSkill.isDone().
 */

#pragma once

#include "Tools/BehaviorControl/Framework/Skill/SkillDetails.h"

/** SKILL_INTERFACE(Name) or SKILL_INTERFACE(Name, (type) p1, (type)(default) p2, ...), inside namespace Skills. */
#define SKILL_INTERFACE(...) MCSDA_PP_L1_CAT(MCSDA_PP_SKILL_INTERFACE_, MCSDA_PP_IS_MANY(__VA_ARGS__))(__VA_ARGS__)

#define SKILL_IMPLEMENTATION(Name, header, ...) \
  namespace Name##Skill \
  { \
    MCSDA_PP_PARAMETERS_STRUCT(__VA_ARGS__); \
  } \
  class Name##Base : public Name##Skill::Parameters, public SkillImplementationBase MCSDA_PP_L1_FOR_EACH_BUT_LAST(MCSDA_PP_ENTRY, implBase, __VA_ARGS__) \
  { \
  public: \
    MCSDA_PP_L1_FOR_EACH_BUT_LAST(MCSDA_PP_ENTRY, implType, __VA_ARGS__) \
    Name##Base() : SkillImplementationBase(#Name) \
    { \
      bool mcsdaLoadParameters = false; \
      MCSDA_PP_L1_FOR_EACH_BUT_LAST(MCSDA_PP_ENTRY, load, __VA_ARGS__) \
      if(mcsdaLoadParameters) \
        loadModuleParameters(static_cast<Name##Skill::Parameters&>(*this), #Name, nullptr, "BehaviorControl/"); \
    } \
    /* A copy: the parameters copied, the references bound to the current blackboard and skill registry by their initialisers. */ \
    Name##Base(const Name##Base& other) : Name##Skill::Parameters(other), SkillImplementationBase(other) {} \
    static void getSkillInfo(std::vector<ModuleBase::Info>& info) \
    { \
      static_cast<void>(info); \
      MCSDA_PP_L1_FOR_EACH_BUT_LAST(MCSDA_PP_ENTRY, dependencies, __VA_ARGS__) \
    } \
    static void getImplements(std::vector<SkillImplementsEntry>& skills) \
    { \
      MCSDA_PP_L1_FOR_EACH_BUT_LAST(MCSDA_PP_ENTRY, implements, __VA_ARGS__) \
    } \
\
  protected: \
    MCSDA_PP_L1_FOR_EACH_BUT_LAST(MCSDA_PP_ENTRY, ref, __VA_ARGS__) \
  }

#define MAKE_SKILL_IMPLEMENTATION(Name) \
  static const SkillImplementationDescriptor the##Name##Descriptor = {#Name, []() -> SkillImplementationBase* { return new Name; }, \
    [](const SkillImplementationBase& implementation) -> SkillImplementationBase* { return new Name(static_cast<const Name&>(implementation)); }, &Name::getSkillInfo, &Name::getImplements}; \
  static SkillImplementationRegistration the##Name##Registration(the##Name##Descriptor)
