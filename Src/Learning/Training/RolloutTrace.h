/**
 * @file Learning/Training/RolloutTrace.h
 *
 * The course of one Monte Carlo rollout, for showing it (mcsda render, the paper's Fig. 2): where
 * the learner and the ball were at its start and at the end of each of its H steps, in world
 * coordinates. The ball at the start is the learner's estimate the rollout began from.
 */

#pragma once

#include "Tools/Math/Eigen.h"
#include <vector>

struct RolloutTrace
{
  std::vector<Vector2f> learner; /**< H + 1 positions, mm */
  std::vector<Vector2f> ball; /**< H + 1 positions, mm */
  float value = 0.f; /**< The rollout's return */

  void add(const Vector2f& learnerPosition, const Vector2f& ballPosition)
  {
    learner.push_back(learnerPosition);
    ball.push_back(ballPosition);
  }
};
