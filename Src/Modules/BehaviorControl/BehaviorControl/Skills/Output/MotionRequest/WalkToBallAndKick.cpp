/**
 * @file WalkToBallAndKick.cpp
 *
 * This file implements the skill that lets the motion walk to the ball and kick it.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/Skills.h"
#include "Representations/MotionControl/MotionInfo.h"
#include "Representations/MotionControl/MotionRequest.h"

SKILL_IMPLEMENTATION(WalkToBallAndKickImpl,
{,
  IMPLEMENTS(WalkToBallAndKick),
  REQUIRES(MotionInfo),
  MODIFIES(MotionRequest),
});

class WalkToBallAndKickImpl : public WalkToBallAndKickImplBase
{
  void execute(const WalkToBallAndKick& p) override
  {
    theMotionRequest.motion = MotionRequest::walkToBallAndKick;
    theMotionRequest.walkSpeed = p.speed;
    theMotionRequest.obstacleAvoidance = p.obstacleAvoidance;
    theMotionRequest.targetDirection = p.targetDirection;
    theMotionRequest.directionPrecision = p.directionPrecision;
    theMotionRequest.kickType = p.kickType;
    theMotionRequest.kickPower = p.kickPower;
    theMotionRequest.alignPrecisely = p.alignPrecisely;
    theMotionRequest.preStepAllowed = p.preStepAllowed;
    theMotionRequest.turnKickAllowed = p.turnKickAllowed;
  }

  void reset(const WalkToBallAndKick&) override
  {
    kickTimestampAtLastCall = theMotionInfo.lastKickTimestamp;
  }

  /** Done when the motion finished a kick after the previous call of this skill. */
  bool isDone(const WalkToBallAndKick&) const override
  {
    return theMotionInfo.lastKickTimestamp > kickTimestampAtLastCall;
  }

  void postProcess(const WalkToBallAndKick&) override
  {
    kickTimestampAtLastCall = theMotionInfo.lastKickTimestamp;
  }

  using SkillImplementationBase::postProcess;

  unsigned kickTimestampAtLastCall = 0; /**< MotionInfo's kick timestamp when the skill was called last. */
};

MAKE_SKILL_IMPLEMENTATION(WalkToBallAndKickImpl);
