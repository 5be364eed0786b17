/**
 * @file Tools/Module/Module.cpp
 *
 * Module registry and parameter loading.
 */

#include "Module.h"
#include "ParameterRulesRegistry.h"
#include "Platform/File.h"
#include "Tools/Streams/InStreams.h"
#include <cctype>

std::vector<const ModuleDescriptor*>& ModuleDescriptor::all()
{
  static std::vector<const ModuleDescriptor*> descriptors;
  return descriptors;
}

const ModuleDescriptor* ModuleDescriptor::find(const std::string& name)
{
  for(const ModuleDescriptor* descriptor : all())
    if(name == descriptor->name)
      return descriptor;
  return nullptr;
}

std::vector<ModuleBase::Info> ModuleDescriptor::getInfo() const
{
  std::vector<ModuleBase::Info> info;
  getModuleInfo(info);
  if(extraInfo)
    extraInfo(info);
  return info;
}

ModuleRegistration::ModuleRegistration(const ModuleDescriptor& descriptor)
{
  ModuleDescriptor::all().push_back(&descriptor);
}

std::string lowerFirstName(const std::string& name)
{
  std::string result = name;
  std::size_t capitals = 0;
  while(capitals < result.size() && std::isupper(static_cast<unsigned char>(result[capitals])))
    ++capitals;
  // A leading run of capitals is lowered except its last letter (as B-Human: "LEDHandler" -> "ledHandler", "AB" -> "aB").
  const std::size_t lowered = capitals > 1 ? capitals - 1 : capitals;
  for(std::size_t i = 0; i < lowered; ++i)
    result[i] = static_cast<char>(std::tolower(static_cast<unsigned char>(result[i])));
  return result;
}

void loadModuleParameters(Streamable& parameters, const char* moduleName, const char* fileName, const char* prefix)
{
  const std::string name = std::string(prefix ? prefix : "") + (fileName ? std::string(fileName) : lowerFirstName(moduleName) + ".cfg");
  const std::string path = File::findConfigFile(name);
  if(path.empty())
  {
    std::string searched;
    for(const std::string& folder : File::getConfigSearchPath())
      searched += "\n  " + folder;
    throw ConfigError(name + ": parameter file of " + moduleName + " not found; searched:" + searched);
  }
  InMapFile stream(path);
  stream >> parameters;
  if(const ParameterRulesRegistration::Check check = ParameterRulesRegistration::find(moduleName))
  {
    ParameterRules rules(stream);
    check(parameters, rules);
    rules.check();
  }
}
