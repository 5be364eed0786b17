/**
 * @file WalkToPose.cpp
 *
 * This file implements the skill that lets the walk go to a pose relative to the robot.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/Skills.h"
#include "Representations/MotionControl/MotionInfo.h"
#include "Representations/MotionControl/MotionRequest.h"
#include <algorithm>

SKILL_IMPLEMENTATION(WalkToPoseImpl,
{,
  IMPLEMENTS(WalkToPose),
  CALLS(RecordTargetAndSpeed),
  REQUIRES(MotionInfo),
  MODIFIES(MotionRequest),
});

class WalkToPoseImpl : public WalkToPoseImplBase
{
  void execute(const WalkToPose& p) override
  {
    theRecordTargetAndSpeedSkill(p.target.translation, std::max(p.speed.translation.x(), p.speed.translation.y()));

    theMotionRequest.motion = MotionRequest::walkToPose;
    theMotionRequest.walkTarget = p.target;
    theMotionRequest.walkSpeed = p.speed;
    theMotionRequest.keepTargetRotation = p.keepTargetRotation;
    theMotionRequest.obstacleAvoidance = p.obstacleAvoidance;
  }

  /** Done once the motion executes a walk phase. */
  bool isDone(const WalkToPose&) const override
  {
    return theMotionInfo.executedPhase == MotionPhase::walk;
  }
};

MAKE_SKILL_IMPLEMENTATION(WalkToPoseImpl);
