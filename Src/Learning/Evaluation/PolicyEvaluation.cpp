/**
 * @file Learning/Evaluation/PolicyEvaluation.cpp
 */

#include "PolicyEvaluation.h"
#include "Learning/Training/DecisionSearch.h"
#include "Learning/Training/LearnerPolicy.h"
#include "Simulation/Match/MatchSeries.h"
#include "Learning/SearchLog/SearchSummary.h"
#include "Representations/BehaviorControl/DefenderAction.h"
#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>

PolicyMatchResult PolicyEvaluation::play(const MatchSetup& setup, const SimModel& model, const DefenderPolicy& policy, const MCSDAParameters* search, bool playSearch)
{
  const int learner = model.robotIndex(0, model.defenderNumber);
  if(learner < 0)
    throw std::runtime_error("the scene has no player " + std::to_string(model.defenderNumber) + " (the defender) in the first team");
  Match match(setup, model);
  installPolicy(match, learner, policy);
  PolicyMatchResult result;
  if(search)
  {
    DecisionSearch searcher(match, *search);
    SearchSummary summary;
    for(searcher.beforeStep(match); match.step(); searcher.beforeStep(match))
      for(const MatchLogSearch& decision : searcher.searchLastStep(match))
        if(decision.robot == learner)
        {
          summary.add(decision);
          if(playSearch)
            match.robot(learner).process().get<DefenderAction>("DefenderAction").chosenAction = static_cast<DefenderAction::Action>(decision.best);
        }
    result.decisions = static_cast<int>(summary.decisions);
    result.followed = static_cast<int>(summary.followed);
  }
  else
    match.run();
  const MatchStatistics& stats = match.statistics();
  result.seed = setup.seed;
  result.reward = stats.players()[learner].averageReward();
  result.goalSideShare = stats.players()[learner].goalSideShare();
  result.ballGoalDistance = stats.players()[learner].averageBallGoalDistance();
  result.diagnosis = stats.players()[learner].diagnosis;
  result.defenderInterceptions = stats.players()[learner].interceptions;
  result.teamInterceptions = stats.teams()[0].interceptions;
  result.goalsScored = stats.teams()[0].goals;
  result.goalsConceded = stats.teams()[1].goals;
  return result;
}

std::vector<std::vector<PolicyMatchResult>> PolicyEvaluation::play(const MatchSetup& setup, const SimModel& model, const std::vector<DefenderPolicy>& policies,
  const std::vector<std::uint64_t>& seeds, int threads, const std::function<void(std::size_t, std::size_t)>& progress, const MCSDAParameters* search, bool playSearch)
{
  std::vector<std::vector<PolicyMatchResult>> results(policies.size(), std::vector<PolicyMatchResult>(seeds.size()));
  const std::size_t total = policies.size() * seeds.size();
  std::size_t done = 0;
  std::mutex mutex;
  MatchSeries::runInParallel(total, threads, [&](std::size_t job) {
    MatchSetup one = setup;
    one.seed = seeds[job % seeds.size()];
    results[job / seeds.size()][job % seeds.size()] = play(one, model, policies[job / seeds.size()], search, playSearch);
    std::lock_guard<std::mutex> lock(mutex);
    ++done;
    if(progress)
      progress(done, total);
  });
  return results;
}

double PolicyEvaluation::studentT975(int degreesOfFreedom)
{
  static const double table[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
    2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if(degreesOfFreedom < 1)
    return std::numeric_limits<double>::infinity();
  if(degreesOfFreedom <= 30)
    return table[degreesOfFreedom - 1];
  // Beyond the table: the normal quantile with the first terms of the Cornish-Fisher expansion.
  const double z = 1.959964, n = degreesOfFreedom;
  return z + (z * z * z + z) / (4.0 * n) + (5.0 * std::pow(z, 5) + 16.0 * z * z * z + 3.0 * z) / (96.0 * n * n);
}

MeanInterval PolicyEvaluation::interval(const std::vector<double>& values, const QuantityBounds& bounds)
{
  MeanInterval result;
  result.count = static_cast<int>(values.size());
  if(values.empty())
    return result;
  for(const double value : values)
    result.mean += value;
  result.mean /= static_cast<double>(values.size());
  if(values.size() < 2)
    return result;
  double squares = 0.0;
  for(const double value : values)
    squares += (value - result.mean) * (value - result.mean);
  const double standardError = std::sqrt(squares / static_cast<double>(values.size() - 1) / static_cast<double>(values.size()));
  const double half = studentT975(static_cast<int>(values.size()) - 1) * standardError;
  result.hasInterval = true;
  result.low = std::max(result.mean - half, bounds.lowest);
  result.high = std::min(result.mean + half, bounds.highest);
  result.clipped = result.low != result.mean - half || result.high != result.mean + half;
  return result;
}
