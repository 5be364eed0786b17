/**
 * @file Learning/Evaluation/PolicyEvaluation.h
 *
 * The paper's evaluation: matches of the learner team (its defender plays MCSDADefenderCard with
 * a given policy) against the expert team, the same seeds for every policy, so that policies are
 * compared match by match (paired). Per match: the defender's average normalised reward (Eq. 2,
 * sampled every rewardSamplePeriod of play), its interceptions and the team's, goals scored and
 * conceded; with search parameters also how often its decisions were the best action of a Monte
 * Carlo search of them (DecisionSearch; the matches stay the same).
 */

#pragma once

#include "Learning/Training/MCSDAParameters.h"
#include "Representations/BehaviorControl/DefenderPolicy.h"
#include "Simulation/Match/Match.h"
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

struct PolicyMatchResult
{
  std::uint64_t seed = 0;
  double reward = 0.0; /**< The learner defender's average normalised reward. */
  int defenderInterceptions = 0;
  int teamInterceptions = 0;
  int goalsScored = 0;
  int goalsConceded = 0;
  double goalSideShare = 0.0; /**< The learner defender's share of time goal-side of the ball (PlayerStatistics::goalSideShare). */
  double ballGoalDistance = 0.0; /**< Its mean distance to the segment from the ball to its goal, mm. */
  DefenderDiagnosis diagnosis; /**< Where it stood, and the situations of the goals conceded. */
  int decisions = 0; /**< The learner's decisions searched (only with search parameters). */
  int followed = 0; /**< Of them, those in which it chose the search's best action. */
};

/**
 * A mean with its 95 % confidence interval: Student's t with n - 1 degrees of freedom, from 2 or
 * more values only, and clipped to the bounds of the quantity (Docs/MCSDA.md, "Evaluation").
 */
struct MeanInterval
{
  double mean = 0.0;
  int count = 0; /**< The values. */
  bool hasInterval = false; /**< Whether there is an interval (2 or more values). */
  double low = 0.0; /**< Only with hasInterval. */
  double high = 0.0;
  bool clipped = false; /**< Whether low or high is a bound of the quantity rather than the t-interval's end. */
};

/** The bounds of a quantity, which its intervals do not pass. */
struct QuantityBounds
{
  double lowest = -std::numeric_limits<double>::infinity();
  double highest = std::numeric_limits<double>::infinity();
};

namespace PolicyEvaluation
{
  /**
   * Plays one match of setup (first team: the learner) with the learner defender's policy replaced;
   * with search, its decisions are searched, and with playSearch it plays each search's best action
   * instead of its policy's (from the frame after the decision: online MCSDA; the policy still plays
   * the rollouts after their first step).
   */
  PolicyMatchResult play(const MatchSetup& setup, const SimModel& model, const DefenderPolicy& policy, const MCSDAParameters* search = nullptr, bool playSearch = false);

  /** results[p][s]: policy p in the match of seeds[s], played on `threads` threads (results do not depend on it). */
  std::vector<std::vector<PolicyMatchResult>> play(const MatchSetup& setup, const SimModel& model, const std::vector<DefenderPolicy>& policies, const std::vector<std::uint64_t>& seeds,
    int threads, const std::function<void(std::size_t done, std::size_t total)>& progress = {}, const MCSDAParameters* search = nullptr, bool playSearch = false);

  /** The defender's average normalised reward (Eq. 2) is within [0, 1]. */
  constexpr QuantityBounds rewardBounds = {0.0, 1.0};

  /** The paired difference of two such rewards is within [-1, 1]. */
  constexpr QuantityBounds rewardDifferenceBounds = {-1.0, 1.0};

  /** Mean and 95 % confidence interval of the values (none for fewer than 2), the interval clipped to the bounds. */
  MeanInterval interval(const std::vector<double>& values, const QuantityBounds& bounds = {});

  /** The 0.975 quantile of Student's t distribution with the degrees of freedom. */
  double studentT975(int degreesOfFreedom);
}
