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

RobotProcess::RobotProcess(const RobotProcess& other) : settings(other.settings), configDirectory(other.configDirectory), threadsFile(other.threadsFile)
{
  Global::Scope scope(settings, configDirectory);
  blackboard.copyFrom(other.blackboard);
  modules = std::make_unique<ModuleManager>(*other.modules, blackboard);
}

void RobotProcess::execute()
{
  Global::Scope scope(settings, configDirectory);
  modules->execute(blackboard);
}
