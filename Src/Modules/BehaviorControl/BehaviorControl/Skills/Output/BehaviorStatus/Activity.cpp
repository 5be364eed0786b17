/**
 * @file Activity.cpp
 *
 * This file implements the skill that sets the activity in the BehaviorStatus.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/BehaviorStatus.h"
#include "Representations/BehaviorControl/Skills.h"

SKILL_IMPLEMENTATION(ActivityImpl,
{,
  IMPLEMENTS(Activity),
  MODIFIES(BehaviorStatus),
});

class ActivityImpl : public ActivityImplBase
{
  void execute(const Activity& p) override
  {
    theBehaviorStatus.activity = p.activity;
  }
};

MAKE_SKILL_IMPLEMENTATION(ActivityImpl);
