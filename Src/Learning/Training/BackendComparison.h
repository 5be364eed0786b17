/**
 * @file Learning/Training/BackendComparison.h
 *
 * The rollout back-ends side by side on the same states: roll-ins of a fixed policy with match
 * snapshots (so that every back-end, fullMatch included, can start from each state), every state
 * labelled by every back-end with the same random streams, and how often each agrees with the
 * reference back-end's label; with the wall time per rollout (mcsda backends, Docs/MCSDA.md).
 */

#pragma once

#include "MCSDAParameters.h"
#include "Representations/BehaviorControl/DefenderPolicy.h"
#include "Simulation/World/SimModel.h"
#include <cstdint>
#include <string>
#include <vector>

struct BackendLabels
{
  std::string backend;
  std::vector<int> labels; /**< Per state: the best action (DefenderAction::Action). */
  double seconds = 0.0; /**< Wall time of all its rollouts. */
  long long rollouts = 0;
};

namespace BackendComparison
{
  /**
   * The labels of every back-end in `backends` for the states of the roll-ins of iterations
   * 1..iterations of a training with this seed, the learner playing `policy`. The labels do not
   * depend on `threads`.
   */
  std::vector<BackendLabels> label(const SimModel& model, const std::string& configDirectory, const MCSDAParameters& parameters, const DefenderPolicy& policy,
    const std::vector<std::string>& backends, std::uint64_t seed, int iterations, int threads);
}
