/**
 * @file TurnToPoint.cpp
 *
 * This file implements the skill that turns the robot on the spot until it faces a point. The
 * angle is fixed when the skill starts (as in B-Human); the turn is measured with the robot
 * pose's rotation.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/Skills.h"
#include "Representations/Modeling/RobotPose.h"
#include <cmath>

SKILL_IMPLEMENTATION(TurnToPointImpl,
{,
  IMPLEMENTS(TurnToPoint),
  CALLS(TurnAngle),
  REQUIRES(RobotPose),
});

class TurnToPointImpl : public TurnToPointImplBase
{
  void execute(const TurnToPoint& p) override
  {
    theTurnAngleSkill(rotation, p.margin);
  }

  void reset(const TurnToPoint& p) override
  {
    rotation = p.target.angle();
    startRotation = theRobotPose.rotation;
  }

  /** Done when the rest of the turn is smaller than the margin. */
  bool isDone(const TurnToPoint& p) const override
  {
    return std::abs(Angle::normalize(startRotation + rotation - theRobotPose.rotation)) < p.margin;
  }

  Angle rotation; /**< The angle to turn, relative to the start. */
  Angle startRotation; /**< The rotation of the robot when the turn started. */
};

MAKE_SKILL_IMPLEMENTATION(TurnToPointImpl);
