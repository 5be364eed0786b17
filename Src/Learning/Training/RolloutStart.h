/**
 * @file Learning/Training/RolloutStart.h
 *
 * A state of the roll-in at which the learner decided: the true world (for the rollouts) and
 * the features the learner perceived (the state the label is given to).
 */

#pragma once

#include "Representations/BehaviorControl/DefenderAction.h"
#include "Representations/BehaviorControl/DefenderFeatures.h"
#include "Simulation/World/WorldState.h"

struct RolloutStart
{
  WorldState world; /**< The simulator's state when the learner decided. */
  int learner = -1; /**< The learner's robot index. */
  int team = 0; /**< Its team: its own field frame is the features' frame. */
  DefenderFeatures features; /**< What it perceived. */
  DefenderAction::Action policyAction = DefenderAction::stand; /**< What the current policy chose. */
};
