/**
 * @file WalkToPoint.cpp
 *
 * This file implements the skill that walks to a pose relative to the robot and stands there.
 * B-Human's version plans a path around obstacles (path planner beyond 1000 mm, LibWalk's
 * obstacle avoidance closer) and backs away after foot or arm contacts. This host has neither a
 * path planner nor contact sensors: it always lets the walk go straight to the target (WalkToPose
 * with an empty obstacle avoidance), so rough and disableObstacleAvoidance have no effect. The
 * rest is as in B-Human: the target is reached when it is closer than 15 mm and 3 degrees, the
 * robot stands there once the walk has stopped (unless disableStanding) and walks again when the
 * target moves more than 100 mm or 10 degrees away.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/Skills.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/MotionControl/MotionInfo.h"
#include <cmath>

SKILL_IMPLEMENTATION(WalkToPointImpl,
{,
  IMPLEMENTS(WalkToPoint),
  CALLS(RecordTargetAndSpeed),
  CALLS(Stand),
  CALLS(WalkToPose),
  REQUIRES(FrameInfo),
  REQUIRES(MotionInfo),
  DEFINES_PARAMETERS(
  {,
    (float)(15.f) reachedDistance, /**< The target is reached when it is closer than this (mm) ... */
    (Angle)(3_deg) reachedAngle, /**< ... and its rotation is smaller than this. */
    (float)(100.f) leaveDistance, /**< The robot walks again when the target is farther away than this (mm) ... */
    (Angle)(10_deg) leaveAngle, /**< ... or its rotation is larger than this. */
    (int)(1000) standDelay, /**< How long to walk on the spot at the target before standing if the walk does not stop by itself (ms). */
  }),
});

class WalkToPointImpl : public WalkToPointImplBase
{
  /** The states of the skill. */
  enum State
  {
    walk, /**< Walking to the target. */
    destinationReached, /**< At the target, still walking. */
    destinationReachedStand, /**< At the target, standing. */
  };

  void execute(const WalkToPoint& p) override
  {
    const float distance = p.target.translation.norm();
    const float angle = std::abs(Angle::normalize(p.target.rotation));
    const bool left = distance > leaveDistance || angle > leaveAngle;

    switch(state)
    {
      case walk:
        if(distance < reachedDistance && angle < reachedAngle)
          setState(theMotionInfo.executedPhase == MotionPhase::stand && !p.disableStanding ? destinationReachedStand : destinationReached);
        break;
      case destinationReached:
        if(left)
          setState(walk);
        else if(theFrameInfo.getTimeSince(stateStart) > standDelay && !p.disableStanding)
          setState(destinationReachedStand);
        break;
      case destinationReachedStand:
        if(left || p.disableStanding)
          setState(walk);
        break;
    }

    theRecordTargetAndSpeedSkill(p.target.translation, state == destinationReachedStand ? 0.f : p.speed);
    if(state == destinationReachedStand)
      theStandSkill();
    else
      theWalkToPoseSkill(p.target, Pose2f(p.speed, p.speed, p.speed), MotionRequest::ObstacleAvoidance(), p.disableAligning);
  }

  void reset(const WalkToPoint&) override
  {
    setState(walk);
  }

  /** Done while the robot is at the target. */
  bool isDone(const WalkToPoint&) const override
  {
    return state != walk;
  }

  void setState(State newState)
  {
    state = newState;
    stateStart = theFrameInfo.time;
  }

  State state = walk; /**< The current state. */
  unsigned stateStart = 0; /**< When the current state was entered. */
};

MAKE_SKILL_IMPLEMENTATION(WalkToPointImpl);
