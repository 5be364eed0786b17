/**
 * @file PassTarget.cpp
 *
 * This file implements the skill that sets the pass target in the BehaviorStatus.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/BehaviorStatus.h"
#include "Representations/BehaviorControl/Skills.h"

SKILL_IMPLEMENTATION(PassTargetImpl,
{,
  IMPLEMENTS(PassTarget),
  MODIFIES(BehaviorStatus),
});

class PassTargetImpl : public PassTargetImplBase
{
  void execute(const PassTarget& p) override
  {
    theBehaviorStatus.passTarget = p.passTarget;
    theBehaviorStatus.shootingTo = p.ballTarget;
  }
};

MAKE_SKILL_IMPLEMENTATION(PassTargetImpl);
