/**
 * @file Learning/Training/BackendComparison.cpp
 */

#include "BackendComparison.h"
#include "RollIn.h"
#include "RolloutEvaluator.h"
#include <chrono>
#include <cmath>

std::vector<BackendLabels> BackendComparison::label(const SimModel& model, const std::string& configDirectory, const MCSDAParameters& parameters, const DefenderPolicy& policy,
  const std::vector<std::string>& backends, std::uint64_t seed, int iterations, int threads)
{
  RollIn rollIn(model, configDirectory, parameters);
  rollIn.takeMatchSnapshots(true);
  std::vector<MCSDAParameters> each(backends.size(), parameters);
  std::vector<std::unique_ptr<RolloutEvaluator>> evaluators;
  std::vector<BackendLabels> result(backends.size());
  for(std::size_t b = 0; b < backends.size(); ++b)
  {
    each[b].backend = backends[b];
    evaluators.push_back(std::make_unique<RolloutEvaluator>(model, each[b], threads));
    result[b].backend = backends[b];
  }
  for(int iteration = 1; iteration <= iterations; ++iteration)
  {
    const std::vector<RolloutStart> states = rollIn.play(policy, seed, iteration);
    for(std::size_t b = 0; b < backends.size(); ++b)
    {
      const auto start = std::chrono::steady_clock::now();
      const std::vector<ActionValues> values = evaluators[b]->evaluate(states, policy, seed, iteration);
      result[b].seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      for(const ActionValues& value : values)
      {
        result[b].labels.push_back(value.best);
        for(const float v : value.values)
          result[b].rollouts += std::isnan(v) ? 0 : parameters.simulations;
      }
    }
  }
  return result;
}
