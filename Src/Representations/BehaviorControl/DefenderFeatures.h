/**
 * @file Representations/BehaviorControl/DefenderFeatures.h
 *
 * The state the MCSDA defender decides on (Riccio, Capobianco, Nardi, RoboCup 2016): its own
 * position and the ball's position and velocity, all in the own team's field frame (own goal
 * at negative x), in mm and mm/s. A policy may also use four features derived from them and the
 * own goal's centre (not in the paper; Docs/MCSDA.md, "Goal-line features"): the robot's place
 * relative to the line from that goal centre to the ball.
 */

#pragma once

#include "Tools/Math/Eigen.h"
#include "Tools/Streams/AutoStreamable.h"
#include <algorithm>
#include <array>

/** The features as numbers: robot x, y, ball x, y, ball vx, vy. */
using DefenderFeatureValues = std::array<float, 6>;

/** The six, then the goal-line features: lateral offset, fraction along, robot - ball x, y. */
using DefenderFeatureVector = std::array<float, 10>;

STREAMABLE(DefenderFeatures,
{
  static constexpr int count = 6; /**< robot x, y, ball x, y, ball vx, vy: the paper's, as datasets store them */
  static constexpr int goalLineCount = 10; /**< With the goal-line features 6 .. 9. */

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

  /**
   * The six features and the goal-line features, given the own goal's centre (field frame):
   * 6 the robot's signed distance from the line from the goal centre through the ball (mm, positive
   * to the left of that direction), 7 its distance along that line as a fraction of the ball's
   * (0 at the goal, 1 level with the ball), 8 and 9 robot minus ball (mm).
   */
  DefenderFeatureVector goalLineValues(const Vector2f& ownGoal) const
  {
    const DefenderFeatureValues paper = values();
    DefenderFeatureVector result;
    for(std::size_t i = 0; i < paper.size(); ++i)
      result[i] = paper[i];
    const Vector2f toBall = ball - ownGoal;
    const Vector2f toRobot = robot - ownGoal;
    const float length = std::max(toBall.norm(), 1.f);
    const Vector2f along = toBall / length;
    result[6] = along.x() * toRobot.y() - along.y() * toRobot.x();
    result[7] = along.dot(toRobot) / length;
    result[8] = robot.x() - ball.x();
    result[9] = robot.y() - ball.y();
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
