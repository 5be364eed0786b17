/**
 * @file WalkPotentialField.cpp
 *
 * This file implements the skill that walks to a field position along a potential field. B-Human's
 * field also steers a supporter around the lines between the supported player, the ball and the
 * goal and keeps robots out of crowded penalty areas; this host's field is simpler: it attracts to
 * the target (at most 200 mm, less within 500 mm of it) and repels from every teammate that is
 * not penalized and not the goalkeeper (up to 350 mm, within 800 mm); playerNumber is ignored.
 * The rotation while walking is chosen as in B-Human: between the walk direction and the ball
 * (ballFactor), at most 45 degrees away from the ball, and near the target towards the ball (or
 * to rotation with useRotation).
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/FieldBall.h"
#include "Representations/BehaviorControl/Skills.h"
#include "Representations/Communication/TeamData.h"
#include "Representations/Modeling/RobotPose.h"
#include <algorithm>
#include <cmath>

SKILL_IMPLEMENTATION(WalkPotentialFieldImpl,
{,
  IMPLEMENTS(WalkPotentialField),
  CALLS(WalkToPoint),
  REQUIRES(FieldBall),
  REQUIRES(RobotPose),
  REQUIRES(TeamData),
  DEFINES_PARAMETERS(
  {,
    (float)(250.f) alignDistance, /**< Closer to the target than this, the robot turns fully to the ball or to the requested rotation (mm). */
    (Angle)(45_deg) maxBallAngleOffset, /**< When not walking straight, the ball stays within this angle of the robot's heading. */
    (float)(200.f) maxAttraction, /**< The largest attraction of the target (mm). */
    (float)(500.f) slowDownRadius, /**< Within this distance of the target, the attraction shrinks (mm). */
    (float)(350.f) teammateRejection, /**< The largest rejection of a teammate (mm). */
    (float)(800.f) teammateRadius, /**< The distance up to which teammates repel (mm). */
  }),
});

class WalkPotentialFieldImpl : public WalkPotentialFieldImplBase
{
  void execute(const WalkPotentialField& p) override
  {
    const Vector2f fieldOnField = calculatePotentialField(theRobotPose.translation, p.target);
    const Vector2f targetRelative = Vector2f(fieldOnField).rotate(-theRobotPose.rotation);
    if(p.straight)
    {
      theWalkToPointSkill(Pose2f(targetRelative.angle(), targetRelative));
      return;
    }

    const Angle ballAngle = theFieldBall.recentBallPositionRelative(3000).angle();
    Angle walkAngle = Angle::normalize(targetRelative.angle() + p.ballFactor * Angle::normalize(ballAngle - targetRelative.angle()));
    if(std::abs(Angle::normalize(walkAngle - ballAngle)) > maxBallAngleOffset)
      walkAngle = Angle::normalize(Angle::normalize(walkAngle - ballAngle) > 0.f ? ballAngle + maxBallAngleOffset : ballAngle - maxBallAngleOffset);
    if(targetRelative.squaredNorm() < sqr(alignDistance))
      walkAngle = p.useRotation ? Angle(p.rotation) : ballAngle;

    theWalkToPointSkill(Pose2f(walkAngle, targetRelative), 1.f, /* rough: */ false, /* disableObstacleAvoidance: */ false,
      /* disableAligning: */ std::abs(walkAngle) > 10_deg || p.useRotation);
  }

  /**
   * The potential field at a position.
   * @param position The position (field coordinates).
   * @param target The target (field coordinates).
   * @return The walk vector (field coordinates).
   */
  Vector2f calculatePotentialField(const Vector2f& position, const Vector2f& target) const
  {
    Vector2f toTarget = target - position;
    Vector2f result = toTarget.normalize(std::min(maxAttraction, toTarget.norm() * maxAttraction / slowDownRadius));
    for(const Teammate& teammate : theTeamData.teammates)
      if(teammate.status != Teammate::PENALIZED && !teammate.isGoalkeeper)
      {
        Vector2f away = position - teammate.theRobotPose.translation;
        result += away.normalize(std::max(0.f, teammateRejection - away.norm() * teammateRejection / teammateRadius));
      }
    return result;
  }
};

MAKE_SKILL_IMPLEMENTATION(WalkPotentialFieldImpl);
