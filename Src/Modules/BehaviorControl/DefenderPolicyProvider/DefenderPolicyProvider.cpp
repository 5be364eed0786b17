/**
 * @file Modules/BehaviorControl/DefenderPolicyProvider/DefenderPolicyProvider.cpp
 *
 * @author mcsda
 */

#include "DefenderPolicyProvider.h"
#include "Tools/Debugging/Debugging.h"
#include "Tools/Streams/InStreams.h"
#include <exception>
#include <utility>

MAKE_MODULE(DefenderPolicyProvider, behaviorControl);

DefenderPolicyProvider::DefenderPolicyProvider()
{
  std::string problem = "not found on the configuration search path";
  try
  {
    InMapFile stream(policyFile);
    if(stream.exists())
    {
      stream >> policy;
      problem = policy.check();
    }
  }
  catch(const std::exception& error) // a host whose reader refuses malformed files by throwing
  {
    problem = error.what();
  }
  if(!problem.empty())
  {
    OUTPUT_ERROR("DefenderPolicyProvider: " << policyFile << ": invalid policy: " << problem << "; the defender stands instead");
    policy = DefenderPolicy(); // no trees: decide() returns stand
  }
}

void DefenderPolicyProvider::update(DefenderPolicy& theDefenderPolicy)
{
  // Given once, and not kept here as well: a forest of thousands of nodes is held once per robot.
  if(provided)
    return;
  theDefenderPolicy = std::move(policy);
  policy = DefenderPolicy();
  provided = true;
}
