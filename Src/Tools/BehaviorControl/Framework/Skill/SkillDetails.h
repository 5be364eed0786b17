/**
 * @file Tools/BehaviorControl/Framework/Skill/SkillDetails.h
 *
 * The macro passes behind SKILL_INTERFACE and SKILL_IMPLEMENTATION.
 */

#pragma once

#include "Tools/BehaviorControl/Framework/Skill/SkillRegistryBase.h"
#include "Tools/Module/EntryMacros.h"
#include <type_traits>

// A skill parameter is "(type) name" or "(type)(default) name".
#define MCSDA_PP_SKILL_PARAM_DECL(c, e) MCSDA_PP_FAPPLY(MCSDA_PP_SKILL_PARAM_DECL_I, (MCSDA_PP_FIELD_SPLIT(e)))
#define MCSDA_PP_SKILL_PARAM_DECL_I(type, rest) \
  MCSDA_PP_FIF(MCSDA_PP_IS_PAREN(rest)) \
  (MCSDA_PP_SKILL_PARAM_DECL_DEFAULT, MCSDA_PP_SKILL_PARAM_DECL_PLAIN)(type, rest)
#define MCSDA_PP_SKILL_PARAM_DECL_PLAIN(type, rest) MCSDA_PP_FUNWRAP type rest
#define MCSDA_PP_SKILL_PARAM_DECL_DEFAULT(type, rest) \
  MCSDA_PP_FAPPLY2(MCSDA_PP_SKILL_PARAM_DECL_DEFAULT_I, (type, MCSDA_PP_FIELD_INIT_SPLIT rest))
#define MCSDA_PP_SKILL_PARAM_DECL_DEFAULT_I(type, value, name) MCSDA_PP_FUNWRAP type name = MCSDA_PP_FUNWRAP value
#define MCSDA_PP_SKILL_PARAM_MEMBER(c, e) MCSDA_PP_FAPPLY(MCSDA_PP_SKILL_PARAM_MEMBER_I, (MCSDA_PP_FIELD_SPLIT(e)))
#define MCSDA_PP_SKILL_PARAM_MEMBER_I(type, rest) std::decay_t<MCSDA_PP_FUNWRAP type> MCSDA_PP_FIELD_NAME_I(type, rest){};
#define MCSDA_PP_SKILL_PARAM_NAME(c, e) MCSDA_PP_FIELD_NAME(e)

/** The interface's copy for another registry (MatchSnapshot). */
#define MCSDA_PP_SKILL_INTERFACE_COPY(Name) \
  std::unique_ptr<SkillInterfaceBase> copyFor(SkillRegistry& registry) const override \
  { \
    auto copy = std::make_unique<Name##Skill>(skillName, registry); \
    copy->copyStateFrom(*this); \
    return copy; \
  }

#define MCSDA_PP_SKILL_INTERFACE_0(Name) \
  struct Name \
  {}; \
  class Name##Skill : public SkillInterfaceOf<Name> \
  { \
  public: \
    using SkillInterfaceOf<Name>::SkillInterfaceOf; \
    MCSDA_PP_SKILL_INTERFACE_COPY(Name) \
    void operator()() { call(Name{}); } \
  }

#define MCSDA_PP_SKILL_INTERFACE_1(Name, ...) \
  struct Name \
  { \
    MCSDA_PP_L1_FOR_EACH(MCSDA_PP_SKILL_PARAM_MEMBER, ~, __VA_ARGS__) \
  }; \
  class Name##Skill : public SkillInterfaceOf<Name> \
  { \
  public: \
    using SkillInterfaceOf<Name>::SkillInterfaceOf; \
    MCSDA_PP_SKILL_INTERFACE_COPY(Name) \
    void operator()(MCSDA_PP_L1_FOR_EACH_COMMA(MCSDA_PP_SKILL_PARAM_DECL, ~, __VA_ARGS__)) \
    { \
      call(Name{MCSDA_PP_L1_FOR_EACH_COMMA(MCSDA_PP_SKILL_PARAM_NAME, ~, __VA_ARGS__)}); \
    } \
  }

// Passes of SKILL_IMPLEMENTATION.
#define MCSDA_PP_ENTRY_implBase_MCSDA_E_IMPLEMENTS(X) , public SkillImplementationOf<Skills::X>
#define MCSDA_PP_ENTRY_implBase_MCSDA_E_REQUIRES(X)
#define MCSDA_PP_ENTRY_implBase_MCSDA_E_USES(X)
#define MCSDA_PP_ENTRY_implBase_MCSDA_E_MODIFIES(X)
#define MCSDA_PP_ENTRY_implBase_MCSDA_E_CALLS(X)
#define MCSDA_PP_ENTRY_implBase_MCSDA_E_DEFINES_PARAMETERS(...)
#define MCSDA_PP_ENTRY_implBase_MCSDA_E_LOADS_PARAMETERS(...)

#define MCSDA_PP_ENTRY_implType_MCSDA_E_IMPLEMENTS(X) using X = Skills::X;
#define MCSDA_PP_ENTRY_implType_MCSDA_E_REQUIRES(X)
#define MCSDA_PP_ENTRY_implType_MCSDA_E_USES(X)
#define MCSDA_PP_ENTRY_implType_MCSDA_E_MODIFIES(X)
#define MCSDA_PP_ENTRY_implType_MCSDA_E_CALLS(X)
#define MCSDA_PP_ENTRY_implType_MCSDA_E_DEFINES_PARAMETERS(...)
#define MCSDA_PP_ENTRY_implType_MCSDA_E_LOADS_PARAMETERS(...)

#define MCSDA_PP_ENTRY_implements_MCSDA_E_IMPLEMENTS(X) skills.push_back({#X});
#define MCSDA_PP_ENTRY_implements_MCSDA_E_REQUIRES(X)
#define MCSDA_PP_ENTRY_implements_MCSDA_E_USES(X)
#define MCSDA_PP_ENTRY_implements_MCSDA_E_MODIFIES(X)
#define MCSDA_PP_ENTRY_implements_MCSDA_E_CALLS(X)
#define MCSDA_PP_ENTRY_implements_MCSDA_E_DEFINES_PARAMETERS(...)
#define MCSDA_PP_ENTRY_implements_MCSDA_E_LOADS_PARAMETERS(...)

#define MCSDA_PP_ENTRY_load_MCSDA_E_IMPLEMENTS(X)
