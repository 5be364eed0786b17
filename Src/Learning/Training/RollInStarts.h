/**
 * @file Learning/Training/RollInStarts.h
 *
 * The initial state distribution of the roll-ins, sampled for one fixed policy in both ways a
 * training can start them (mcsda.cfg's rollInStart): each iteration's own warm-up, or a copy of a
 * snapshot from the bank. What is compared is each roll-in's first labelled state: its playing
 * time, where the ball is and the score difference (mcsda starts, Docs/MCSDA.md).
 */

#pragma once

#include "MCSDAParameters.h"
#include "Representations/BehaviorControl/DefenderPolicy.h"
#include "Simulation/World/SimModel.h"
#include "Tools/Math/Eigen.h"
#include <cstdint>
#include <string>
#include <vector>

struct RollInStartSample
{
  int iteration = 0;
  unsigned playingTime = 0; /**< ms */
  Vector2f ball = Vector2f::Zero(); /**< In the learner team's frame, mm. */
  int scoreDifference = 0; /**< The learner team's goals minus the opponent's. */
};

namespace RollInStarts
{
  /**
   * The first states of the roll-ins of iterations 1..count of a training with this seed, started
   * as parameters.rollInStart says ("warmUp" or "snapshotBank"), the learner playing `policy`
   * throughout. Roll-ins that label no state are left out. The result does not depend on `threads`.
   */
  std::vector<RollInStartSample> sample(const SimModel& model, const std::string& configDirectory, const MCSDAParameters& parameters, const DefenderPolicy& policy,
    std::uint64_t seed, int count, int threads);
}
