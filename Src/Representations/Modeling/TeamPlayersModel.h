/**
 * @file TeamPlayersModel.h
 *
 * This file declares the representation of the obstacles known to the whole team.
 */

#pragma once

#include "Tools/Modeling/Obstacle.h"
#include "Tools/Streams/AutoStreamable.h"
#include <vector>

STREAMABLE(TeamPlayersModel,
{,
  (std::vector<Obstacle>) obstacles, /**< The combined obstacles (field coordinates) with their covariances. */
});
