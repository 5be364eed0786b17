/**
 * @file GoToBallHeadControl.cpp
 *
 * This file implements the skill that moves the head while the robot walks to the ball: it looks
 * around (keeping the ball in view) when far, at the kick target when that is allowed and nothing
 * can disturb the ball, and at the ball when close, with hysteresis between the three.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/FieldBall.h"
#include "Representations/BehaviorControl/Skills.h"
#include "Representations/Modeling/BallModel.h"
#include "Representations/Modeling/ObstacleModel.h"
#include <cmath>

SKILL_IMPLEMENTATION(GoToBallHeadControlImpl,
{,
  IMPLEMENTS(GoToBallHeadControl),
  CALLS(LookActive),
  CALLS(LookAtBall),
  CALLS(LookAtPoint),
  REQUIRES(BallModel),
  REQUIRES(FieldBall),
  REQUIRES(ObstacleModel),
  DEFINES_PARAMETERS(
  {,
    (float)(250.f) lookAtBallDistanceLow, /**< Closer to the kick pose than this, the head looks at the ball (mm). */
    (float)(310.f) lookAtBallDistanceHigh, /**< Farther from the kick pose than this, it may look elsewhere again (mm). */
    (float)(500.f) mayLookAtKickTargetDistanceLow, /**< Closer than this, the head may start looking at the kick target (mm). */
    (float)(600.f) mayLookAtKickTargetDistanceHigh, /**< Farther than this, it stops looking at the kick target (mm). */
    (float)(400.f) areaAroundBallRadiusLow, /**< An obstacle this close to the ball stops looking at the kick target (mm). */
    (float)(600.f) areaAroundBallRadiusHigh, /**< Looking at the kick target starts only if no obstacle is this close to the ball (mm). */
  }),
});

class GoToBallHeadControlImpl : public GoToBallHeadControlImplBase
{
  /** The states of the skill. */
  enum State
  {
    lookActive,
    lookAtKickTarget,
    lookAtBall,
  };

  void execute(const GoToBallHeadControl& p) override
  {
    switch(state)
    {
      case lookActive:
        if(p.distanceToTarget < lookAtBallDistanceLow)
          state = lookAtBall;
        else if(shouldLookAtKickTarget(p, false))
          state = lookAtKickTarget;
        break;
      case lookAtKickTarget:
        if(p.distanceToTarget < lookAtBallDistanceLow)
          state = lookAtBall;
        else if(!shouldLookAtKickTarget(p, true))
          state = lookActive;
        break;
      case lookAtBall:
        if(p.distanceToTarget > lookAtBallDistanceHigh)
          state = shouldLookAtKickTarget(p, false) ? lookAtKickTarget : lookActive;
        break;
    }

    switch(state)
    {
      case lookActive:
        theLookActiveSkill(/* withBall: */ true);
        break;
      case lookAtKickTarget:
        theLookAtPointSkill(Vector3f(p.kickTargetRelative.x(), p.kickTargetRelative.y(), 0.f));
        break;
      case lookAtBall:
        theLookAtBallSkill();
        break;
    }
  }

  void reset(const GoToBallHeadControl&) override
  {
    state = lookActive;
  }

  /**
   * Whether the head should look at the kick target.
   * @param p The parameters of the skill.
   * @param lookingAtKickTarget Whether it does already (the thresholds have hysteresis).
   */
  bool shouldLookAtKickTarget(const GoToBallHeadControl& p, bool lookingAtKickTarget) const
  {
    if(!p.lookAtKickTarget)
      return false;
    if(p.distanceToTarget > (lookingAtKickTarget ? mayLookAtKickTargetDistanceHigh : mayLookAtKickTargetDistanceLow))
      return false;
    if(std::abs(p.kickTargetRelative.angle()) > (lookingAtKickTarget ? 90_deg : 60_deg))
      return false;
    if(theBallModel.estimate.velocity.squaredNorm() > (lookingAtKickTarget ? sqr(50.f) : 0.f))
      return false;
    if(!theFieldBall.ballWasSeen(lookingAtKickTarget ? 900 : 100))
      return false;
    const float radius = lookingAtKickTarget ? areaAroundBallRadiusLow : areaAroundBallRadiusHigh;
    for(const Obstacle& obstacle : theObstacleModel.obstacles)
      if((obstacle.center - theFieldBall.positionRelative).squaredNorm() < sqr(radius))
        return false;
    return true;
  }

  State state = lookActive; /**< The current state. */
};

MAKE_SKILL_IMPLEMENTATION(GoToBallHeadControlImpl);
