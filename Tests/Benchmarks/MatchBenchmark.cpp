/**
 * @file MatchBenchmark.cpp
 *
 * The real-time factor of a full match: 2 x 10 min, 5 vs 5, the default scene, both teams'
 * full behaviour and simulated perception, on one core; with where the time goes. And the
 * cost of one world step and of copying a WorldState (what Monte Carlo rollouts pay). And the
 * heap allocations of a steady-state step (issue 17's target: none).
 */

#include "AllocationCounter.h"
#include "Simulation/Match/Match.h"
#include "Simulation/Scene/SceneLoader.h"
#include "Simulation/World/SimWorld.h"
#include <benchmark/benchmark.h>
#include <chrono>

namespace
{
  const std::string configDirectory = std::string(MCSDA_SOURCE_DIR) + "/Config";

  MatchSetup defaultMatch()
  {
    MatchSetup setup;
    setup.scene = configDirectory + "/Scenes/Game5vs5.ros2";
    setup.configDirectory = configDirectory;
    return setup;
  }

  void fullMatch(benchmark::State& state, bool profile)
  {
    double simulated = 0.0, wall = 0.0;
    Match::Timings timings;
    for(auto _ : state)
    {
      state.PauseTiming();
      Match match(defaultMatch());
      if(profile)
        match.enableProfiling();
      state.ResumeTiming();
      const auto start = std::chrono::steady_clock::now();
      match.run();
      wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      simulated += match.state().time / 1000.0;
      timings = match.timings();
    }
    state.counters["realTimeFactor"] = simulated / wall;
    state.counters["simulatedSeconds"] = simulated / static_cast<double>(state.iterations());
    if(profile)
    {
      const double all = wall / static_cast<double>(state.iterations());
      state.counters["inputsShare"] = timings.robots.inputs / all;
      state.counters["behaviorShare"] = timings.robots.behavior / all;
      state.counters["outputsShare"] = timings.robots.outputs / all;
      state.counters["worldShare"] = timings.world / all;
    }
  }

  void FullMatch5vs5(benchmark::State& state) { fullMatch(state, false); }
  void FullMatch5vs5Profiled(benchmark::State& state) { fullMatch(state, true); }

  const SimModel& model()
  {
    static const SimModel model = SimModel::build(SceneLoader::load(configDirectory + "/Scenes/Game5vs5.ros2"), configDirectory);
    return model;
  }

  void WorldStep(benchmark::State& state)
  {
    WorldState world = SimWorld::initialState(model(), 1);
    world.game.state = 3; // PLAYING
    for(int i = 0; i < world.robotCount; ++i)
    {
      world.robots[i].command.type = SimMotionCommand::walkToBallAndKick;
      world.robots[i].command.speed = Pose2f(1.f, 1.f, 1.f);
    }
    for(auto _ : state)
    {
      SimWorld::step(model(), world);
      benchmark::DoNotOptimize(world.ball.position);
      if(world.game.state != 3)
        world.game.state = 3;
    }
  }

  void CopyWorldState(benchmark::State& state)
  {
    const WorldState world = SimWorld::initialState(model(), 1);
    for(auto _ : state)
    {
      WorldState copy = world;
      benchmark::DoNotOptimize(copy);
    }
  }
}

/** After a minute of play, the allocations (operator new) per step and per behaviour frame of the default match. */
static void SteadyStateAllocations(benchmark::State& state)
{
  Match match(defaultMatch());
  while(match.state().time < 60000)
    match.step();
  std::uint64_t allocations = 0, behaviourFrames = 0;
  for(auto _ : state)
  {
    const std::uint64_t before = AllocationCounter::count();
    match.step();
    allocations += AllocationCounter::count() - before;
    behaviourFrames += match.thoughtInLastStep() ? 1 : 0;
  }
  state.counters["perStep"] = static_cast<double>(allocations) / static_cast<double>(state.iterations());
  state.counters["perBehaviourFrame"] = behaviourFrames ? static_cast<double>(allocations) / static_cast<double>(behaviourFrames) : 0.0;
}

BENCHMARK(FullMatch5vs5)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(FullMatch5vs5Profiled)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(WorldStep)->Unit(benchmark::kMicrosecond);
BENCHMARK(CopyWorldState)->Unit(benchmark::kNanosecond);
BENCHMARK(SteadyStateAllocations)->Unit(benchmark::kMicrosecond)->Iterations(3000);
