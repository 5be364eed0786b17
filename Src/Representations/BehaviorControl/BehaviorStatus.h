/**
 * @file BehaviorStatus.h
 *
 * This file declares a representation of what the behavior is currently doing.
 */

#pragma once

#include "Tools/Math/Eigen.h"
#include "Tools/Streams/AutoStreamable.h"
#include "Tools/Streams/Enum.h"

STREAMABLE(BehaviorStatus,
{
  ENUM(Activity,
  {,
    unknown,

    afterInterceptBall,
    fallen,
    finished,
    initial,
    lookAroundAfterPenalty,
    set,

    codeReleaseKickAtGoal,
    codeReleasePositionForKickOff,

    calibrationFinished,

    // Roles of the host's own behavior (not in B-Human 2021)
    goalkeeper,
    defender,
    striker,
    supporter,
    mcsdaDefender,
  });

  /**
   * Whether the activity means that the robot searches for the ball.
   * @return false (no activity means that).
   */
  bool searchesForBall() const
  {
    return false;
  },

  (Activity)(unknown) activity, /**< What the robot is doing. */
  (int)(-1) passTarget, /**< The number of the player the robot passes to, -1 if none. */
  (Vector2f)(Vector2f::Zero()) walkingTo, /**< Where the robot walks to (relative, in mm). */
  (float)(0.f) speed, /**< The robot's speed (in mm/s). */
  (Vector2f)(Vector2f::Zero()) shootingTo, /**< Where the robot kicks the ball to (relative, in mm). */
});
