/**
 * @file Representations/BehaviorControl/DefenderFeatures.h
 *
 * The state the MCSDA defender decides on (Riccio, Capobianco, Nardi, RoboCup 2016): its own
 * position and the ball's position and velocity, all in the own team's field frame (own goal
 * at negative x), in mm and mm/s.
 */

#pragma once

#include "Tools/Math/Eigen.h"
#include "Tools/Streams/AutoStreamable.h"
#include <array>

/** The features as numbers: robot x, y, ball x, y, ball vx, vy. */
using DefenderFeatureValues = std::array<float, 6>;

STREAMABLE(DefenderFeatures,
{
  static constexpr int count = 6; /**< robot x, y, ball x, y, ball vx, vy */

  /** The features as the classifier sees them, in the order above. */
  DefenderFeatureValues values() const
  {
    // (No braced lists: the macro would split them at their commas.)
    DefenderFeatureValues result;
    result[0] = robot.x();
    result[1] = robot.y();
    result[2] = ball.x();
    result[3] = ball.y();
    result[4] = ballVelocity.x();
    result[5] = ballVelocity.y();
    return result;
  }

  /** The same state seen from the other team's field frame (a half turn about the centre). */
  DefenderFeatures mirrored() const
  {
    DefenderFeatures other = *this;
    other.robot = -robot;
    other.ball = -ball;
    other.ballVelocity = -ballVelocity;
    return other;
  },

  (Vector2f)(Vector2f::Zero()) robot, /**< The defender's position (mm). */
  (Vector2f)(Vector2f::Zero()) ball, /**< The ball's position (mm). */
  (Vector2f)(Vector2f::Zero()) ballVelocity, /**< The ball's velocity (mm/s). */
});
