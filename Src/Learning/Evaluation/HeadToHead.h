/**
 * @file Learning/Evaluation/HeadToHead.h
 *
 * The paper's head-to-head protocol: the learning team against the non-learning team, each
 * team's defender playing MCSDADefenderCard, the learner's with the learner policy, the other's
 * with the baseline policy (iteration 0). Each seed is played twice, the learner's team once as
 * the first team and once as the second, so that the two matches of a seed (a pair) differ only
 * in which side each policy plays. Per match and team: the defender's average normalised reward
 * (MatchStatistics, Eq. 2), its interceptions, the team's interceptions, goals, shots and share
 * of possession, and optionally the defender's reward trace (the samples' mean per second).
 */

#pragma once

#include "Representations/BehaviorControl/DefenderPolicy.h"
#include "Simulation/Match/Match.h"
#include <cstdint>
#include <functional>
#include <vector>

/** What one team and its defender did in a head-to-head match. */
struct HeadToHeadSide
{
  double reward = 0.0; /**< The defender's average normalised reward. */
  int interceptions = 0; /**< The defender's. */
  int teamInterceptions = 0;
  int goals = 0;
  int shots = 0;
  double possession = 0.0; /**< Share of the playing time in which the team touched the ball last, 0..1. */
  std::vector<double> trace; /**< Only if asked: the defender's reward samples averaged per second of play (NaN: a second without a sample). */
};

struct HeadToHeadMatch
{
  std::uint64_t seed = 0;
  int learnerTeam = 0; /**< 0: the learner's team is the first team of the match, 1: the second. */
  HeadToHeadSide learner, baseline;
};

namespace HeadToHead
{
  /**
   * Plays one match: setup.scenarios are the learner's team's and the baseline's team's (in this
   * order, whatever the side); the match's first team is the learner's if learnerTeam is 0.
   */
  HeadToHeadMatch play(const MatchSetup& setup, const SimModel& model, const DefenderPolicy& learner, const DefenderPolicy& baseline, std::uint64_t seed, int learnerTeam,
    bool traces = false);

  /**
   * results[p]: learner policy p against the baseline, the matches of seeds[s] at 2 s (learner
   * team 0) and 2 s + 1 (learner team 1); on `threads` threads (the results do not depend on it).
   */
  std::vector<std::vector<HeadToHeadMatch>> play(const MatchSetup& setup, const SimModel& model, const std::vector<DefenderPolicy>& learners, const DefenderPolicy& baseline,
    const std::vector<std::uint64_t>& seeds, int threads, bool traces = false, const std::function<void(std::size_t done, std::size_t total)>& progress = {});
}
