/**
 * @file GoToBallAndDribble.cpp
 *
 * This file implements the skill that goes to the ball and dribbles it in a direction, moving the
 * head with GoToBallHeadControl. B-Human's version plans the way with a path planner (far) or
 * LibWalk's obstacle avoidance (close); this host has neither, so the walk goes straight (empty
 * obstacle avoidance).
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/FieldBall.h"
#include "Representations/BehaviorControl/Skills.h"

SKILL_IMPLEMENTATION(GoToBallAndDribbleImpl,
{,
  IMPLEMENTS(GoToBallAndDribble),
  CALLS(Dribble),
  CALLS(GoToBallHeadControl),
  CALLS(RecordTargetAndSpeed),
  REQUIRES(FieldBall),
});

class GoToBallAndDribbleImpl : public GoToBallAndDribbleImplBase
{
  void execute(const GoToBallAndDribble& p) override
  {
    const Pose2f dribblePose(p.targetDirection, theFieldBall.endPositionRelative);
    theRecordTargetAndSpeedSkill(dribblePose.translation, 1.f);
    theGoToBallHeadControlSkill(dribblePose.translation.norm());
    theDribbleSkill(p.targetDirection, Pose2f(1.f, 1.f, 1.f), MotionRequest::ObstacleAvoidance(), p.alignPrecisely, p.kickPower,
      p.preStepAllowed, p.turnKickAllowed, p.directionPrecision);
  }
};

MAKE_SKILL_IMPLEMENTATION(GoToBallAndDribbleImpl);
