/**
 * @file Simulation/Match/MatchSeries.h
 *
 * Many matches, one per seed, on several threads at once; each match is independent and
 * deterministic, so the results do not depend on the number of threads. The table sums them
 * up per team and per player (as Docs/Simulation.md reports for the two opponent styles).
 */

#pragma once

#include "Match.h"
#include <functional>
#include <string>
#include <vector>

struct MatchResult
{
  std::uint64_t seed = 0;
  std::array<int, 2> score = {0, 0};
  std::array<TeamStatistics, 2> teams;
  std::vector<PlayerStatistics> players;
  std::vector<std::string> names;
  unsigned playingTime = 0;
  double wallSeconds = 0.0;
  float farthestFromCentre = 0.f; /**< The largest |x| / carpet half length or |y| / carpet half width of any robot (<= 1: on the carpet). */
};

namespace MatchSeries
{
  /** Called with each match before it is played (e.g. to give a robot a policy); may play steps. */
  using Prepare = std::function<void(Match&)>;

  /**
   * Calls job(0) ... job(count - 1) on `threads` threads (the caller's among them), each index
   * once. The first exception a job throws stops the others from starting and is rethrown.
   */
  void runInParallel(std::size_t count, int threads, const std::function<void(std::size_t)>& job);

  /**
   * Plays one match per seed (setup.seed is replaced), on `threads` threads.
   * @param done Called (under a lock) after each match with the number done so far.
   * @param prepare Called (on the match's thread) with each match before it is played.
   */
  std::vector<MatchResult> play(const MatchSetup& setup, const std::vector<std::uint64_t>& seeds, int threads, const std::function<void(const MatchResult&, std::size_t)>& done = {},
    const Prepare& prepare = {});

  /** One match, prepared and played to the end, as a result. */
  MatchResult play(const MatchSetup& setup, const Prepare& prepare = {});

  /** The per-match lines and the totals per team and player. */
  std::string table(const MatchSetup& setup, const std::vector<MatchResult>& results);
}
