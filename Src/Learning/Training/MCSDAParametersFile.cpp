/**
 * @file Learning/Training/MCSDAParametersFile.cpp
 */

#include "MCSDAParametersFile.h"
#include "Tools/Messages.h"
#include "Modules/BehaviorControl/DefenderActionProvider/DefenderActionProvider.h"
#include "Platform/File.h"
#include "Tools/Global.h"
#include "Tools/Settings.h"
#include "Tools/Streams/InStreams.h"
#include <filesystem>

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
  parameters.decisionPeriod = readDecisionPeriod();
  // A card's parameters are declared inside its .cpp file; its group motion has a type of its own.
  const std::string cardFile = "BehaviorControl/mcsdaDefenderCard.cfg";
  const std::string path = File::findConfigFile(cardFile);
  if(path.empty())
    throw ConfigError(Messages::notOnSearchPath(cardFile) + " of scenario '" + settings.scenario + "'");
  InMapFile stream(path);
  if(!stream.select("motion"))
    throw ConfigError(path + ": has no attribute 'motion'");
  stream >> parameters.motion; // a record: its errors are thrown at its end
}

int readDecisionPeriod()
{
  DefenderActionProviderModule::Parameters provider;
  loadModuleParameters(provider, "DefenderActionProvider", nullptr);
  if(provider.decisionPeriod < 1)
    throw ConfigError(File::findConfigFile("defenderActionProvider.cfg") + ": decisionPeriod must be >= 1 ms");
  return provider.decisionPeriod;
}
