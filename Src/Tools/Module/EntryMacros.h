/**
 * @file Tools/Module/EntryMacros.h
 *
 * The entries of MODULE, CARD and SKILL_IMPLEMENTATION (REQUIRES, USES, PROVIDES, CALLS, ...).
 * Each entry expands to a tagged tuple; every macro form then makes several passes over its
 * entries, and each pass maps each tag to the code it needs (a member, an info record, ...).
 * A tag that a form does not allow leaves an undefined name behind, so the compiler rejects it.
 */

#pragma once

#include "Tools/Streams/AutoStreamable.h"

#define REQUIRES(...) (MCSDA_E_REQUIRES, __VA_ARGS__)
#define USES(...) (MCSDA_E_USES, __VA_ARGS__)
#define PROVIDES(...) (MCSDA_E_PROVIDES, __VA_ARGS__)
#define PROVIDES_WITHOUT_MODIFY(...) (MCSDA_E_PROVIDES_WITHOUT_MODIFY, __VA_ARGS__)
#define DEFINES_PARAMETERS(...) (MCSDA_E_DEFINES_PARAMETERS, __VA_ARGS__)
#define LOADS_PARAMETERS(...) (MCSDA_E_LOADS_PARAMETERS, __VA_ARGS__)
#define CALLS(...) (MCSDA_E_CALLS, __VA_ARGS__)
#define MODIFIES(...) (MCSDA_E_MODIFIES, __VA_ARGS__)
#define IMPLEMENTS(...) (MCSDA_E_IMPLEMENTS, __VA_ARGS__)

#define MCSDA_PP_UNPAREN(...) __VA_ARGS__
/** Applies pass "pass" to one entry: MCSDA_PP_ENTRY_<pass>_<tag>(arguments). */
#define MCSDA_PP_ENTRY(pass, entry) MCSDA_PP_APPLY2(MCSDA_PP_ENTRY_I, (pass, MCSDA_PP_UNPAREN entry))
#define MCSDA_PP_ENTRY_I(pass, tag, ...) MCSDA_PP_ENTRY_##pass##_##tag(__VA_ARGS__)

// Passes shared by all forms: parameter fields and their streaming.
#define MCSDA_PP_ENTRY_paramDecl_MCSDA_E_REQUIRES(X)
#define MCSDA_PP_ENTRY_paramDecl_MCSDA_E_USES(X)
#define MCSDA_PP_ENTRY_paramDecl_MCSDA_E_PROVIDES(X)
#define MCSDA_PP_ENTRY_paramDecl_MCSDA_E_PROVIDES_WITHOUT_MODIFY(X)
#define MCSDA_PP_ENTRY_paramDecl_MCSDA_E_CALLS(X)
#define MCSDA_PP_ENTRY_paramDecl_MCSDA_E_MODIFIES(X)
#define MCSDA_PP_ENTRY_paramDecl_MCSDA_E_IMPLEMENTS(X)
#define MCSDA_PP_ENTRY_paramDecl_MCSDA_E_DEFINES_PARAMETERS(header, ...) MCSDA_PP_L2_FOR_EACH_BUT_LAST(MCSDA_PP_FIELD_DECL, ~, __VA_ARGS__)
#define MCSDA_PP_ENTRY_paramDecl_MCSDA_E_LOADS_PARAMETERS(header, ...) MCSDA_PP_L2_FOR_EACH_BUT_LAST(MCSDA_PP_FIELD_DECL, ~, __VA_ARGS__)

#define MCSDA_PP_ENTRY_paramStream_MCSDA_E_REQUIRES(X)
#define MCSDA_PP_ENTRY_paramStream_MCSDA_E_USES(X)
#define MCSDA_PP_ENTRY_paramStream_MCSDA_E_PROVIDES(X)
#define MCSDA_PP_ENTRY_paramStream_MCSDA_E_PROVIDES_WITHOUT_MODIFY(X)
#define MCSDA_PP_ENTRY_paramStream_MCSDA_E_CALLS(X)
#define MCSDA_PP_ENTRY_paramStream_MCSDA_E_MODIFIES(X)
#define MCSDA_PP_ENTRY_paramStream_MCSDA_E_IMPLEMENTS(X)
#define MCSDA_PP_ENTRY_paramStream_MCSDA_E_DEFINES_PARAMETERS(header, ...) MCSDA_PP_L2_FOR_EACH_BUT_LAST(MCSDA_PP_FIELD_STREAM, ~, __VA_ARGS__)
#define MCSDA_PP_ENTRY_paramStream_MCSDA_E_LOADS_PARAMETERS(header, ...) MCSDA_PP_L2_FOR_EACH_BUT_LAST(MCSDA_PP_FIELD_STREAM, ~, __VA_ARGS__)

/** The parameter struct of a module, card or skill implementation (empty if it has no parameters). */
#define MCSDA_PP_PARAMETERS_STRUCT(...) \
  struct Parameters : public Streamable \
  { \
    MCSDA_PP_L1_FOR_EACH_BUT_LAST(MCSDA_PP_ENTRY, paramDecl, __VA_ARGS__) \
    void serialize(In* in, Out* out) override \
    { \
      static_cast<void>(in); \
      static_cast<void>(out); \
      MCSDA_PP_L1_FOR_EACH_BUT_LAST(MCSDA_PP_ENTRY, paramStream, __VA_ARGS__) \
    } \
  }

// Pass "load": reading the parameter file (with LOADS_PARAMETERS only). Expects "loadParameters(const char*)" in scope.
#define MCSDA_PP_ENTRY_load_MCSDA_E_REQUIRES(X)
#define MCSDA_PP_ENTRY_load_MCSDA_E_USES(X)
#define MCSDA_PP_ENTRY_load_MCSDA_E_PROVIDES(X)
#define MCSDA_PP_ENTRY_load_MCSDA_E_PROVIDES_WITHOUT_MODIFY(X)
#define MCSDA_PP_ENTRY_load_MCSDA_E_CALLS(X)
#define MCSDA_PP_ENTRY_load_MCSDA_E_MODIFIES(X)
#define MCSDA_PP_ENTRY_load_MCSDA_E_IMPLEMENTS(X)
#define MCSDA_PP_ENTRY_load_MCSDA_E_DEFINES_PARAMETERS(...)
#define MCSDA_PP_ENTRY_load_MCSDA_E_LOADS_PARAMETERS(...) mcsdaLoadParameters = true;

// Pass "ref": references to representations on the current blackboard.
#define MCSDA_PP_ENTRY_ref_MCSDA_E_REQUIRES(X) const X& the##X = Blackboard::getInstance().alloc<X>(#X);
#define MCSDA_PP_ENTRY_ref_MCSDA_E_USES(X) const X& the##X = Blackboard::getInstance().alloc<X>(#X);
#define MCSDA_PP_ENTRY_ref_MCSDA_E_MODIFIES(X) X& the##X = Blackboard::getInstance().alloc<X>(#X);
#define MCSDA_PP_ENTRY_ref_MCSDA_E_PROVIDES(X)
#define MCSDA_PP_ENTRY_ref_MCSDA_E_PROVIDES_WITHOUT_MODIFY(X)
#define MCSDA_PP_ENTRY_ref_MCSDA_E_DEFINES_PARAMETERS(...)
#define MCSDA_PP_ENTRY_ref_MCSDA_E_LOADS_PARAMETERS(...)

// Pass "dependencies": the representations read (for the ordering of the module graph).
#define MCSDA_PP_ENTRY_dependencies_MCSDA_E_REQUIRES(X) info.push_back({ModuleBase::Info::required, #X, nullptr, nullptr});
#define MCSDA_PP_ENTRY_dependencies_MCSDA_E_USES(X) info.push_back({ModuleBase::Info::used, #X, nullptr, nullptr});
#define MCSDA_PP_ENTRY_dependencies_MCSDA_E_MODIFIES(X) info.push_back({ModuleBase::Info::modified, #X, nullptr, nullptr});
#define MCSDA_PP_ENTRY_dependencies_MCSDA_E_DEFINES_PARAMETERS(...)
#define MCSDA_PP_ENTRY_dependencies_MCSDA_E_LOADS_PARAMETERS(...)
#define MCSDA_PP_ENTRY_dependencies_MCSDA_E_CALLS(X)
#define MCSDA_PP_ENTRY_dependencies_MCSDA_E_IMPLEMENTS(X)

// Pass "ref" for skills: CALLS(X) gives Skills::XSkill& theXSkill; IMPLEMENTS adds nothing here.
#define MCSDA_PP_ENTRY_ref_MCSDA_E_CALLS(X) Skills::X##Skill& the##X##Skill = SkillRegistry::theInstance->getSkill<Skills::X##Skill>(#X);
#define MCSDA_PP_ENTRY_ref_MCSDA_E_IMPLEMENTS(X)
