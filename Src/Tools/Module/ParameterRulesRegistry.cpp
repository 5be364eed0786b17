/**
 * @file Tools/Module/ParameterRulesRegistry.cpp
 */

#include "ParameterRulesRegistry.h"
#include <unordered_map>

namespace
{
  std::unordered_map<std::string, ParameterRulesRegistration::Check>& registered()
  {
    static std::unordered_map<std::string, ParameterRulesRegistration::Check> checks;
    return checks;
  }
}

ParameterRulesRegistration::ParameterRulesRegistration(const char* name, Check check)
{
  registered()[name] = check;
}

ParameterRulesRegistration::Check ParameterRulesRegistration::find(const std::string& name)
{
  const auto entry = registered().find(name);
  return entry == registered().end() ? nullptr : entry->second;
}
