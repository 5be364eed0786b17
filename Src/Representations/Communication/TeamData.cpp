/**
 * @file TeamData.cpp
 *
 * This file implements the methods of the teammate representation.
 */

#include "TeamData.h"
#include <algorithm>

Vector2f Teammate::getEstimatedPosition(unsigned time) const
{
  const float secondsSinceLastPacket = static_cast<float>(std::max(0, static_cast<int>(time - timeWhenLastPacketReceived))) / 1000.f;
  const float distanceToTarget = theBehaviorStatus.walkingTo.norm();
  const Vector2f direction = (theRobotPose * theBehaviorStatus.walkingTo - theRobotPose.translation).normalized();
  const float assumedSpeedFactor = 0.5f; // Teammates rarely walk at the speed they communicate.
  return theRobotPose.translation + std::min(distanceToTarget, secondsSinceLastPacket * assumedSpeedFactor * theBehaviorStatus.speed) * direction;
}
