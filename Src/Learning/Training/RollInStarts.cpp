/**
 * @file Learning/Training/RollInStarts.cpp
 */

#include "RollInStarts.h"
#include "RollIn.h"
#include "SnapshotBank.h"
#include "Simulation/Match/MatchSeries.h"
#include <optional>

namespace
{
  std::optional<RollInStartSample> first(const std::vector<RolloutStart>& states, int iteration)
  {
    if(states.empty())
      return std::nullopt;
    const RolloutStart& state = states.front();
    RollInStartSample sample;
    sample.iteration = iteration;
    sample.playingTime = state.playingTime;
    sample.ball = SimModel::teamToWorld(state.team).inverse() * state.world.ball.position;
    sample.scoreDifference = state.world.game.score[state.team] - state.world.game.score[1 - state.team];
    return sample;
  }
}

std::vector<RollInStartSample> RollInStarts::sample(const SimModel& model, const std::string& configDirectory, const MCSDAParameters& parameters, const DefenderPolicy& policy,
  std::uint64_t seed, int count, int threads)
{
  MCSDAParameters oneState = parameters;
  oneState.rollInSteps = 1;
  const RollIn rollIn(model, configDirectory, oneState);
  std::vector<std::optional<RollInStartSample>> samples(static_cast<std::size_t>(std::max(0, count)));
  if(parameters.rollInStart == snapshotBank)
  {
    SnapshotBank bank(rollIn, oneState);
    for(int iteration = 1; iteration <= count; ++iteration)
    {
      const std::unique_ptr<Match> match = bank.start(
        seed, iteration, [&](int) { return policy; }, threads);
      samples[iteration - 1] = first(rollIn.playFrom(policy, *match), iteration);
    }
  }
  else
    MatchSeries::runInParallel(samples.size(), threads, [&](std::size_t i) {
      const int iteration = static_cast<int>(i) + 1;
      samples[i] = first(rollIn.play(policy, seed, iteration), iteration);
    });
  std::vector<RollInStartSample> result;
  for(const auto& sample : samples)
    if(sample)
      result.push_back(*sample);
  return result;
}
