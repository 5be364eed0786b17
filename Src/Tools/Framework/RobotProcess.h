/**
 * @file Tools/Framework/RobotProcess.h
 *
 * The code of one robot: its settings, its blackboard and its module graph, built from the
 * scenario's threads.cfg on the robot's configuration search path. Everything the robot's
 * modules do happens inside its own Global and Blackboard scopes, so any number of robots can
 * live in one process, and robots on different threads do not interact.
 */

#pragma once

#include "Tools/Module/ModuleManager.h"
#include "Tools/Settings.h"
#include <memory>
#include <string>

class RobotProcess
{
public:
  /** Reads threads.cfg, builds the module graph and creates the modules (ConfigError / ModuleGraphError). */
  RobotProcess(const Settings& settings, const std::string& configDirectory);
  /**
   * Host extension (whole-match snapshots): a copy of another robot's process, its blackboard
   * copied and every module, card and skill copied onto the new blackboard.
   */
  RobotProcess(const RobotProcess& other);
  RobotProcess& operator=(const RobotProcess&) = delete;

  /** Executes one frame of the module graph. */
  void execute();

  /** A representation of this robot (created if it does not exist yet). */
  template<typename T> T& get(const char* name) { return blackboard.alloc<T>(name); }

  Blackboard& getBlackboard() { return blackboard; }
  const ModuleManager& getModules() const { return *modules; }
  const Settings& getSettings() const { return settings; }
  const std::string& getThreadsFile() const { return threadsFile; }

private:
  Settings settings;
  std::string configDirectory;
  std::string threadsFile;
  Blackboard blackboard;
  std::unique_ptr<ModuleManager> modules;
};
