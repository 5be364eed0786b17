/**
 * @file Learning/Training/MCSDAParametersFile.cpp
 */

#include "MCSDAParametersFile.h"
#include "Modules/BehaviorControl/DefenderActionProvider/DefenderActionProvider.h"
#include "Platform/File.h"
#include "Tools/Global.h"
#include "Tools/Settings.h"
#include "Tools/Streams/InStreams.h"
#include <filesystem>

namespace
{
  /** Reads the attribute `name` of a file on the current search path into value. */
  template<typename T> void readAttribute(const std::string& fileName, const char* name, T& value)
  {
    const std::string path = File::findConfigFile(fileName);
    if(path.empty())
      throw ConfigError(fileName + ": not found on the configuration search path of scenario '" + Global::getSettings().scenario + "'");
    InMapFile stream(path);
    if(!stream.select(name))
      throw ConfigError(path + ": has no attribute '" + name + "'");
    stream >> value;
    std::string errors;
    for(const std::string& error : stream.getErrors())
      errors += (errors.empty() ? "" : "\n") + error;
    if(!errors.empty())
      throw ConfigError(errors);
  }
}

bool readMCSDAParameters(const std::string& configDirectory, const std::string& file, MCSDAParameters& parameters)
{
  InMapFile stream(file);
  if(!stream.exists())
    return false;
  stream >> parameters;
  parameters.rolloutsDirectory = (std::filesystem::path(file).parent_path() / "Rollouts").string();
  readDefenderParameters(configDirectory, parameters);
  return true;
}

void readDefenderParameters(const std::string& configDirectory, MCSDAParameters& parameters)
{
  Settings settings;
  settings.scenario = parameters.learnerScenario;
  Global::Scope scope(settings, configDirectory);
  DefenderActionProviderModule::Parameters provider;
  loadModuleParameters(provider, "DefenderActionProvider", nullptr);
  if(provider.decisionPeriod < 1)
    throw ConfigError(File::findConfigFile("defenderActionProvider.cfg") + ": decisionPeriod must be >= 1 ms");
  parameters.decisionPeriod = provider.decisionPeriod;
  // A card's parameters are declared inside its .cpp file; its group motion has a type of its own.
  readAttribute("BehaviorControl/mcsdaDefenderCard.cfg", "motion", parameters.motion);
}
