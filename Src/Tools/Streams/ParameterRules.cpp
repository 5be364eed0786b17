/**
 * @file Tools/Streams/ParameterRules.cpp
 */

#include "ParameterRules.h"
#include "Tools/Messages.h"
#include <cmath>
#include <cstdio>

void ParameterRules::positive(const std::string& attribute, double value)
{
  if(!(value > 0.))
    broken(attribute, value, "> 0");
}

void ParameterRules::nonNegative(const std::string& attribute, double value)
{
  if(!(value >= 0.))
    broken(attribute, value, ">= 0");
}

void ParameterRules::atLeast(const std::string& attribute, double value, double min)
{
  if(!(value >= min))
    broken(attribute, value, ">= " + format(min));
}

void ParameterRules::within(const std::string& attribute, double value, double min, double max)
{
  if(!(value >= min && value <= max))
    broken(attribute, value, "within [" + format(min) + ", " + format(max) + "]");
}

void ParameterRules::oneOf(const std::string& attribute, const std::string& value, const std::vector<std::string>& names)
{
  for(const std::string& name : names)
    if(value == name)
      return;
  std::string list;
  for(const std::string& name : names)
    list += (list.empty() ? "" : ", ") + name;
  report(attribute, "'" + Messages::cut(value) + "'", names.empty() ? "one of a list that is empty here" : "one of: " + list);
}

void ParameterRules::broken(const std::string& attribute, double value, const std::string& rule)
{
  report(attribute, written(attribute, value), rule);
}

void ParameterRules::check() const
{
  if(errors.empty())
    return;
  std::string message;
  for(const std::string& error : errors)
    message += (message.empty() ? "" : "\n") + error;
  throw ConfigError(message);
}

std::string ParameterRules::format(double value)
{
  if(std::isfinite(value) && value == std::floor(value) && std::abs(value) < 1e15)
    return std::to_string(static_cast<long long>(value));
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", value);
  return text;
}

void ParameterRules::report(const std::string& attribute, const std::string& value, const std::string& rule)
{
  const SimpleMap::Value* at = stream.find(attribute);
  const int line = at ? at->line : 1;
  errors.push_back(stream.fileName() + ":" + std::to_string(line) + ": attribute '" + attribute + "': " + value + " must be " + rule);
}

std::string ParameterRules::written(const std::string& attribute, double value) const
{
  const SimpleMap::Value* at = stream.find(attribute);
  return at && at->kind == SimpleMap::Value::literal ? Messages::cut(at->text) : format(value);
}
