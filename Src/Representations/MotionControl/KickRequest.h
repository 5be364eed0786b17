/**
 * @file KickRequest.h
 *
 * This file declares a representation of a request for the kick engine.
 */

#pragma once

#include "Tools/Math/Eigen.h"
#include "Tools/Streams/AutoStreamable.h"
#include "Tools/Streams/Enum.h"
#include <vector>

/** A point of a kick's trajectory that is changed while the kick is executed. */
STREAMABLE(DynPoint,
{
  DynPoint() = default;
  DynPoint(int limb, int phaseNumber, int duration, const Vector3f& translation, const Vector3f& angle, const Vector3f& odometryOffset);
  DynPoint(int limb, int phaseNumber, const Vector3f& translation, const int duration = -1);

  bool operator==(const DynPoint& other) const,

  (int)(0) limb, /**< The limb that is moved. */
  (int)(0) phaseNumber, /**< The phase of the kick. */
  (int)(0) duration, /**< The duration of the phase (in ms, -1: unchanged). */
  (Vector3f)(Vector3f::Zero()) translation, /**< The position of the limb (in mm). */
  (Vector3f)(Vector3f::Zero()) angle, /**< The orientation of the limb (in rad). */
  (Vector3f)(Vector3f::Zero()) odometryOffset, /**< The odometry of the phase. */
});

inline DynPoint::DynPoint(int limb, int phaseNumber, int duration, const Vector3f& translation, const Vector3f& angle, const Vector3f& odometryOffset) : limb(limb), phaseNumber(phaseNumber), duration(duration), translation(translation), angle(angle), odometryOffset(odometryOffset)
{}

inline DynPoint::DynPoint(int limb, int phaseNumber, const Vector3f& translation, const int duration) : limb(limb), phaseNumber(phaseNumber), duration(duration), translation(translation)
{}

inline bool DynPoint::operator==(const DynPoint& other) const
{
  return limb == other.limb && phaseNumber == other.phaseNumber && duration == other.duration &&
    translation == other.translation && angle == other.angle && odometryOffset == other.odometryOffset;
}

STREAMABLE(KickRequest,
{
  ENUM(KickMotionID,
  {,
    kickForwardFast,
    kickForwardFastLong,
    otherSideKick,
    stopBallStart,
    stopBallEnd,
    kickForwardAndUp,
    // the kick engine loads the kicks up to here
    newKick,
    none,
  });

  /**
   * The kick with a name.
   * @param name The name of the kick.
   * @return The kick, numOfKickMotionIDs if there is no kick with that name.
   */
  static KickMotionID getKickMotionFromName(const char* name),

  (KickMotionID)(none) kickMotionType, /**< The kick. */
  (bool)(false) mirror, /**< Whether left and right are swapped. */
  (bool)(false) armsBackFix, /**< Whether the arms are on the back. */
});
