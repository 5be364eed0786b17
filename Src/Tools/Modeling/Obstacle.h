/**
 * @file Obstacle.h
 *
 * This file declares an obstacle: a robot or a goal post, with its extent and uncertainty.
 */

#pragma once

#include "Tools/Math/Eigen.h"
#include "Tools/Streams/AutoStreamable.h"

STREAMABLE(Obstacle,
{
  /** The kind of an obstacle (the order matters to the modules that classify obstacles). */
  ENUM(Type,
  {,
    goalpost,
    unknown,
    someRobot,
    opponent,
    teammate,
    fallenSomeRobot,
    fallenOpponent,
    fallenTeammate,
  });

  /**
   * The assumed depth (and half width) of a robot.
   * @return 80 mm.
   */
  static constexpr float getRobotDepth() { return 80.f; }

  /**
   * Fuses another estimate of the same obstacle into one (product of the two Gaussians).
   * Nothing changes if the covariances cannot be inverted.
   * @param one The obstacle that receives the fused center and covariance.
   * @param other The other estimate.
   */
  static void fusion2D(Obstacle& one, const Obstacle& other);

  /**
   * Sets left and right to the points at a distance from the center, perpendicular to the
   * direction of the center as seen from the robot.
   * @param radius The distance (in mm).
   */
  void setLeftRight(const float radius);

  /** Whether the obstacle is a (possibly fallen) teammate. */
  bool isTeammate() const;

  /** Whether the obstacle is a (possibly fallen) opponent. */
  bool isOpponent() const;

  Obstacle() = default;

  /** An obstacle with all attributes given. */
  Obstacle(const Matrix2f& covariance, const Vector2f& center, const Vector2f& left, const Vector2f& right, const Vector2f& velocity,
           unsigned int lastSeen, Type type);

  /**
   * An obstacle whose left and right points are computed: robots are getRobotDepth() wide on either
   * side, goal posts the goal post radius of the FieldDimensions on the current blackboard (55 mm
   * if there is none).
   */
  Obstacle(const Matrix2f& covariance, const Vector2f& center, unsigned int lastSeen = 0, Type type = Type::teammate),

  (Matrix2f)(Matrix2f::Identity()) covariance, /**< The covariance of the center. */
  (Vector2f)(Vector2f::Zero()) center, /**< The center (in mm). */
  (Vector2f)(Vector2f::Zero()) left, /**< The left edge as seen from the robot (in mm). */
  (Vector2f)(Vector2f::Zero()) right, /**< The right edge as seen from the robot (in mm). */
  (Vector2f)(Vector2f::Zero()) velocity, /**< The velocity (in mm per ms). */
  (unsigned int)(0) lastSeen, /**< When the obstacle was last measured (in ms). */
  (Type)(unknown) type, /**< The kind of obstacle. */
});
