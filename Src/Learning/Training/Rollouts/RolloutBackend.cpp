/**
 * @file Learning/Training/Rollouts/RolloutBackend.cpp
 */

#include "RolloutBackend.h"
#include "Platform/File.h"
#include "Tools/Messages.h"
#include <map>
#include <stdexcept>

namespace
{
  struct Entry
  {
    std::string summary;
    RolloutBackends::Factory factory;
  };

  std::map<std::string, Entry>& registry()
  {
    static std::map<std::string, Entry> entries;
    return entries;
  }
}

RolloutBackends::Registration::Registration(const char* name, const char* summary, Factory factory)
{
  registry()[name] = {summary, factory};
}

std::vector<std::string> RolloutBackends::names()
{
  std::vector<std::string> result;
  for(const auto& [name, entry] : registry())
    result.push_back(name);
  return result;
}

std::string RolloutBackends::listed()
{
  std::string list;
  for(const std::string& name : names())
    list += (list.empty() ? "" : ", ") + name;
  return list;
}

std::string RolloutBackends::summary(const std::string& name)
{
  const auto entry = registry().find(name);
  return entry == registry().end() ? std::string() : entry->second.summary;
}

bool RolloutBackends::exists(const std::string& name)
{
  return registry().count(name) != 0;
}

std::string RolloutBackends::parametersFile(const std::string& rolloutsDirectory, const std::string& name)
{
  return rolloutsDirectory + "/" + name + ".cfg";
}

std::unique_ptr<RolloutBackend> RolloutBackends::create(const std::string& name, const RolloutSettings& settings, const std::string& rolloutsDirectory, std::string* parametersText)
{
  const auto entry = registry().find(name);
  if(entry == registry().end())
    throw std::invalid_argument("unknown rollout back-end '" + name + "' (there are: " + listed() + ")");
  const std::string file = parametersFile(rolloutsDirectory, name);
  std::string text;
  if(!File::readText(file, text))
    throw UnreadableFileError(file);
  if(parametersText)
    *parametersText = text;
  return entry->second.factory(settings, text, file);
}
