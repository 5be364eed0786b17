/**
 * @file Learning/Training/RolloutStart.h
 *
 * A state of the roll-in at which the learner decided: the true world (for the rollouts) and
 * the features the learner perceived (the state the label is given to); for back-ends that need
 * it, the whole match just before the frame in which the learner decided.
 */

#pragma once

#include "Representations/BehaviorControl/DefenderAction.h"
#include "Representations/BehaviorControl/DefenderFeatures.h"
#include "Simulation/Match/MatchSnapshot.h"
#include "Simulation/World/WorldState.h"
#include <memory>

struct RolloutStart
{
  WorldState world; /**< The simulator's state when the learner decided. */
  int learner = -1; /**< The learner's robot index. */
  int team = 0; /**< Its team: its own field frame is the features' frame. */
  DefenderFeatures features; /**< What it perceived. */
  DefenderAction::Action policyAction = DefenderAction::stand; /**< What the current policy chose. */
  std::shared_ptr<const MatchSnapshot> match; /**< The match before the decision's frame (RollIn::takeMatchSnapshots), else nullptr. */
  unsigned playingTime = 0; /**< The match's playing time at the decision, ms (MatchStatistics::playingTime). */
};
