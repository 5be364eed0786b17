/**
 * @file KeyframeMotionRequest.h
 *
 * This file declares a representation of a request for a keyframe motion.
 */

#pragma once

#include "Tools/Streams/AutoStreamable.h"
#include "Tools/Streams/Enum.h"

STREAMABLE(KeyframeMotionRequest,
{
  /** The keyframe motions. */
  ENUM(KeyframeMotionID,
  {,
    decideAutomatic, /**< Get up, choosing the motion automatically. */
    front,
    back,
    fromSplit,
    recoverFast,
    recoverFromSideBack,
    recoverFromSideFront,
    recoverFromGenu,
    recoverFromSumo,
    recoverArmLeftFrontLyingOn,
    stand,
    sit,
    calibrateHalfSplit,
    calibrateSplit,

    // the motions below do not get the robot up
    firstNonGetUpAction,
    sitDown = firstNonGetUpAction,
    sitDownKeeper,
    keeperJumpLeft,
    genuflectFromSitting,
    genuflectStand,
    genuflectStandDefender,
    demoBannerWave,
    demoBannerWaveInitial,
  }),

  (KeyframeMotionID)(decideAutomatic) keyframeMotion, /**< The requested motion. */
  (bool)(false) mirror, /**< Whether left and right are swapped (ignored for getting up). */
});
