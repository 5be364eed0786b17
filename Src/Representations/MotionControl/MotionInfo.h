/**
 * @file MotionInfo.h
 *
 * This file declares a representation of what the motion is currently executing.
 */

#pragma once

#include "Representations/Configuration/KickInfo.h"
#include "Representations/MotionControl/KeyframeMotionRequest.h"
#include "Tools/Math/BHMath.h"
#include "Tools/Math/Pose2f.h"
#include "Tools/Motion/MotionPhase.h"
#include "Tools/Streams/AutoStreamable.h"

STREAMABLE(MotionInfo,
{
  /** Whether the executed phase is of a type. */
  bool isMotion(MotionPhase::Type motion) const
  {
    return executedPhase == motion;
}

/**
   * Whether the executed phase is of one of several types.
   * @param mask A bit set of MotionPhase::Type (bit(MotionPhase::stand) | ...).
   */
bool isMotion(unsigned mask) const
{
  return (bit(executedPhase) & mask) != 0;
}

/** Whether the robot kicks (with the kick engine or in the walk). */
bool isKicking() const
{
  return executedPhase == MotionPhase::kick || (executedPhase == MotionPhase::walk && isWalkPhaseInWalkKick);
}

/** Whether a keyframe motion is executed. */
bool isKeyframeMotion(KeyframeMotionRequest::KeyframeMotionID motion) const
{
  return executedPhase == MotionPhase::keyframeMotion && executedKeyframeMotion.keyframeMotion == motion;
}

/** Whether a keyframe motion is executed, mirrored or not. */
bool isKeyframeMotion(KeyframeMotionRequest::KeyframeMotionID motion, bool mirror) const
{
  return isKeyframeMotion(motion) && executedKeyframeMotion.mirror == mirror;
}
,

  (MotionPhase::Type)(MotionPhase::playDead)executedPhase, /**< The type of the phase being executed. */
  (bool)(false)isMotionStable, /**< Whether the motion is stable (e.g. the camera matrix can be trusted). */

  (Pose2f)speed, /**< The speed of the walk (in mm/s and rad/s). */
  (bool)(false)isWalkPhaseInWalkKick, /**< Whether the current walk step is an in-walk kick. */

  (unsigned)(0)lastKickTimestamp, /**< When the last kick ended (in ms). */
  (KickInfo::KickType)(KickInfo::numOfKickTypes)lastKickType, /**< The last kick executed (numOfKickTypes: none yet). */

  (unsigned)(0)getUpTryCounter, /**< The number of get up attempts before the current one. */

  (KeyframeMotionRequest)executedKeyframeMotion, /**< The keyframe motion being executed. */
});
