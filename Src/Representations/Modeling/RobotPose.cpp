/**
 * @file RobotPose.cpp
 *
 * This file implements the representation of the robot's pose on the field.
 */

#include "RobotPose.h"

const RobotPose& RobotPose::operator=(const Pose2f& other)
{
  static_cast<Pose2f&>(*this) = other;
  inversePose = other.inverse();
  return *this;
}

void RobotPose::onRead()
{
  inversePose = static_cast<const Pose2f&>(*this).inverse();
}

Pose2f RobotPose::inverse() const
{
  return inversePose;
}
