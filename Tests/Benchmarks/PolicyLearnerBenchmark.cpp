/**
 * @file PolicyLearnerBenchmark.cpp
 *
 * What the MCSDA trainer pays per iteration to retrain, and what the robot pays per decision
 * (Docs/MCSDA.md, Classifiers): 10,000 samples whose action follows the ball by regions, with a
 * fifth of the labels random so that the trees grow as on real demonstrations.
 *
 * BM_LearnDefenderPolicy/<kind>: learnDefenderPolicy with the default settings of that kind.
 * BM_DecideDefenderPolicy/<kind>: DefenderPolicy::decide of the learned policy.
 */

#include "Learning/Classifiers/PolicyLearner.h"
#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <random>

namespace
{
  std::vector<DefenderSample> samples(std::size_t count)
  {
    std::mt19937 random(1);
    std::uniform_real_distribution<float> x(-4500.f, 4500.f), y(-3000.f, 3000.f), v(-1000.f, 1000.f), unit(0.f, 1.f);
    std::uniform_int_distribution<int> action(0, DefenderAction::numOfActions - 1);
    std::vector<DefenderSample> result(count);
    for(DefenderSample& sample : result)
    {
      sample.features.robot = Vector2f(x(random), y(random));
      sample.features.ball = Vector2f(x(random), y(random));
      sample.features.ballVelocity = Vector2f(v(random), v(random));
      const Vector2f& ball = sample.features.ball;
      sample.action = ball.y() > 500.f ? DefenderAction::moveLeft : ball.y() < -500.f ? DefenderAction::moveRight
        : ball.x() < -2500.f                                                          ? DefenderAction::moveDown
        : ball.x() > 2000.f                                                           ? DefenderAction::moveUp
                                                                                      : DefenderAction::stand;
      if(unit(random) < 0.2f)
        sample.action = static_cast<DefenderAction::Action>(action(random));
    }
    return result;
  }

  PolicyLearnerSettings settings(int kind)
  {
    PolicyLearnerSettings s;
    s.kind = static_cast<ClassifierKind>(kind);
    return s;
  }

  void BM_LearnDefenderPolicy(benchmark::State& state)
  {
    cv::setNumThreads(1); // one core, as the trainer's budget is stated
    const std::vector<DefenderSample> data = samples(10000);
    std::size_t nodes = 0;
    for(auto _ : state)
    {
      const DefenderPolicy policy = learnDefenderPolicy(data, settings(static_cast<int>(state.range(0))));
      nodes = 0;
      for(const DefenderPolicyTree& tree : policy.trees)
        nodes += tree.nodes.size();
      benchmark::DoNotOptimize(nodes);
    }
    state.counters["nodes"] = static_cast<double>(nodes);
  }

  void BM_DecideDefenderPolicy(benchmark::State& state)
  {
    const std::vector<DefenderSample> data = samples(10000);
    const DefenderPolicy policy = learnDefenderPolicy(data, settings(static_cast<int>(state.range(0))));
    std::size_t i = 0;
    for(auto _ : state)
    {
      benchmark::DoNotOptimize(policy.decide(data[i].features, Vector2f(-4500.f, 0.f) /* any goal exercises the goal-line features */));
      i = (i + 1) % data.size();
    }
  }
}

BENCHMARK(BM_LearnDefenderPolicy)->ArgName("forest")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_DecideDefenderPolicy)->ArgName("forest")->Arg(0)->Arg(1)->Repetitions(5)->ReportAggregatesOnly(true);
