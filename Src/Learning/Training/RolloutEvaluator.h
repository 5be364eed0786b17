/**
 * @file Learning/Training/RolloutEvaluator.h
 *
 * Algorithm 1's inner loop for the states of one roll-in: for each state the feasible actions
 * (all of them, or actionSubsample drawn at random), each evaluated by K Monte Carlo rollouts of
 * horizon H on the back-end that parameters.backend names (Rollouts/RolloutBackend.h); V(s, a) is the mean summed reward, the label the argmax
 * (ties to the earlier action). All rollouts of all states run in parallel; every rollout has
 * its own random generator, the stream rollouts of (seed, iteration, state, simulation) (RandomStreams.h), so the result does
 * not depend on the number of threads. Simulation k of each action uses the same generator
 * (common random numbers): the actions are compared under the same ball noise and kicks, so
 * that small differences between them are not drowned by noise they share.
 */

#pragma once

#include "MCSDAParameters.h"
#include "Representations/BehaviorControl/DefenderPolicy.h"
#include "RolloutStart.h"
#include "RolloutTrace.h"
#include "Rollouts/RolloutBackend.h"
#include "Simulation/World/RandomStreams.h"
#include "Simulation/World/SimModel.h"
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

struct ActionValues
{
  /** V(s, a) per action; NaN where the action was not evaluated. */
  std::array<float, DefenderAction::numOfActions> values;
  DefenderAction::Action best = DefenderAction::stand;
  float bestValue = 0.f;
  /** The K rollouts' courses per evaluated action, in the order of their simulations; only when traced. */
  std::array<std::vector<RolloutTrace>, DefenderAction::numOfActions> traces;
};

class RolloutEvaluator
{
public:
  /** Makes the back-end (throws for an unknown one or bad parameters of it). */
  RolloutEvaluator(const SimModel& model, const MCSDAParameters& parameters, int threads);

  /** What the training parameters give every back-end. */
  static RolloutSettings settings(const SimModel& model, const MCSDAParameters& parameters);

  /** Whether the back-end's rollouts start from snapshots of the whole match (RolloutStart::match). */
  bool needsMatchSnapshots() const { return backend->needsMatchSnapshots(); }

  /** The text of the back-end's parameter file (what a checkpoint's fingerprint covers). */
  const std::string& backendParameters() const { return backendText; }

  /** Labels the states of iteration `iteration` with rollouts of `policy`; with trace, keeps every rollout's course (the values stay the same). */
  std::vector<ActionValues> evaluate(const std::vector<RolloutStart>& states, const DefenderPolicy& policy, std::uint64_t seed, int iteration, bool trace = false) const;

  /** The actions evaluated in a state (feasible, sub-sampled). */
  std::vector<DefenderAction::Action> actionsToEvaluate(const RolloutStart& state, std::uint64_t seed, int iteration, int index) const;

private:
  const SimModel& model;
  const MCSDAParameters& parameters;
  int threads;
  std::unique_ptr<RolloutBackend> backend;
  std::string backendText;
};
