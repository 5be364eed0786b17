/**
 * @file Tests/Unit/Learning/SyntheticSamples.h
 *
 * A learnable problem for the classifier tests: the action follows the ball by clear regions
 * (ball far left or right: move sideways; deep in the own half: fall back; far forward: move up;
 * else stand), optionally with a share of random labels.
 */

#pragma once

#include "Learning/Dataset/DefenderDataset.h"
#include <random>
#include <vector>

inline DefenderAction::Action syntheticAction(const DefenderFeatures& f)
{
  if(f.ball.y() > 500.f)
    return DefenderAction::moveLeft;
  if(f.ball.y() < -500.f)
    return DefenderAction::moveRight;
  if(f.ball.x() < -2500.f)
    return DefenderAction::moveDown;
  if(f.ball.x() > 2000.f)
    return DefenderAction::moveUp;
  return DefenderAction::stand;
}

inline std::vector<DefenderSample> syntheticSamples(std::size_t count, unsigned seed, double noise = 0.)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> x(-4500.f, 4500.f), y(-3000.f, 3000.f), v(-1000.f, 1000.f), unit(0.f, 1.f);
  std::uniform_int_distribution<int> action(0, DefenderAction::numOfActions - 1);
  std::vector<DefenderSample> samples(count);
  for(DefenderSample& sample : samples)
  {
    sample.features.robot = Vector2f(x(random), y(random));
    sample.features.ball = Vector2f(x(random), y(random));
    sample.features.ballVelocity = Vector2f(v(random), v(random));
    sample.action = unit(random) < noise ? static_cast<DefenderAction::Action>(action(random)) : syntheticAction(sample.features);
  }
  return samples;
}
