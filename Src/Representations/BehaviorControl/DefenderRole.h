/**
 * @file Representations/BehaviorControl/DefenderRole.h
 *
 * Which player of the team is its defender: the one place that says so (DefenderPolicyProvider's
 * parameter defenderNumber). B-Human 2021 assigns no roles, so the defender is chosen by player
 * number, as RobotInfo::isGoalkeeper() chooses the keeper; the MCSDA card, the baseline defender
 * card and the baseline role assignment all read it from here.
 *
 * @author mcsda
 */

#pragma once

#include "Tools/Streams/AutoStreamable.h"

STREAMABLE(DefenderRole,
{,
  (int)(-1) defenderNumber, /**< The player number of the team's defender (-1: none). */
  (bool)(false) isDefender, /**< Whether this robot is the defender (RobotInfo::number == defenderNumber). */
});
