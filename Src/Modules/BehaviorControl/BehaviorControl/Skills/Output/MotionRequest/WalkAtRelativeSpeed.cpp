/**
 * @file WalkAtRelativeSpeed.cpp
 *
 * This file implements the skill that walks at a speed given as fractions of the maximum speed.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/Skills.h"
#include "Representations/MotionControl/MotionInfo.h"
#include "Representations/MotionControl/MotionRequest.h"

SKILL_IMPLEMENTATION(WalkAtRelativeSpeedImpl,
{,
  IMPLEMENTS(WalkAtRelativeSpeed),
  REQUIRES(MotionInfo),
  MODIFIES(MotionRequest),
});

class WalkAtRelativeSpeedImpl : public WalkAtRelativeSpeedImplBase
{
  void execute(const WalkAtRelativeSpeed& p) override
  {
    theMotionRequest.motion = MotionRequest::walkAtRelativeSpeed;
    theMotionRequest.walkSpeed = p.speed;
  }

  /** Done once the motion executes a walk phase. */
  bool isDone(const WalkAtRelativeSpeed&) const override
  {
    return theMotionInfo.executedPhase == MotionPhase::walk;
  }
};

MAKE_SKILL_IMPLEMENTATION(WalkAtRelativeSpeedImpl);
