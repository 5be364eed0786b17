/**
 * @file TimeToReachBall.h
 *
 * This file declares a representation of the estimated time when the robot reaches the ball.
 */

#pragma once

#include "Tools/Streams/AutoStreamable.h"
#include <limits>

STREAMABLE(TimeToReachBall,
{,
  (unsigned)(std::numeric_limits<unsigned>::max()) timeWhenReachBall, /**< When the robot will reach the ball (in ms). */
  (unsigned)(std::numeric_limits<unsigned>::max()) timeWhenReachBallStriker, /**< The same, if the robot were the ball player (in ms). */
});
