/**
 * @file PlayerRole.h
 *
 * This file declares a representation of the role of a player.
 */

#pragma once

#include "Tools/Streams/AutoStreamable.h"
#include "Tools/Streams/Enum.h"

STREAMABLE(PlayerRole,
{
  ENUM(RoleType,
  {,
    none,
    goalkeeper,
    ballPlayer,

    // the supporter roles of 2019
    firstSupporterRole,
    supporter0 = firstSupporterRole,
    supporter1,
    supporter2,
    supporter3,
    supporter4,
  });

  /** Whether the robot is the goalkeeper. */
  bool isGoalkeeper() const
  {
    return role == goalkeeper;
  }

  /** Whether the robot plays the ball. */
  bool playsTheBall() const
  {
    return role == ballPlayer;
  }

  /**
   * The index of the robot among the supporters.
   * @return 0 for supporter0 and so on, -1 if the robot is not a supporter.
   */
  int supporterIndex() const
  {
    return role < firstSupporterRole ? -1 : static_cast<int>(role) - static_cast<int>(firstSupporterRole);
  },

  (RoleType)(none) role, /**< The role. */
  (int)(0) numOfActiveSupporters, /**< The number of supporters that are not penalized. */
});
