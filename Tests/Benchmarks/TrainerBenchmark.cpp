/**
 * @file TrainerBenchmark.cpp
 *
 * What one MCSDA iteration costs with the shipped parameters (Config/Learning/mcsda.cfg: T = 10
 * states, K = 8, H = 3, all feasible actions) on the two rollout back-ends, on two threads:
 * roll-in in the match simulator, the rollouts, aggregation and retraining the tree. The trainer
 * starts from 1,000 demonstrations of a simple rule; 100 iterations are measured, so the dataset
 * grows to 2,000 samples (retraining costs grow with it; Docs/Benchmarks.md).
 *
 * BM_MCSDAIteration/0: simplified forward model; /1: full simulator.
 */

#include "Learning/Training/MCSDAParametersFile.h"
#include "Learning/Training/MCSDATrainer.h"
#include "Simulation/Scene/SceneLoader.h"
#include <benchmark/benchmark.h>

namespace
{
  void BM_MCSDAIteration(benchmark::State& state)
  {
    const std::string config = std::string(MCSDA_SOURCE_DIR) + "/Config";
    const SimModel model = SimModel::build(SceneLoader::load(config + "/Scenes/Game5vs5.ros2"), config);
    MCSDAParameters parameters;
    readMCSDAParameters(config, config + "/Learning/mcsda.cfg", parameters);
    parameters.backend = state.range(0) ? "fullSimulator" : "simplified";
    std::vector<DefenderSample> demonstrations(1000);
    SimRandom random(1);
    for(DefenderSample& sample : demonstrations)
    {
      sample.features.robot = Vector2f(random.uniform(-4000.f, 0.f), random.uniform(-2500.f, 2500.f));
      sample.features.ball = Vector2f(random.uniform(-4500.f, 4500.f), random.uniform(-3000.f, 3000.f));
      const float dy = sample.features.ball.y() - sample.features.robot.y();
      sample.action = std::abs(dy) < 300.f ? DefenderAction::stand : dy > 0.f ? DefenderAction::moveLeft
                                                                              : DefenderAction::moveRight;
    }
    MCSDATrainer trainer(model, config, parameters, 1, 2);
    trainer.start(demonstrations);
    for(auto _ : state)
      trainer.iterate();
    state.counters["samples"] = static_cast<double>(trainer.dataset().size());
  }
}

BENCHMARK(BM_MCSDAIteration)->Arg(0)->Arg(1)->Iterations(100)->Unit(benchmark::kMillisecond)->UseRealTime();
