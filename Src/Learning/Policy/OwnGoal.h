/**
 * @file Learning/Policy/OwnGoal.h
 *
 * The own goal's centre of a configuration's field, for deciding and learning outside a robot
 * with the defender's goal-line features (a robot's DefenderActionProvider takes it from its
 * FieldDimensions in the same way).
 */

#pragma once

#include "Tools/Math/Eigen.h"
#include <string>

/** The own goal's centre (field frame) of CONFIG's fieldDimensions.cfg; throws ConfigError if it is unreadable or bad. */
Vector2f configuredOwnGoal(const std::string& configDirectory);
