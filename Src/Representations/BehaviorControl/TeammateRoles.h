/**
 * @file TeammateRoles.h
 *
 * This file declares a representation of the role assignment of a team.
 */

#pragma once

#include "Tools/Streams/AutoStreamable.h"
#include <cstddef>
#include <vector>

STREAMABLE(TeammateRoles,
{
  /**
   * The role of a robot.
   * @param i The index of the robot (player number - 1).
   * @return Its role, -1 if none is assigned.
   */
  int operator[](const std::size_t i) const;

  /**
   * The role of a robot; the list grows (with -1) if needed.
   * @param i The index of the robot (player number - 1).
   * @return A reference to its role.
   */
  int& operator[](const std::size_t i),

  (std::vector<int>) roles, /**< The role of each robot (its index in the set of active players). */
  (int)(-1) captain, /**< The number of the robot that computed this assignment. */
  (unsigned)(0) timestamp, /**< When this assignment was computed (in ms). */
});
