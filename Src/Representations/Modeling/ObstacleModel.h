/**
 * @file ObstacleModel.h
 *
 * This file declares the representation of the obstacles around the robot, as seen, felt with
 * the arms or detected with the foot bumpers.
 */

#pragma once

#include "Tools/Modeling/Obstacle.h"
#include "Tools/Streams/AutoStreamable.h"
#include <vector>

STREAMABLE(ObstacleModel,
{,
  (std::vector<Obstacle>) obstacles, /**< The obstacles (relative to the robot). */
});
