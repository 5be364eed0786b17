/**
 * @file Modules/BehaviorControl/DefenderPolicyProvider/DefenderPolicyProvider.cpp
 *
 * @author mcsda
 */

#include "DefenderPolicyProvider.h"
#include "Platform/BHAssert.h"
#include "Tools/Streams/InStreams.h"

MAKE_MODULE(DefenderPolicyProvider, behaviorControl);

DefenderPolicyProvider::DefenderPolicyProvider()
{
  InMapFile stream(policyFile);
  ASSERT(stream.exists());
  if(stream.exists())
    stream >> policy;
  ASSERT(policy.check().empty());
}

void DefenderPolicyProvider::update(DefenderPolicy& theDefenderPolicy)
{
  if(!provided)
    theDefenderPolicy = policy;
  provided = true;
}
