/**
 * @file Apps/Commands/Scenarios.h
 *
 * The scenarios a configuration folder holds (its folders Scenarios/NAME), for mcsda scenarios
 * and the error message of an unknown one.
 */

#pragma once

#include <string>
#include <vector>

namespace Scenarios
{
  /** The scenario names in CONFIG/Scenarios, sorted. */
  std::vector<std::string> all(const std::string& configDirectory);

  /** "" if every scenario exists, else "no scenario 'X' in CONFIG/Scenarios (there are: A, B, C)". */
  std::string unknown(const std::string& configDirectory, const std::vector<std::string>& scenarios);

  /**
   * Whether the scenario's defender plays MCSDADefenderCard (and so a policy given to it has an
   * effect): its BehaviorControl/gameplayCard.cfg, the scenario's own or else Default's, names the
   * card outside comments.
   */
  bool playsMCSDADefender(const std::string& configDirectory, const std::string& scenario);
}
