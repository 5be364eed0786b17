/**
 * @file BallModel.h
 *
 * This file declares the representation of the robot's own estimate of the ball.
 */

#pragma once

#include "Tools/Math/Eigen.h"
#include "Tools/Streams/AutoStreamable.h"

/**
 * @struct BallState
 * Position and velocity of the ball relative to the robot.
 */
STREAMABLE(BallState,
{,
  (Vector2f)(Vector2f::Zero()) position, /**< The position relative to the robot (in mm). */
  (Vector2f)(Vector2f::Zero()) velocity, /**< The velocity relative to the robot (in mm/s). */
  (float)(0) rotation, /**< The rotation of the ball (in rad/s). */
  (float)(50) radius, /**< The assumed radius (in mm). */
  (Matrix2f)(Matrix2f::Identity()) covariance, /**< The covariance of the position. */
});

/**
 * @struct BallModel
 * What the robot knows about the ball from its own observations.
 */
STREAMABLE(BallModel,
{,
  (Vector2f)(Vector2f::Zero()) lastPerception, /**< Where the ball was seen last (relative, in mm). */
  (BallState) estimate, /**< The estimated state; propagated while the ball is not seen. */
  (unsigned)(0) timeWhenLastSeen, /**< When the ball was seen last (in ms). */
  (unsigned)(0) timeWhenDisappeared, /**< When the ball was not seen although it should have been visible (in ms). */
  (unsigned char)(0) seenPercentage, /**< How often the ball was seen in the recent past (0 .. 100). */
});

/** The ball model as known by an external source of ground truth. */
STREAMABLE_WITH_BASE(GroundTruthBallModel, BallModel,
{,
});
