/**
 * @file BallSpecification.h
 *
 * This file declares a representation of the size of the ball and how it rolls.
 */

#pragma once

#include "Tools/Streams/AutoStreamable.h"
#include <cmath>

STREAMABLE(BallSpecification,
{
  /**
   * A speed above any speed the ball reaches in a game: the initial speed that lets the ball
   * roll kickDistanceUpperBound under the friction (v = sqrt(2 * |a| * s)).
   * @return The speed (in mm/s).
   */
  float ballSpeedUpperBound() const
  {
    return std::sqrt(2.f * -friction * 1000.f * kickDistanceUpperBound);
}
,

  (float)(50.f)radius, /**< The radius of the ball (in mm). */
  (float)(-0.13f)friction, /**< The deceleration of a rolling ball (negative, in m/s^2). */
  (float)(20000.f)kickDistanceUpperBound, /**< A distance longer than (but near to) the longest kick of a NAO (in mm). */
});
