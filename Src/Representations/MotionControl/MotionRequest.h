/**
 * @file MotionRequest.h
 *
 * This file declares a representation of the motion that the behavior requests.
 */

#pragma once

#include "Representations/Configuration/KickInfo.h"
#include "Representations/Modeling/BallModel.h"
#include "Representations/MotionControl/KeyframeMotionRequest.h"
#include "Tools/Math/Angle.h"
#include "Tools/Math/Geometry.h"
#include "Tools/Math/Pose2f.h"
#include "Tools/Range.h"
#include "Tools/Streams/AutoStreamable.h"
#include <vector>

STREAMABLE(MotionRequest,
{
  ENUM(Motion,
  {,
    playDead, /**< No stiffness in any joint. */
    stand, /**< Stand. */
    walkAtAbsoluteSpeed, /**< Walk at walkSpeed (in mm/s and rad/s). */
    walkAtRelativeSpeed, /**< Walk at walkSpeed (ratios of the maximum speed). */
    walkToPose, /**< Walk to walkTarget. */
    walkToBallAndKick, /**< Walk to the ball and kick it. */
    dribble, /**< Dribble the ball. */
    getUp, /**< Get up. */
    keyframeMotion, /**< Execute keyframeMotionRequest. */
    replayWalk, /**< Replay recorded walk steps. */
  });

  /** How to walk around obstacles. */
  STREAMABLE(ObstacleAvoidance,
  {
    /** One obstacle on the path. */
    STREAMABLE(PathSegment,
    {,
      (Geometry::Circle) obstacle, /**< The obstacle to walk around (relative, in mm). */
      (bool)(false) clockwise, /**< Whether to walk around it clockwise. */
    }),

    (Vector2f)(Vector2f::Zero()) avoidance, /**< A direction that steers away from close obstacles. */
    (std::vector<PathSegment>) path, /**< The obstacles to walk around, in order. */
  });

  /**
   * Whether a walking motion is requested.
   * @return Whether motion is one of the walk types, dribble or replayWalk.
   */
  bool isWalking() const
  {
    return motion == walkAtAbsoluteSpeed || motion == walkAtRelativeSpeed || motion == walkToPose ||
           motion == walkToBallAndKick || motion == dribble || motion == replayWalk;
  },

  (Motion)(playDead) motion, /**< The requested motion. */

  (bool)(false) standHigh, /**< Whether to stand with stretched knees (stand). */

  (Pose2f) walkSpeed, /**< The speed: mm/s and rad/s for walkAtAbsoluteSpeed, ratios of the maximum otherwise (walk types, dribble). */
  (Pose2f) walkTarget, /**< The target (relative to the robot, walkToPose). */
  (bool)(false) keepTargetRotation, /**< Whether to reach the target rotation as soon as possible (walkToPose). */
  (ObstacleAvoidance) obstacleAvoidance, /**< The obstacles to avoid (walkTo*, dribble). */

  (Angle)(0_deg) targetDirection, /**< The direction the ball should go (relative, walkToBallAndKick, dribble). */
  (Rangea) directionPrecision, /**< The tolerated deviation from targetDirection (walkToBallAndKick, dribble). */
  (KickInfo::KickType)(KickInfo::forwardFastLeft) kickType, /**< The kick (walkToBallAndKick). */
  (float)(0.f) kickPower, /**< The power of the kick, 0 .. 1 (walkToBallAndKick). */
  (bool)(false) alignPrecisely, /**< Whether to align (and kick) more precisely, taking more time. */
  (bool)(true) preStepAllowed, /**< Whether an in-walk kick may have a pre-step. */
  (bool)(true) turnKickAllowed, /**< Whether a forward in-walk kick may turn. */

  (KeyframeMotionRequest) keyframeMotionRequest, /**< The keyframe motion (keyframeMotion). */

  (Pose2f) odometryData, /**< The odometry when the request was made. */
  (BallState) ballEstimate, /**< The ball estimate when the request was made. */
  (unsigned)(0) ballEstimateTimestamp, /**< When ballEstimate was computed (in ms). */
  (unsigned)(0) ballTimeWhenLastSeen, /**< When the ball was last seen (in ms). */
});
