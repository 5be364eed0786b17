/**
 * @file Learning/Training/MCSDAParametersFile.cpp
 */

#include "MCSDAParametersFile.h"
#include "Tools/Messages.h"
#include "Modules/BehaviorControl/DefenderActionProvider/DefenderActionProvider.h"
#include "Platform/File.h"
#include "Tools/Global.h"
#include "Tools/Settings.h"
#include "Learning/Classifiers/ClassifierKind.h"
#include "Learning/Training/Rollouts/RolloutBackend.h"
#include "Simulation/World/SimParameters.h"
#include "Tools/Streams/InMapOverlayFile.h"
#include "Tools/Streams/ParameterRules.h"
#include <algorithm>
#include <filesystem>

namespace
{
  /** The names of the classifiers the trainer can export every iteration. */
  std::vector<std::string> exportableClassifiers()
  {
    std::vector<std::string> names;
    for(ClassifierKind kind : {ClassifierKind::decisionTree, ClassifierKind::randomForest, ClassifierKind::kNearest, ClassifierKind::mlp})
      if(isExportable(kind))
        names.push_back(classifierName(kind));
    return names;
  }

  /** The ranges of mcsda.cfg's values. */
  void checkRules(ParameterRules& rules, const MCSDAParameters& parameters)
  {
    rules.nonNegative("iterations", parameters.iterations);
    rules.nonNegative("demonstrations", parameters.demonstrations);
    rules.atLeast("simulations", parameters.simulations, 1);
    rules.atLeast("horizon", parameters.horizon, 1);
    rules.atLeast("rollInSteps", parameters.rollInSteps, 1);
    rules.nonNegative("actionSubsample", parameters.actionSubsample);
    rules.oneOf("backend", parameters.backend, RolloutBackends::names());
    rules.within("maxWarmUp", parameters.maxWarmUp, 0, SimParameterRules::maxDuration);
    rules.within("maxRollInTime", parameters.maxRollInTime, 1, SimParameterRules::maxDuration);
    rules.oneOf("rollInStart", parameters.rollInStart, {RollInStarts::warmUp, RollInStarts::snapshotBank});
    rules.atLeast("bankSize", parameters.bankSize, 1);
    rules.atLeast("bankMatches", parameters.bankMatches, 1);
    rules.atLeast("bankRefresh", parameters.bankRefresh, 1);
    rules.nonNegative("ballPositionNoise", parameters.ballPositionNoise);
    rules.nonNegative("ballVelocityNoise", parameters.ballVelocityNoise);
    rules.nonNegative("reward.ballProximity", parameters.reward.ballProximity);
    rules.nonNegative("reward.goalSide", parameters.reward.goalSide);
    rules.oneOf("classifier", parameters.classifier, exportableClassifiers());
    rules.atLeast("trees", parameters.trees, 1);
    rules.atLeast("maxDepth", parameters.maxDepth, 1);
    rules.atLeast("minSampleCount", parameters.minSampleCount, 1);
    rules.oneOf("features", parameters.features, {FeatureSets::paper, FeatureSets::goalLine});
  }
}

namespace
{
  /** Reads the parameters from an opened stream (a whole file or a preset over them), checks their ranges and reads the defender's files again. */
  void readChecked(const std::string& configDirectory, InMap& stream, MCSDAParameters& parameters)
  {
    stream >> parameters;
    ParameterRules rules(stream);
    checkRules(rules, parameters);
    rules.check();
    readDefenderParameters(configDirectory, parameters);
  }
}

bool readMCSDAParameters(const std::string& configDirectory, const std::string& file, MCSDAParameters& parameters)
{
  InMapFile stream(file);
  if(!stream.exists())
    return false;
  parameters.rolloutsDirectory = (std::filesystem::path(file).parent_path() / "Rollouts").string();
  readChecked(configDirectory, stream, parameters);
  return true;
}

bool readMCSDAPreset(const std::string& configDirectory, const std::string& file, MCSDAParameters& parameters)
{
  InMapOverlayFile stream(file);
  if(!stream.exists())
    return false;
  readChecked(configDirectory, stream, parameters);
  return true;
}

std::string applyPreset(const std::string& configDirectory, const std::string& preset, MCSDAParameters& parameters)
{
  const std::string file = presetFile(configDirectory, preset);
  if(readMCSDAPreset(configDirectory, file, parameters))
    return "";
  std::string names;
  for(const std::string& name : presetNames(configDirectory))
    names += (names.empty() ? "" : ", ") + name;
  return "no preset '" + preset + "' (" + file + " cannot be read; there are: " + names + ")";
}

std::string presetFile(const std::string& configDirectory, const std::string& preset)
{
  const bool isFile = preset.find('/') != std::string::npos || (preset.size() > 4 && preset.compare(preset.size() - 4, 4, ".cfg") == 0);
  return isFile ? preset : configDirectory + "/Learning/Presets/" + preset + ".cfg";
}

std::vector<std::string> presetNames(const std::string& configDirectory)
{
  std::vector<std::string> names;
  std::error_code error;
  for(const auto& entry : std::filesystem::directory_iterator(configDirectory + "/Learning/Presets", error))
    if(entry.is_regular_file() && entry.path().extension() == ".cfg")
      names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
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
  ParameterRules rules(stream);
  for(const DefenderMotion::ParameterProblem& problem : DefenderMotion::parameterProblems(parameters.motion))
    rules.broken("motion." + problem.attribute, problem.value, problem.rule);
  rules.check();
}

int readDecisionPeriod()
{
  const std::string file = "defenderActionProvider.cfg";
  const std::string path = File::findConfigFile(file);
  if(path.empty())
    throw ConfigError(file + ": parameter file of DefenderActionProvider not found on the configuration search path");
  DefenderActionProviderModule::Parameters provider{}; // value-initialised (the reader streams into every field)
  InMapFile stream(path);
  stream >> provider;
  ParameterRules rules(stream);
  rules.within("decisionPeriod", provider.decisionPeriod, DefenderActionProvider::minDecisionPeriod, DefenderActionProvider::maxDecisionPeriod);
  rules.nonNegative("ballSeenTimeout", provider.ballSeenTimeout);
  rules.check();
  return provider.decisionPeriod;
}
