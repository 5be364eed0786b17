/**
 * @file Modules/BehaviorControl/DefenderPolicyProvider/DefenderPolicyProvider.cpp
 *
 * @author mcsda
 */

#include "DefenderPolicyProvider.h"
#include "Tools/Debugging/Debugging.h"
#include "Tools/Streams/InStreams.h"

MAKE_MODULE(DefenderPolicyProvider, behaviorControl);

DefenderPolicyProvider::DefenderPolicyProvider()
{
  InMapFile stream(policyFile);
  std::string problem = "not found on the configuration search path";
  if(stream.exists())
  {
    stream >> policy;
    problem = policy.check();
  }
  if(!problem.empty())
  {
    OUTPUT_ERROR("DefenderPolicyProvider: " << policyFile << ": invalid policy: " << problem << "; the defender stands instead");
    policy = DefenderPolicy(); // no trees: decide() returns stand
  }
}

void DefenderPolicyProvider::update(DefenderPolicy& theDefenderPolicy)
{
  if(!provided)
    theDefenderPolicy = policy;
  provided = true;
}
