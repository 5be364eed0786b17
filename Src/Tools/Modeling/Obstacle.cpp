/**
 * @file Obstacle.cpp
 *
 * This file implements an obstacle.
 */

#include "Obstacle.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Tools/Module/Blackboard.h"
#include <stdexcept>

namespace
{
  /** The goal post radius of the current blackboard's FieldDimensions, or 55 mm. */
  float goalPostRadius()
  {
    try
    {
      const Blackboard& blackboard = Blackboard::getInstance();
      if(blackboard.exists("FieldDimensions"))
        return static_cast<const FieldDimensions&>(blackboard["FieldDimensions"]).goalPostRadius;
    }
    catch(const std::logic_error&)
    {
      // There is no current blackboard.
    }
    return 55.f;
  }
}

Obstacle::Obstacle(const Matrix2f& covariance, const Vector2f& center, const Vector2f& left, const Vector2f& right, const Vector2f& velocity,
  unsigned int lastSeen, Type type) : covariance(covariance), center(center), left(left), right(right), velocity(velocity), lastSeen(lastSeen), type(type)
{}

Obstacle::Obstacle(const Matrix2f& covariance, const Vector2f& center, unsigned int lastSeen, Type type) : covariance(covariance), center(center), velocity(Vector2f::Zero()), lastSeen(lastSeen), type(type)
{
  setLeftRight(type == goalpost ? goalPostRadius() : getRobotDepth());
}

void Obstacle::fusion2D(Obstacle& one, const Obstacle& other)
{
  const float det1 = one.covariance.determinant();
  const float det2 = other.covariance.determinant();
  if(det1 == 0.f || det2 == 0.f)
    return;
  const Matrix2f info1 = one.covariance.inverse();
  const Matrix2f info2 = other.covariance.inverse();
  const Matrix2f sum = info1 + info2;
  if(sum.determinant() == 0.f)
    return;
  Matrix2f fused = sum.inverse();
  // Keep the covariance symmetric despite rounding.
  fused(0, 1) = fused(1, 0) = (fused(0, 1) + fused(1, 0)) * 0.5f;
  const Vector2f center = fused * (info1 * one.center + info2 * other.center);
  if(!center.allFinite() || !fused.allFinite())
    return;
  one.center = center;
  one.covariance = fused;
}

void Obstacle::setLeftRight(const float radius)
{
  const Vector2f offset = center.normalized(radius);
  left = center + Vector2f(-offset.y(), offset.x());
  right = center + Vector2f(offset.y(), -offset.x());
}

bool Obstacle::isTeammate() const
{
  return type == teammate || type == fallenTeammate;
}

bool Obstacle::isOpponent() const
{
  return type == opponent || type == fallenOpponent;
}
