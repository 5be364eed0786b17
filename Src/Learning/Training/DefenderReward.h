/**
 * @file Learning/Training/DefenderReward.h
 *
 * The reward of Eq. 2 of the paper: R(s) = (D - |p_robot - p_ball|) / D with D the field's
 * diagonal; 1 with the ball at the robot's feet, 0 at the far corner.
 */

#pragma once

#include "Tools/Math/Eigen.h"

inline float defenderReward(const Vector2f& robot, const Vector2f& ball, float fieldDiagonal)
{
  return (fieldDiagonal - (robot - ball).norm()) / fieldDiagonal;
}
