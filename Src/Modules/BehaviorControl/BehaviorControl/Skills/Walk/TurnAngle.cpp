/**
 * @file TurnAngle.cpp
 *
 * This file implements the skill that turns the robot on the spot by an angle. B-Human measures
 * the turn with the odometry; this host measures it with the robot pose's rotation (the same
 * for a turn on the spot).
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/Skills.h"
#include "Representations/Modeling/RobotPose.h"
#include <cmath>

SKILL_IMPLEMENTATION(TurnAngleImpl,
{,
  IMPLEMENTS(TurnAngle),
  CALLS(WalkToPoint),
  REQUIRES(RobotPose),
});

class TurnAngleImpl : public TurnAngleImplBase
{
  void execute(const TurnAngle& p) override
  {
    theWalkToPointSkill(Pose2f(remainingAngle(p)));
  }

  void reset(const TurnAngle&) override
  {
    startRotation = theRobotPose.rotation;
  }

  /** Done when the rest of the turn is smaller than the margin. */
  bool isDone(const TurnAngle& p) const override
  {
    return std::abs(remainingAngle(p)) < p.margin;
  }

  /** The angle still to turn. */
  Angle remainingAngle(const TurnAngle& p) const
  {
    return Angle::normalize(startRotation + p.angle - theRobotPose.rotation);
  }

  Angle startRotation; /**< The rotation of the robot when the turn started. */
};

MAKE_SKILL_IMPLEMENTATION(TurnAngleImpl);
