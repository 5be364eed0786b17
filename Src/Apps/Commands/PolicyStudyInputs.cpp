/**
 * @file Apps/Commands/PolicyStudyInputs.cpp
 */

#include "PolicyStudyInputs.h"
#include "CommonOptions.h"
#include "Scenarios.h"
#include "Learning/Policy/PolicyFile.h"
#include "Learning/Training/MCSDAParametersFile.h"
#include "Simulation/Scene/SceneLoader.h"
#include "Tools/Messages.h"
#include <iostream>

void PolicyStudyInputs::addOptions(CLI::App& app, std::string& config, std::string& parametersFile, std::string& policyFile)
{
  CommonOptions::addConfig(app, config);
  app.add_option("--parameters", parametersFile, "the training parameters (default CONFIG/Learning/mcsda.cfg)")->type_name("FILE");
  app.add_option("--policy", policyFile, "the learner's policy (default CONFIG/Policies/mcsdaImitation.cfg)")->type_name("FILE");
}

bool PolicyStudyInputs::read(const std::string& command, const std::string& config, const std::string& parametersFile, const std::string& policy)
{
  configDirectory = CommonOptions::configDirectory(config);
  const std::string file = parametersFile.empty() ? configDirectory + "/Learning/mcsda.cfg" : parametersFile;
  if(!readMCSDAParameters(configDirectory, file, parameters))
  {
    std::cerr << Messages::unreadable(file) << "\n";
    return false;
  }
  const std::string unknown = Scenarios::unknown(configDirectory, {parameters.learnerScenario, parameters.opponentScenario});
  if(!unknown.empty())
  {
    std::cerr << command << ": " << unknown << "\n";
    return false;
  }
  policyFile = policy.empty() ? configDirectory + "/Policies/mcsdaImitation.cfg" : policy;
  this->policy = PolicyFile::read(policyFile);
  model = std::make_unique<SimModel>(SimModel::build(SceneLoader::load(configDirectory + "/Scenes/Game5vs5.ros2"), configDirectory));
  return true;
}
