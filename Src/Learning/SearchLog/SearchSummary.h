/**
 * @file Learning/SearchLog/SearchSummary.h
 *
 * What a series of MCSDA searches says of the policy that made the decisions: how many there were
 * and when, how often the policy chose the search's best action, and what it gave up in value
 * where its action was evaluated (V(s, a*) - V(s, policy's action)).
 */

#pragma once

#include "Simulation/Match/MatchLogSearch.h"
#include <cstddef>
#include <cstdint>

class SearchSummary
{
public:
  void add(const MatchLogSearch& search);

  std::size_t decisions = 0;
  std::size_t followed = 0; /**< Decisions in which the policy chose the best action. */
  std::size_t rollouts = 0;
  std::uint32_t first = 0, last = 0; /**< Times of the earliest and latest decision, ms. */

  /** The share of the decisions followed, 0 without any. */
  double followedShare() const { return decisions ? static_cast<double>(followed) / static_cast<double>(decisions) : 0.0; }

  /** The mean value the policy's action lost against the best one, over the decisions where it was evaluated (0 if none). */
  double meanLoss() const { return compared ? loss / static_cast<double>(compared) : 0.0; }

private:
  double loss = 0.0;
  std::size_t compared = 0;
};
