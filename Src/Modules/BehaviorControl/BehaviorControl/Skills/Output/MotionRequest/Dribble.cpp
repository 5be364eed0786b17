/**
 * @file Dribble.cpp
 *
 * This file implements the skill that lets the motion dribble the ball.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/Skills.h"
#include "Representations/MotionControl/MotionInfo.h"
#include "Representations/MotionControl/MotionRequest.h"

SKILL_IMPLEMENTATION(DribbleImpl,
{,
  IMPLEMENTS(Dribble),
  REQUIRES(MotionInfo),
  MODIFIES(MotionRequest),
});

class DribbleImpl : public DribbleImplBase
{
  void execute(const Dribble& p) override
  {
    theMotionRequest.motion = MotionRequest::dribble;
    theMotionRequest.walkSpeed = p.speed;
    theMotionRequest.obstacleAvoidance = p.obstacleAvoidance;
    theMotionRequest.targetDirection = p.targetDirection;
    theMotionRequest.directionPrecision = p.directionPrecision;
    theMotionRequest.alignPrecisely = p.alignPrecisely;
    theMotionRequest.kickPower = p.kickPower;
    theMotionRequest.preStepAllowed = p.preStepAllowed;
    theMotionRequest.turnKickAllowed = p.turnKickAllowed;
  }

  /** Done once the motion executes a walk phase. */
  bool isDone(const Dribble&) const override
  {
    return theMotionInfo.executedPhase == MotionPhase::walk;
  }
};

MAKE_SKILL_IMPLEMENTATION(DribbleImpl);
