/**
 * @file Learning/Training/Rollouts/FullMatch/FullMatchRollout.h
 *
 * The rollout back-end `fullMatch`: the whole match goes on from a snapshot taken just before the
 * learner's decision (MatchSnapshot: every robot keeps thinking — teammates, opponents, the
 * referee, team communication, perception). In the decision's frame the learner chooses the
 * evaluated action (its policy replaced by one that always chooses it), then its own policy
 * decides, exactly as in a match. The reward of each of the H steps is taken one decision period
 * after the previous one. With `reseed`, every random generator of the copy is reseeded from the
 * rollout's stream (the same for every action: common random numbers), so the K rollouts are K
 * futures of the state; without, all K are the match's own future. The learner's ball estimate
 * is its own perception, so ballPositionNoise and ballVelocityNoise are not used. Its parameters:
 * Config/Learning/Rollouts/fullMatch.cfg.
 */

#pragma once

#include "Learning/Training/Rollouts/RolloutBackend.h"
#include "Tools/Streams/AutoStreamable.h"

STREAMABLE(FullMatchParameters,
{,
  (bool) reseed, /**< Whether each rollout reseeds the match's random generators from its own stream. */
});

/** The ranges of Rollouts/fullMatch.cfg's values (RolloutBackends::readParameters checks them). */
void checkRules(ParameterRules& rules, const FullMatchParameters& parameters);

class FullMatchRollout : public RolloutBackend
{
public:
  FullMatchRollout(const RolloutSettings& settings, const FullMatchParameters& parameters);

  float rollout(const RolloutStart& start, DefenderAction::Action first, const DefenderPolicy& policy, SimRandom& random, RolloutTrace* trace) const override;

  bool needsMatchSnapshots() const override { return true; }

private:
  const RolloutSettings settings;
  const FullMatchParameters parameters;
};
