/**
 * @file ConfiguredOwnGoal.h
 *
 * The own goal's centre of the shipped configuration's field, read once, for the tests that let
 * a policy decide (DefenderPolicy::decide takes it for the goal-line features).
 */

#pragma once

#include "Learning/Policy/OwnGoal.h"
#include <string>

inline const Vector2f& shippedOwnGoal()
{
  static const Vector2f goal = configuredOwnGoal(std::string(MCSDA_SOURCE_DIR) + "/Config");
  return goal;
}
