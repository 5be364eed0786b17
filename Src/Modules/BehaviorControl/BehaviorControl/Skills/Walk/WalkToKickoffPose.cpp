/**
 * @file WalkToKickoffPose.cpp
 *
 * This file implements the skill that walks to the kick-off pose in the ready state and waits
 * there. As in B-Human, the robot walks to the pose (looking around but ignoring the ball),
 * approaches its last 200 mm slowly until it is within 40 mm and 5 degrees, stands, and stands
 * high after a second; it walks again when it is pushed more than 300 mm or 15 degrees away.
 * Simpler than B-Human's: there is no emergency turn when the ready state is about to end, the
 * final approach is the same inside and outside the center circle, and the walk takes the
 * direct way (see WalkToPoint).
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/Skills.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Modeling/RobotPose.h"
#include <cmath>

SKILL_IMPLEMENTATION(WalkToKickoffPoseImpl,
{,
  IMPLEMENTS(WalkToKickoffPose),
  CALLS(LookActive),
  CALLS(Stand),
  CALLS(WalkToPoint),
  REQUIRES(FrameInfo),
  REQUIRES(RobotPose),
});

class WalkToKickoffPoseImpl : public WalkToKickoffPoseImplBase
{
  /** The states of the skill. */
  enum State
  {
    walkToKickoffPose, /**< Walking to the pose. */
    adjustToFinalPose, /**< Approaching the pose slowly. */
    stand, /**< Standing at the pose. */
    standHigh, /**< Standing at the pose with stretched knees. */
  };

  void execute(const WalkToKickoffPose& p) override
  {
    const Pose2f targetRelative = theRobotPose.inversePose * p.target;
    const float distance = targetRelative.translation.norm();
    const float angle = std::abs(Angle::normalize(targetRelative.rotation));
    const int stateTime = theFrameInfo.getTimeSince(stateStart);

    switch(state)
    {
      case walkToKickoffPose:
        if(distance < 200.f)
          setState(adjustToFinalPose);
        break;
      case adjustToFinalPose:
        if(stateTime > 1000 && distance < 40.f && angle < 5_deg)
          setState(stand);
        break;
      case stand:
        if(distance > 300.f || angle > 15_deg)
          setState(walkToKickoffPose);
        else if(theStandSkill.isDone() && stateTime > 1000)
          setState(standHigh);
        break;
      case standHigh:
        if(distance > 300.f || angle > 15_deg)
          setState(walkToKickoffPose);
        break;
    }

    theLookActiveSkill(/* withBall: */ false, /* ignoreBall: */ true);
    switch(state)
    {
      case walkToKickoffPose:
        theWalkToPointSkill(targetRelative, 1.f, /* rough: */ distance < 500.f, false, false, /* disableStanding: */ true);
        break;
      case adjustToFinalPose:
        theWalkToPointSkill(targetRelative, 0.7f, /* rough: */ true, false, false, /* disableStanding: */ true);
        break;
      case stand:
        theStandSkill();
        break;
      case standHigh:
        theStandSkill(/* high: */ true);
        break;
    }
  }

  void reset(const WalkToKickoffPose&) override
  {
    setState(walkToKickoffPose);
  }

  /** Done while the robot stands at the pose. */
  bool isDone(const WalkToKickoffPose&) const override
  {
    return state == stand || state == standHigh;
  }

  void setState(State newState)
  {
    state = newState;
    stateStart = theFrameInfo.time;
  }

  State state = walkToKickoffPose; /**< The current state. */
  unsigned stateStart = 0; /**< When the current state was entered. */
};

MAKE_SKILL_IMPLEMENTATION(WalkToKickoffPoseImpl);
