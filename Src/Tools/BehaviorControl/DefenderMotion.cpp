/**
 * @file Tools/BehaviorControl/DefenderMotion.cpp
 */

#include "DefenderMotion.h"
#include "Tools/Math/BHMath.h"
#include "Tools/Math/Constants.h"
#include <cmath>

std::vector<DefenderMotion::ParameterProblem> DefenderMotion::parameterProblems(const DefenderMotionParameters& parameters)
{
  std::vector<ParameterProblem> problems;
  // Written as "!(inside)" so that NaN is outside every range.
  if(!(parameters.walkSpeed > 0.f && parameters.walkSpeed <= 1.f))
    problems.push_back({"walkSpeed", parameters.walkSpeed, "within (0, 1]"});
  if(!(parameters.turnGain >= 0.f && std::isfinite(parameters.turnGain)))
    problems.push_back({"turnGain", parameters.turnGain, ">= 0"});
  if(!(parameters.feasibilityLookahead >= 0.f && std::isfinite(parameters.feasibilityLookahead)))
    problems.push_back({"feasibilityLookahead", parameters.feasibilityLookahead, ">= 0"});
  if(!std::isfinite(parameters.fieldMargin))
    problems.push_back({"fieldMargin", parameters.fieldMargin, "finite"});
  if(!(parameters.standBallAngle >= 0.f && parameters.standBallAngle <= pi))
    problems.push_back({"standBallAngle", parameters.standBallAngle, "within [0, pi]"});
  return problems;
}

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
