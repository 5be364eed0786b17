/**
 * @file Learning/Training/DefenderReward.h
 *
 * The reward of a state in the rollouts. The paper's (Eq. 2): R(s) = (D - |p_robot - p_ball|) / D
 * with D the field's diagonal; 1 with the ball at the robot's feet, 0 at the far corner. With
 * mcsda.cfg's `reward` weights it is w_ball * that + w_goalSide * (D - d) / D, d the distance of the
 * robot to the segment from the ball to the centre of its own goal: 1 where it stands between the
 * ball and its goal (Docs/MCSDA.md, "Reward terms"). The paper's weights are 1 and 0.
 */

#pragma once

#include "Tools/Math/Eigen.h"
#include "Tools/Math/Geometry.h"
#include "Tools/Streams/AutoStreamable.h"

STREAMABLE(RewardWeights,
{,
  (float)(1.f) ballProximity, /**< The paper's term: near the ball. */
  (float)(0.f) goalSide, /**< Near the segment from the ball to the own goal's centre: covering the goal. */
});

/** The paper's reward (Eq. 2). */
inline float defenderReward(const Vector2f& robot, const Vector2f& ball, float fieldDiagonal)
{
  return (fieldDiagonal - (robot - ball).norm()) / fieldDiagonal;
}

/** The weighted reward; positions in the learner's own field frame, ownGoal the centre of its goal line. */
inline float defenderReward(const RewardWeights& weights, const Vector2f& robot, const Vector2f& ball, const Vector2f& ownGoal, float fieldDiagonal)
{
  float reward = weights.ballProximity == 1.f ? defenderReward(robot, ball, fieldDiagonal) : weights.ballProximity * defenderReward(robot, ball, fieldDiagonal);
  if(weights.goalSide != 0.f)
    reward += weights.goalSide * (fieldDiagonal - Geometry::getDistanceToEdge(Geometry::Line(ball, ownGoal - ball), robot)) / fieldDiagonal;
  return reward;
}
