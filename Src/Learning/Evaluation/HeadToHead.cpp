/**
 * @file Learning/Evaluation/HeadToHead.cpp
 */

#include "HeadToHead.h"
#include "Learning/Training/LearnerPolicy.h"
#include "Simulation/Match/MatchSeries.h"
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>

namespace
{
  /** The reward samples of one defender, summed per second of play from the statistics' sums. */
  struct Trace
  {
    explicit Trace(int robot) : robot(robot) {}

    int robot;
    double lastSum = 0.0;
    int lastSamples = 0;
    std::vector<double> sums;
    std::vector<int> samples;

    void add(const MatchStatistics& stats)
    {
      const PlayerStatistics& player = stats.players()[robot];
      if(player.rewardSamples == lastSamples)
        return;
      const std::size_t second = stats.playingTime() > 0 ? (stats.playingTime() - 1) / 1000 : 0;
      if(sums.size() <= second)
      {
        sums.resize(second + 1, 0.0);
        samples.resize(second + 1, 0);
      }
      sums[second] += player.rewardSum - lastSum;
      samples[second] += player.rewardSamples - lastSamples;
      lastSum = player.rewardSum;
      lastSamples = player.rewardSamples;
    }

    std::vector<double> means(unsigned playingTime) const
    {
      std::vector<double> result((playingTime + 999) / 1000, std::numeric_limits<double>::quiet_NaN());
      for(std::size_t s = 0; s < sums.size() && s < result.size(); ++s)
        if(samples[s] > 0)
          result[s] = sums[s] / samples[s];
      return result;
    }
  };

  HeadToHeadSide side(const MatchStatistics& stats, int team, int defender)
  {
    HeadToHeadSide result;
    result.reward = stats.players()[defender].averageReward();
    result.interceptions = stats.players()[defender].interceptions;
    result.teamInterceptions = stats.teams()[team].interceptions;
    result.goals = stats.teams()[team].goals;
    result.shots = stats.teams()[team].shots;
    result.possession = stats.playingTime() > 0 ? static_cast<double>(stats.teams()[team].possession) / stats.playingTime() : 0.0;
    return result;
  }
}

HeadToHeadMatch HeadToHead::play(const MatchSetup& setup, const SimModel& model, const DefenderPolicy& learner, const DefenderPolicy& baseline, std::uint64_t seed, int learnerTeam,
  bool traces)
{
  if(learnerTeam != 0 && learnerTeam != 1)
    throw std::invalid_argument("the learner's team is 0 or 1, not " + std::to_string(learnerTeam));
  const int baselineTeam = 1 - learnerTeam;
  const int learnerDefender = model.robotIndex(learnerTeam, model.defenderNumber);
  const int baselineDefender = model.robotIndex(baselineTeam, model.defenderNumber);
  if(learnerDefender < 0 || baselineDefender < 0)
    throw std::runtime_error("the scene has no player " + std::to_string(model.defenderNumber) + " (the defender) in each team");
  MatchSetup one = setup;
  one.seed = seed;
  if(learnerTeam == 1)
    std::swap(one.scenarios[0], one.scenarios[1]);
  Match match(one, model);
  installPolicy(match, learnerDefender, learner);
  installPolicy(match, baselineDefender, baseline);
  Trace learnerTrace(learnerDefender), baselineTrace(baselineDefender);
  while(match.step())
    if(traces)
    {
      learnerTrace.add(match.statistics());
      baselineTrace.add(match.statistics());
    }
  const MatchStatistics& stats = match.statistics();
  HeadToHeadMatch result;
  result.seed = seed;
  result.learnerTeam = learnerTeam;
  result.learner = side(stats, learnerTeam, learnerDefender);
  result.baseline = side(stats, baselineTeam, baselineDefender);
  if(traces)
  {
    result.learner.trace = learnerTrace.means(stats.playingTime());
    result.baseline.trace = baselineTrace.means(stats.playingTime());
  }
  return result;
}

std::vector<std::vector<HeadToHeadMatch>> HeadToHead::play(const MatchSetup& setup, const SimModel& model, const std::vector<DefenderPolicy>& learners,
  const DefenderPolicy& baseline, const std::vector<std::uint64_t>& seeds, int threads, bool traces, const std::function<void(std::size_t, std::size_t)>& progress)
{
  const std::size_t perPolicy = 2 * seeds.size();
  std::vector<std::vector<HeadToHeadMatch>> results(learners.size(), std::vector<HeadToHeadMatch>(perPolicy));
  const std::size_t total = learners.size() * perPolicy;
  std::size_t done = 0;
  std::mutex mutex;
  MatchSeries::runInParallel(total, threads, [&](std::size_t job) {
    const std::size_t policy = job / perPolicy, match = job % perPolicy;
    results[policy][match] = play(setup, model, learners[policy], baseline, seeds[match / 2], static_cast<int>(match % 2), traces);
    std::lock_guard<std::mutex> lock(mutex);
    ++done;
    if(progress)
      progress(done, total);
  });
  return results;
}
