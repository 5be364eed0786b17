/**
 * @file Learning/Training/SimplifiedForwardModel.h
 *
 * The simplified forward model of the MCSDA rollouts: the learner and the ball, nothing else
 * simulated in detail (Docs/MCSDA.md). In the learner's own field frame:
 * - the ball starts where the learner's estimate would put it (the true ball plus noise of
 *   ballPositionNoise / ballVelocityNoise) and rolls with the ball's deceleration, stopping at
 *   the field lines;
 * - the learner walks along the axis of its action at learnerSpeed, with noise on the speed and
 *   a sideways drift, or stands; infeasible moves stand, as the card does;
 * - within interceptionDistance of the ball the learner controls it (the ball stops there);
 * - opponents within opponentReach of the ball walk towards it; one within kickDistance kicks it
 *   with kickProbability per step towards the learner's goal, with noise.
 * A rollout of H steps takes the given first action, then follows the policy on the model's
 * own state; its value is the sum of the rewards (Eq. 2) at the end of each step.
 */

#pragma once

#include "MCSDAParameters.h"
#include "Representations/BehaviorControl/DefenderPolicy.h"
#include "RolloutStart.h"
#include "RolloutTrace.h"
#include "Simulation/World/SimModel.h"
#include "Simulation/World/SimRandom.h"
#include <vector>

class SimplifiedForwardModel
{
public:
  struct State
  {
    Vector2f learner = Vector2f::Zero();
    Vector2f ball = Vector2f::Zero();
    Vector2f ballVelocity = Vector2f::Zero();
    std::vector<Vector2f> opponents;
  };

  SimplifiedForwardModel(const SimModel& model, const MCSDAParameters& parameters);

  /** The model's state for a roll-in state, without noise (in the learner's own frame). */
  State initialState(const RolloutStart& start) const;

  /** One rollout: the summed reward of H steps; the state at its end goes to `end`, its course to `trace` if given. */
  float rollout(const RolloutStart& start, DefenderAction::Action first, const DefenderPolicy& policy, SimRandom& random, State* end = nullptr, RolloutTrace* trace = nullptr) const;

  /** Advances the state by one decision period with the learner doing `action`. */
  void step(State& state, DefenderAction::Action action, SimRandom& random) const;

  /** The features of a model state. */
  static DefenderFeatures features(const State& state);

private:
  const SimModel& model;
  const MCSDAParameters& parameters;
  Vector2f ownGoal;
};
