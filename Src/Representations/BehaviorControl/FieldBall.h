/**
 * @file FieldBall.h
 *
 * This file declares a representation of the ball in the terms the behavior needs: in field
 * and robot coordinates, from the own and the team's estimate, and where it will stop.
 */

#pragma once

#include "Tools/Math/Eigen.h"
#include "Tools/Streams/AutoStreamable.h"
#include <limits>

STREAMABLE(FieldBall,
{
  /**
   * Whether the robot has seen the ball recently.
   * @param timeInterval How long ago it may have been seen at most (in ms).
   * @return Whether timeSinceBallWasSeen is at most timeInterval.
   */
  bool ballWasSeen(int timeInterval = 500) const;

  /**
   * The ball position in field coordinates, from the own estimate unless that is outdated (not
   * seen within ballSeenTimeout or disappeared for longer than ballDisappearedTimeout) and the team
   * ball is more recent.
   * @param ballSeenTimeout How long ago the robot must have seen the ball to use its own estimate (in ms).
   * @param ballDisappearedTimeout How long the ball may have been missing at most to use the own estimate (in ms).
   * @return The position (in mm).
   */
  Vector2f recentBallPositionOnField(const int ballSeenTimeout = 1000, const int ballDisappearedTimeout = 100) const;

  /** As recentBallPositionOnField, but relative to the robot. */
  Vector2f recentBallPositionRelative(const int ballSeenTimeout = 1000, const int ballDisappearedTimeout = 100) const;

  /** As recentBallPositionOnField, but where the ball will stop. */
  Vector2f recentBallEndPositionOnField(const int ballSeenTimeout = 1000, const int ballDisappearedTimeout = 100) const;

  /** As recentBallPositionRelative, but where the ball will stop. */
  Vector2f recentBallEndPositionRelative(const int ballSeenTimeout = 1000, const int ballDisappearedTimeout = 100) const;

  /**
   * The ball position in field and robot coordinates, chosen as in recentBallPositionOnField.
   * @param ballPositionOnField Receives the position in field coordinates.
   * @param ballPositionRelative Receives the position relative to the robot.
   */
  void recentBallPositions(Vector2f& ballPositionOnField, Vector2f& ballPositionRelative, const int ballSeenTimeout = 1000, const int ballDisappearedTimeout = 100) const;

  /**
   * Where the ball will stop in field and robot coordinates, chosen as in recentBallPositionOnField.
   * @param ballEndPositionOnField Receives the end position in field coordinates.
   * @param ballEndPositionRelative Receives the end position relative to the robot.
   */
  void recentBallEndPositions(Vector2f& ballEndPositionOnField, Vector2f& ballEndPositionRelative, const int ballSeenTimeout = 1000, const int ballDisappearedTimeout = 100) const,

  (Vector2f)(Vector2f::Zero()) positionOnField, /**< The ball position (field coordinates). */
  (Vector2f)(Vector2f::Zero()) positionRelative, /**< The ball position (relative to the robot). */
  (Vector2f)(Vector2f::Zero()) positionOnFieldClipped, /**< The ball position clipped to the field lines (field coordinates). */
  (Vector2f)(Vector2f::Zero()) positionRelativeClipped, /**< The ball position clipped to the field lines (relative to the robot). */
  (Vector2f)(Vector2f::Zero()) endPositionOnField, /**< Where the ball will stop (field coordinates). */
  (Vector2f)(Vector2f::Zero()) endPositionRelative, /**< Where the ball will stop (relative to the robot). */
  (Vector2f)(Vector2f::Zero()) teamPositionOnField, /**< The team's ball position (field coordinates). */
  (Vector2f)(Vector2f::Zero()) teamPositionRelative, /**< The team's ball position (relative to the robot). */
  (Vector2f)(Vector2f::Zero()) teamEndPositionOnField, /**< Where the team's ball will stop (field coordinates). */
  (Vector2f)(Vector2f::Zero()) teamEndPositionRelative, /**< Where the team's ball will stop (relative to the robot). */
  (int)(0) timeSinceBallWasSeen, /**< Time since the robot saw the ball (in ms). */
  (int)(0) timeSinceBallDisappeared, /**< Time since the ball disappeared (in ms). */
  (int)(0) timeSinceTeamBallWasValid, /**< Time since the team ball was valid (in ms). */
  (bool)(false) isRollingTowardsOpponentGoal, /**< The ball will cross the opponent goal line between the posts. */
  (bool)(false) isRollingTowardsOwnGoal, /**< The ball will cross the own goal line between the posts. */
  (bool)(false) isInsideOwnPenaltyArea, /**< The ball is inside the own penalty area. */
  (float)(0.f) distanceToOwnPenaltyArea, /**< The distance of the ball to the own penalty area: 0 inside, -1 if unknown (in mm). */
  (Vector2f)(Vector2f::Zero()) intersectionPositionWithOwnYAxis, /**< Where a rolling ball will pass the robot's y axis (relative); zero if it will not. */
  (float)(std::numeric_limits<float>::max()) timeUntilIntersectsOwnYAxis, /**< When a rolling ball will pass the robot's y axis; float max if it will not (in s). */
});
