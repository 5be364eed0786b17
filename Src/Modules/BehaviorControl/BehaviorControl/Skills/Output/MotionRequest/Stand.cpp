/**
 * @file Stand.cpp
 *
 * This file implements the skill that makes the robot stand.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/Skills.h"
#include "Representations/MotionControl/MotionInfo.h"
#include "Representations/MotionControl/MotionRequest.h"

SKILL_IMPLEMENTATION(StandImpl,
{,
  IMPLEMENTS(Stand),
  REQUIRES(MotionInfo),
  MODIFIES(MotionRequest),
});

class StandImpl : public StandImplBase
{
  void execute(const Stand& p) override
  {
    theMotionRequest.motion = MotionRequest::stand;
    theMotionRequest.standHigh = p.high;
  }

  /** Done once the motion executes a stand phase. */
  bool isDone(const Stand&) const override
  {
    return theMotionInfo.executedPhase == MotionPhase::stand;
  }
};

MAKE_SKILL_IMPLEMENTATION(StandImpl);
