/**
 * @file ArmKeyFrameRequest.h
 *
 * This file declares a representation of a request for keyframe motions of the arms.
 */

#pragma once

#include "Tools/RobotParts/Arms.h"
#include "Tools/Streams/AutoStreamable.h"
#include "Tools/Streams/EnumIndexedArray.h"

STREAMABLE(ArmKeyFrameRequest,
{
  /** The arm motions (in the order of the arm keyframe engine's configuration). */
  ENUM(ArmKeyFrameId,
  {,
    useDefault, /**< No arm motion: the arms move as the walk or stand wants. */
    back, /**< The arms on the back. */
    raiseArm, /**< Raise the arm. */
    keeperStand, /**< The goalkeeper's arm pose. */
    reverse, /**< Undo the current arm motion. */
  });

  /** The request for one arm. */
  STREAMABLE(Arm,
  {,
    (ArmKeyFrameRequest::ArmKeyFrameId)(useDefault) motion, /**< The motion. */
    (bool)(false) fast, /**< Whether the motion jumps to its states without interpolation. */
  }),

  (ENUM_INDEXED_ARRAY(Arm, Arms::Arm)) arms, /**< The request for each arm. */
});
