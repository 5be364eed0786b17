/**
 * @file Modules/BehaviorControl/DefenderPolicyProvider/DefenderPolicyProvider.h
 *
 * Loads the MCSDA defender's policy once, from the .cfg file named by the parameter policyFile,
 * which is looked for on the configuration search path like every other configuration file
 * (e.g. Config/Policies/mcsdaDefender.cfg). Malformed text is an error at start-up; a missing file
 * or a policy that DefenderPolicy::check() rejects is reported with OUTPUT_ERROR and not followed:
 * the provider provides an empty policy instead, for which the defender stands.
 *
 * @author mcsda
 */

#pragma once

#include "Representations/BehaviorControl/DefenderPolicy.h"
#include "Tools/Module/Module.h"
#include <string>

MODULE(DefenderPolicyProvider,
{,
  PROVIDES_WITHOUT_MODIFY(DefenderPolicy),
  LOADS_PARAMETERS(
  {,
    (std::string) policyFile, /**< The policy, relative to the configuration search path. */
  }),
});

class DefenderPolicyProvider : public DefenderPolicyProviderBase
{
public:
  DefenderPolicyProvider();

private:
  void update(DefenderPolicy& theDefenderPolicy) override;

  DefenderPolicy policy; /**< As read from policyFile, until it is moved into the blackboard. */
  bool provided = false; /**< The policy is moved into the blackboard once. */
};
