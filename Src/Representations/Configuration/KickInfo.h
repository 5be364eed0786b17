/**
 * @file KickInfo.h
 *
 * This file declares a representation of the kicks the robot can execute and where each of them
 * needs the ball to be.
 */

#pragma once

#include "Representations/MotionControl/KickRequest.h"
#include "Tools/Math/Angle.h"
#include "Tools/Math/Eigen.h"
#include "Tools/Motion/MotionPhase.h"
#include "Tools/Range.h"
#include "Tools/Streams/AutoStreamable.h"
#include "Tools/Streams/Enum.h"
#include "Tools/Streams/EnumIndexedArray.h"

STREAMABLE(KickInfo,
{
  ENUM(KickType,
  {,
    forwardFastRight,
    forwardFastLeft,
    forwardFastRightLong,
    forwardFastLeftLong,
    walkForwardsRight,
    walkForwardsLeft,
    walkForwardsRightLong,
    walkForwardsLeftLong,
    walkSidewardsRightFootToRight,
    walkSidewardsLeftFootToLeft,
    walkTurnRightFootToLeft,
    walkTurnLeftFootToRight,
    walkForwardStealBallLeft,
    walkForwardStealBallRight,
    walkForwardsRightAlternative,
    walkForwardsLeftAlternative,

    // the kicks up to here are shown in the KickView
    newKick,
  });

  /** The properties of one kick. */
  STREAMABLE(Kick,
  {,
    (KickInfo::KickType)(KickInfo::forwardFastRight) kickType, /**< The kick. */
    (Angle)(0_deg) rotationOffset, /**< The direction of the kick relative to the robot. */
    (Vector2f)(Vector2f::Zero()) ballOffset, /**< Where the ball must be relative to the robot (in mm). */
    (Rangef)(0.f, 0.f) range, /**< How far the ball rolls (in mm). */
    (Rangef)(0.f, 0.f) ballVelocity, /**< The speed of the ball after the kick (in mm/s). */
    (Rangef)(0.f, 0.f) exclusionRange, /**< Distances for which the kick is not used (in mm). */
    (unsigned)(0) executionTime, /**< The time the kick takes, or a penalty for poor kicks (in ms). */
    (Angle)(0_deg) postRotationOffset, /**< The direction of the ball relative to the robot after the kick. */
    (MotionPhase::Type)(MotionPhase::kick) motion, /**< The motion phase that executes the kick. */
    (KickRequest::KickMotionID)(KickRequest::none) kickMotionType, /**< The kick of the kick engine (if motion is kick). */
    (bool)(false) mirror, /**< Whether the kick engine's kick is mirrored. */
  });

  /** Every kick knows its type; the rest is configured. */
  KickInfo();

  /**
   * The properties of a kick.
   * @param kickType The kick.
   */
  const KickInfo::Kick& operator[](const KickInfo::KickType kickType) const
  {
    return kicks[kickType];
  },

  (ENUM_INDEXED_ARRAY(Kick, KickType)) kicks, /**< The properties of all kicks. */
});

inline KickInfo::KickInfo()
{
  FOREACH_ENUM(KickType, kickType)
  kicks[kickType].kickType = kickType;
}
