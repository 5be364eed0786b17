/**
 * @file Tools/Framework/RobotProcess.cpp
 *
 * Implementation of one robot's process.
 */

#include "RobotProcess.h"
#include "Tools/Global.h"

RobotProcess::RobotProcess(const Settings& settings, const std::string& configDirectory) : settings(settings), configDirectory(configDirectory)
{
  Global::Scope scope(this->settings, this->configDirectory);
  const ThreadsConfiguration configuration = ModuleManager::loadConfiguration(threadsFile);
  modules = std::make_unique<ModuleManager>(configuration, threadsFile);
  modules->instantiate(blackboard);
}

void RobotProcess::execute()
{
  Global::Scope scope(settings, configDirectory);
  modules->execute(blackboard);
}
