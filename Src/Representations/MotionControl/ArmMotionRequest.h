/**
 * @file ArmMotionRequest.h
 *
 * This file declares a representation of the motions requested for the arms.
 */

#pragma once

#include "Representations/MotionControl/ArmKeyFrameRequest.h"
#include "Tools/Math/Eigen.h"
#include "Tools/RobotParts/Arms.h"
#include "Tools/Streams/AutoStreamable.h"
#include "Tools/Streams/EnumIndexedArray.h"

STREAMABLE(ArmMotionRequest,
{
  ENUM(ArmRequest,
  {,
    none, /**< The arm moves with the motion of the legs. */
    keyFrame, /**< The arm executes armKeyFrameRequest. */
    pointAt, /**< The arm points at pointToPointAt. */
  });

  ArmMotionRequest()
  {
    armMotion[Arms::left] = armMotion[Arms::right] = none;
  },

  (ENUM_INDEXED_ARRAY(ArmMotionRequest::ArmRequest, Arms::Arm)) armMotion, /**< The motion of each arm. */
  (ArmKeyFrameRequest) armKeyFrameRequest, /**< The keyframe motions. */
  (Vector3f)(Vector3f::Zero()) pointToPointAt, /**< The point to point at (relative to the robot, in mm). */
});
