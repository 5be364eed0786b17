/**
 * @file SnapshotBenchmark.cpp
 *
 * What a whole-match snapshot costs (MatchSnapshot, Docs/Snapshots.md), and what the candidates
 * that were not chosen would cost: taking one and starting a match from one (time, heap memory);
 * a rollout from a snapshot (start plus H decision periods of play) against the match's own time
 * for the same span; fork() of the process that holds the match (the operating system's copy);
 * replaying the match from its start to the snapshot's time (a snapshot that is only a seed and a
 * time). All in a match of the MCSDA scenario against DirectAttack after 60 s of play, on one core.
 */

#include "Simulation/Match/MatchSnapshot.h"
#include "Simulation/Scene/SceneLoader.h"
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <memory>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace
{
  const std::string configDirectory = std::string(MCSDA_SOURCE_DIR) + "/Config";
  constexpr unsigned snapshotTime = 60000; /**< ms of play before the snapshot. */
  constexpr unsigned rolloutSpan = 1500; /**< H = 3 decision periods of 500 ms. */

  const SimModel& model()
  {
    static const SimModel model = SimModel::build(SceneLoader::load(configDirectory + "/Scenes/Game5vs5.ros2"), configDirectory);
    return model;
  }

  MatchSetup rollInSetup()
  {
    MatchSetup setup;
    setup.configDirectory = configDirectory;
    setup.scenarios = {"MCSDA", "DirectAttack"};
    setup.startPlaying = true;
    setup.seed = 7;
    return setup;
  }

  std::unique_ptr<Match> matchAt(unsigned playingTime)
  {
    auto match = std::make_unique<Match>(rollInSetup(), model());
    while(match->statistics().playingTime() < playingTime && match->step())
      continue;
    return match;
  }

  void playFor(Match& match, unsigned span)
  {
    const unsigned end = match.state().time + span;
    while(match.state().time < end && match.step())
      continue;
  }

  void TakeSnapshot(benchmark::State& state)
  {
    const std::unique_ptr<Match> match = matchAt(snapshotTime);
    for(auto _ : state)
    {
      MatchSnapshot snapshot(*match);
      benchmark::DoNotOptimize(snapshot);
    }
    // Heap memory of one snapshot: the growth of the allocated bytes over 20 of them.
    const std::size_t before = mallinfo2().uordblks;
    std::vector<std::unique_ptr<MatchSnapshot>> snapshots;
    for(int i = 0; i < 20; ++i)
      snapshots.push_back(std::make_unique<MatchSnapshot>(*match));
    state.counters["bytesPerSnapshot"] = static_cast<double>(mallinfo2().uordblks - before) / 20.0;
  }

  void StartFromSnapshot(benchmark::State& state)
  {
    const MatchSnapshot snapshot(*matchAt(snapshotTime));
    for(auto _ : state)
    {
      std::unique_ptr<Match> match = snapshot.start();
      benchmark::DoNotOptimize(match);
    }
  }

  /** A rollout's worth of play from a snapshot: a started copy, reseeded, played for the span. */
  void RolloutFromSnapshot(benchmark::State& state)
  {
    const MatchSnapshot snapshot(*matchAt(snapshotTime));
    std::uint64_t seed = 1;
    for(auto _ : state)
    {
      std::unique_ptr<Match> match = snapshot.start();
      SimRandom random(seed++);
      match->reseed(random);
      playFor(*match, rolloutSpan);
      benchmark::DoNotOptimize(match->state().ball.position);
    }
  }

  /** The match's own time for the same span: the original stepped on (a new copy each time, outside the timing). */
  void MatchOwnSpan(benchmark::State& state)
  {
    const MatchSnapshot snapshot(*matchAt(snapshotTime));
    std::uint64_t seed = 1;
    for(auto _ : state)
    {
      state.PauseTiming();
      std::unique_ptr<Match> match = snapshot.start();
      SimRandom random(seed++);
      match->reseed(random);
      state.ResumeTiming();
      playFor(*match, rolloutSpan);
      benchmark::DoNotOptimize(match->state().ball.position);
      state.PauseTiming();
      match.reset();
      state.ResumeTiming();
    }
  }

  /** The candidate fork(): the process with the match in it copied by the kernel, the child ending at once. */
  void ForkProcess(benchmark::State& state)
  {
    const std::unique_ptr<Match> match = matchAt(snapshotTime);
    for(auto _ : state)
    {
      const pid_t child = fork();
      if(child == 0)
        _exit(0);
      int status = 0;
      waitpid(child, &status, 0);
    }
    benchmark::DoNotOptimize(match->state().time);
  }

  /** The candidate replay: the match built again from its setup and played to the snapshot's time. */
  void ReplayToSnapshot(benchmark::State& state)
  {
    for(auto _ : state)
    {
      std::unique_ptr<Match> match = matchAt(snapshotTime);
      benchmark::DoNotOptimize(match->state().time);
    }
  }
}

BENCHMARK(TakeSnapshot)->Unit(benchmark::kMicrosecond);
BENCHMARK(StartFromSnapshot)->Unit(benchmark::kMicrosecond);
BENCHMARK(RolloutFromSnapshot)->Unit(benchmark::kMicrosecond);
BENCHMARK(MatchOwnSpan)->Unit(benchmark::kMicrosecond);
BENCHMARK(ForkProcess)->Unit(benchmark::kMicrosecond);
BENCHMARK(ReplayToSnapshot)->Unit(benchmark::kMillisecond)->Iterations(5);
