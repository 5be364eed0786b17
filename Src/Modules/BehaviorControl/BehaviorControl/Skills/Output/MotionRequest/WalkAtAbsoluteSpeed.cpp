/**
 * @file WalkAtAbsoluteSpeed.cpp
 *
 * This file implements the skill that walks at a speed given in mm/s and rad/s.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/Skills.h"
#include "Representations/MotionControl/MotionInfo.h"
#include "Representations/MotionControl/MotionRequest.h"

SKILL_IMPLEMENTATION(WalkAtAbsoluteSpeedImpl,
{,
  IMPLEMENTS(WalkAtAbsoluteSpeed),
  REQUIRES(MotionInfo),
  MODIFIES(MotionRequest),
});

class WalkAtAbsoluteSpeedImpl : public WalkAtAbsoluteSpeedImplBase
{
  void execute(const WalkAtAbsoluteSpeed& p) override
  {
    theMotionRequest.motion = MotionRequest::walkAtAbsoluteSpeed;
    theMotionRequest.walkSpeed = p.speed;
  }

  /** Done once the motion executes a walk phase. */
  bool isDone(const WalkAtAbsoluteSpeed&) const override
  {
    return theMotionInfo.executedPhase == MotionPhase::walk;
  }
};

MAKE_SKILL_IMPLEMENTATION(WalkAtAbsoluteSpeedImpl);
