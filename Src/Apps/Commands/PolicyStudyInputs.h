/**
 * @file Apps/Commands/PolicyStudyInputs.h
 *
 * What the commands that study the trainer with one fixed policy (starts, backends) read: the
 * training parameters, the policy and the model of the shipped scene.
 */

#pragma once

#include "Learning/Training/MCSDAParameters.h"
#include "Representations/BehaviorControl/DefenderPolicy.h"
#include "Simulation/World/SimModel.h"
#include <CLI/CLI.hpp>
#include <memory>
#include <string>

struct PolicyStudyInputs
{
  std::string configDirectory;
  MCSDAParameters parameters;
  std::string policyFile;
  DefenderPolicy policy;
  std::unique_ptr<SimModel> model;

  /**
   * Reads CONFIG/Learning/mcsda.cfg (or `parametersFile`), checks that its scenarios exist, reads
   * `policyFile` (default CONFIG/Policies/mcsdaImitation.cfg) and builds the model of
   * CONFIG/Scenes/Game5vs5.ros2. Prints what is wrong, prefixed with the command, and returns
   * false for unreadable parameters or unknown scenarios; a bad policy or scene throws as its
   * reader does.
   */
  bool read(const std::string& command, const std::string& config, const std::string& parametersFile, const std::string& policyFile);

  /** The options --config, --parameters and --policy. */
  static void addOptions(CLI::App& app, std::string& config, std::string& parametersFile, std::string& policyFile);
};
