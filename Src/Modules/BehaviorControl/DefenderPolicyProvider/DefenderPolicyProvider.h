/**
 * @file Modules/BehaviorControl/DefenderPolicyProvider/DefenderPolicyProvider.h
 *
 * Says which player is the team's defender (DefenderRole, from the parameter defenderNumber) and,
 * in that robot only, loads the MCSDA defender's policy once at start-up, from the .cfg file named
 * by the parameter policyFile, which is looked for on the configuration search path like every
 * other configuration file (e.g. Config/Policies/mcsdaDefender.cfg). The robot is told by the
 * player number of its settings (which RobotInfo::number reports); every other robot provides an
 * empty policy, for which DefenderPolicy::decide() returns stand, and does not read the file.
 * In the defender, malformed text is an error at start-up; a missing file or a policy that
 * DefenderPolicy::check() rejects is reported with OUTPUT_ERROR and not followed: the provider
 * provides an empty policy instead, for which the defender stands. A defenderNumber that is no
 * player number is reported; no robot is the defender then.
 *
 * @author mcsda
 */

#pragma once

#include "Representations/BehaviorControl/DefenderPolicy.h"
#include "Representations/BehaviorControl/DefenderRole.h"
#include "Representations/Communication/RobotInfo.h"
#include "Tools/Module/Module.h"
#include <string>

MODULE(DefenderPolicyProvider,
{,
  REQUIRES(RobotInfo),
  PROVIDES_WITHOUT_MODIFY(DefenderPolicy),
  PROVIDES_WITHOUT_MODIFY(DefenderRole),
  LOADS_PARAMETERS(
  {,
    (int) defenderNumber, /**< The player number of the team's defender. */
    (std::string) policyFile, /**< The policy, relative to the configuration search path. */
  }),
});

class DefenderPolicyProvider : public DefenderPolicyProviderBase
{
public:
  DefenderPolicyProvider();

private:
  void update(DefenderPolicy& theDefenderPolicy) override;
  void update(DefenderRole& theDefenderRole) override;

  /** Reads policyFile into policy (an empty policy if it is missing or invalid, with the error reported). */
  void load();

  DefenderPolicy policy; /**< As read from policyFile, until it is moved into the blackboard. */
  bool provided = false; /**< The policy is moved into the blackboard once. */
};
