/**
 * @file Learning/Evaluation/HeadToHeadSummary.cpp
 */

#include "HeadToHeadSummary.h"
#include <functional>
#include <limits>
#include <stdexcept>

namespace
{
  constexpr QuantityBounds countBounds = {0.0, std::numeric_limits<double>::infinity()};
  constexpr QuantityBounds shareBounds = {0.0, 1.0};

  using Quantity = std::function<double(const HeadToHeadSide&)>;

  SidesInterval perMatch(const std::vector<HeadToHeadMatch>& matches, const Quantity& quantity, const QuantityBounds& bounds)
  {
    std::vector<double> learner, baseline;
    for(const HeadToHeadMatch& match : matches)
    {
      learner.push_back(quantity(match.learner));
      baseline.push_back(quantity(match.baseline));
    }
    return {PolicyEvaluation::interval(learner, bounds), PolicyEvaluation::interval(baseline, bounds)};
  }

  /** Per seed: learner - baseline summed over its two matches, times `scale`. */
  std::vector<double> pairedDifferences(const std::vector<HeadToHeadMatch>& matches, const Quantity& quantity, double scale)
  {
    std::vector<double> differences;
    for(std::size_t m = 0; m + 1 < matches.size(); m += 2)
      differences.push_back(scale * (quantity(matches[m].learner) - quantity(matches[m].baseline) + quantity(matches[m + 1].learner) - quantity(matches[m + 1].baseline)));
    return differences;
  }
}

HeadToHeadSummary HeadToHeadSummaries::summarise(const std::vector<HeadToHeadMatch>& matches)
{
  if(matches.size() % 2 != 0)
    throw std::invalid_argument("head-to-head matches come in pairs, one per side, not " + std::to_string(matches.size()));
  for(std::size_t m = 0; m < matches.size(); m += 2)
    if(matches[m].seed != matches[m + 1].seed || matches[m].learnerTeam != 0 || matches[m + 1].learnerTeam != 1)
      throw std::invalid_argument("head-to-head matches " + std::to_string(m) + " and " + std::to_string(m + 1) + " are not one seed's pair");
  const Quantity reward = [](const HeadToHeadSide& side) { return side.reward; };
  const Quantity interceptions = [](const HeadToHeadSide& side) { return side.interceptions; };
  const Quantity goals = [](const HeadToHeadSide& side) { return side.goals; };

  HeadToHeadSummary summary;
  summary.pairs = static_cast<int>(matches.size() / 2);
  summary.matches = static_cast<int>(matches.size());
  summary.reward = perMatch(matches, reward, PolicyEvaluation::rewardBounds);
  summary.rewardDifference = PolicyEvaluation::interval(pairedDifferences(matches, reward, 0.5), PolicyEvaluation::rewardDifferenceBounds);
  summary.interceptions = perMatch(matches, interceptions, countBounds);
  summary.interceptionDifference = PolicyEvaluation::interval(pairedDifferences(matches, interceptions, 0.5));
  summary.teamInterceptions = perMatch(
    matches, [](const HeadToHeadSide& side) { return side.teamInterceptions; }, countBounds);
  summary.goals = perMatch(matches, goals, countBounds);
  summary.goalDifference = PolicyEvaluation::interval(pairedDifferences(matches, goals, 1.0));
  summary.shots = perMatch(
    matches, [](const HeadToHeadSide& side) { return side.shots; }, countBounds);
  summary.possession = perMatch(
    matches, [](const HeadToHeadSide& side) { return side.possession; }, shareBounds);

  std::vector<double> learnerPerSeed, baselinePerSeed;
  for(std::size_t m = 0; m < matches.size(); m += 2)
  {
    learnerPerSeed.push_back(matches[m].learner.interceptions + matches[m + 1].learner.interceptions);
    baselinePerSeed.push_back(matches[m].baseline.interceptions + matches[m + 1].baseline.interceptions);
  }
  summary.interceptionRatio = RatioBootstrap::interval(learnerPerSeed, baselinePerSeed);
  for(const HeadToHeadMatch& match : matches)
  {
    summary.learnerInterceptions += match.learner.interceptions;
    summary.baselineInterceptions += match.baseline.interceptions;
    summary.learnerGoals += match.learner.goals;
    summary.baselineGoals += match.baseline.goals;
    summary.wins += match.learner.goals > match.baseline.goals;
    summary.draws += match.learner.goals == match.baseline.goals;
    summary.losses += match.learner.goals < match.baseline.goals;
  }
  return summary;
}
