/**
 * @file Modules/BehaviorControl/DefenderPolicyProvider/DefenderPolicyProvider.cpp
 *
 * @author mcsda
 */

#include "DefenderPolicyProvider.h"
#include "Tools/Communication/RoboCupGameControlData.h"
#include "Tools/Debugging/Debugging.h"
#include "Tools/Global.h"
#include "Tools/Settings.h"
#include "Tools/Streams/InStreams.h"
#include <exception>
#include <utility>

MAKE_MODULE(DefenderPolicyProvider, behaviorControl);

DefenderPolicyProvider::DefenderPolicyProvider()
{
  if(defenderNumber < 1 || defenderNumber > MAX_NUM_PLAYERS)
  {
    OUTPUT_ERROR("DefenderPolicyProvider: defenderNumber = " << defenderNumber << " must be within [1, " << MAX_NUM_PLAYERS << "]; no robot is the defender");
    defenderNumber = -1;
  }
  else if(Global::getSettings().playerNumber == defenderNumber)
    load(); // only the defender follows the policy: a forest of thousands of nodes is not read for the others
}

void DefenderPolicyProvider::load()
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
  // Given once, and not kept here as well.
  if(provided)
    return;
  theDefenderPolicy = std::move(policy);
  policy = DefenderPolicy();
  provided = true;
}

void DefenderPolicyProvider::update(DefenderRole& theDefenderRole)
{
  theDefenderRole.defenderNumber = defenderNumber;
  theDefenderRole.isDefender = defenderNumber > 0 && theRobotInfo.number == defenderNumber;
}
