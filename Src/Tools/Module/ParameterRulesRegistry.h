/**
 * @file Tools/Module/ParameterRulesRegistry.h
 *
 * The ranges of the parameters of the host's modules, cards and skills: stated once in the .cpp
 * file of each and checked by loadModuleParameters right after it read the file, so that a value
 * out of range is a ConfigError "file:line: attribute 'x': <value> must be <rule>":
 * @code
 * MAKE_PARAMETER_RULES(BaselineDefenderCard, BaselineDefenderCardCard::Parameters, parameters, rules)
 * {
 *   rules.nonNegative("clearRadius", parameters.clearRadius);
 * }
 * @endcode
 * Not in B-Human: plugin modules and cards check their parameters themselves.
 */

#pragma once

#include "Tools/Streams/ParameterRules.h"
#include "Tools/Streams/Streamable.h"
#include <string>

class ParameterRulesRegistration
{
public:
  using Check = void (*)(const Streamable& parameters, ParameterRules& rules);

  /** Registers the rules of the module, card or skill `name` (its name as given to loadModuleParameters). */
  ParameterRulesRegistration(const char* name, Check check);

  /** The rules of a module, card or skill; nullptr if it has none. */
  static Check find(const std::string& name);
};

#define MAKE_PARAMETER_RULES(Name, ParametersType, parameters, rules) \
  static void check##Name##Parameters(const ParametersType& parameters, ParameterRules& rules); \
  static const ParameterRulesRegistration the##Name##ParameterRules(#Name, \
    [](const Streamable& mcsdaParameters, ParameterRules& mcsdaRules) { \
      if(const auto* mcsdaTyped = dynamic_cast<const ParametersType*>(&mcsdaParameters)) /* another type read under the name: not these rules' */ \
        check##Name##Parameters(*mcsdaTyped, mcsdaRules); \
    }); \
  static void check##Name##Parameters(const ParametersType& parameters, ParameterRules& rules)
