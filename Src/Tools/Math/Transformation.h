/**
 * @file Tools/Math/Transformation.h
 *
 * Declares the namespace Transformation: conversions between robot-relative and field coordinates.
 */

#pragma once

#include "Tools/Math/Eigen.h"
#include "Tools/Math/Pose2f.h"
#include <cmath>

namespace Transformation
{
  /**
   * Converts a position relative to the robot into field coordinates.
   * @param rp The robot pose on the field.
   * @param relPos The position relative to the robot.
   * @return rp * relPos.
   */
  inline Vector2f robotToField(const Pose2f& rp, const Vector2f& relPos)
  {
    return rp * relPos;
  }

  /**
   * Converts a position in field coordinates into one relative to the robot.
   * @param rp The robot pose on the field.
   * @param fieldPos The position on the field.
   * @return rp.inverse() * fieldPos.
   */
  inline Vector2f fieldToRobot(const Pose2f& rp, const Vector2f& fieldPos)
  {
    const float s = std::sin(rp.rotation);
    const float c = std::cos(rp.rotation);
    const Vector2f offset = fieldPos - rp.translation;
    return Vector2f(c * offset.x() + s * offset.y(), c * offset.y() - s * offset.x());
  }
}
