/**
 * @file Tools/BehaviorControl/DefenderMotion.cpp
 */

#include "DefenderMotion.h"
#include "Tools/Math/BHMath.h"
#include <cmath>

bool DefenderMotion::isFeasible(DefenderAction::Action action, const Vector2f& positionOnField, const FieldDimensions& field, const DefenderMotionParameters& parameters)
{
  if(action == DefenderAction::stand)
    return true;
  const Vector2f next = positionOnField + DefenderAction::direction(action) * parameters.feasibilityLookahead;
  return std::abs(next.x()) <= field.xPosOpponentGroundLine + parameters.fieldMargin && std::abs(next.y()) <= field.yPosLeftSideline + parameters.fieldMargin;
}

DefenderWalk DefenderMotion::walk(DefenderAction::Action action, const Pose2f& poseOnField, const Vector2f& ballRelative, const FieldDimensions& field, const DefenderMotionParameters& parameters)
{
  if(!isFeasible(action, poseOnField.translation, field, parameters))
    action = DefenderAction::stand;
  const float toBall = ballRelative.squaredNorm() > 1.f ? ballRelative.angle() : 0.f;
  DefenderWalk result;
  result.stand = action == DefenderAction::stand && std::abs(toBall) < parameters.standBallAngle;
  if(!result.stand)
    result.speed = Pose2f(clip(parameters.turnGain * toBall, -1.f, 1.f), DefenderAction::direction(action).rotated(-poseOnField.rotation) * parameters.walkSpeed);
  return result;
}
