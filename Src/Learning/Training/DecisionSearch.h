/**
 * @file Learning/Training/DecisionSearch.h
 *
 * The Monte Carlo search of the MCSDA defenders' decisions in a match as it is played (mcsda match
 * --search): after every step in which an MCSDA defender decided in PLAYING on the field, its state
 * is evaluated as the trainer evaluates a roll-in state — every feasible action by K rollouts of
 * horizon H, the robot's own policy after the first step — and given as a search record, so that a
 * replay shows where the learned policy and the search agree. It reads the match and changes
 * nothing in it: the rollouts run on copies, with random streams of their own.
 */

#pragma once

#include "MCSDAParameters.h"
#include "RolloutEvaluator.h"
#include "Simulation/Match/Match.h"
#include "Simulation/Match/MatchLogSearch.h"
#include <cstdint>
#include <memory>
#include <vector>

class DecisionSearch
{
public:
  /** For a match, with the rollout parameters of mcsda.cfg; the rollouts run on `threads` threads. */
  DecisionSearch(const Match& match, const MCSDAParameters& parameters, int threads = 1);

  /**
   * Call before every Match::step(): for a back-end whose rollouts start from the whole match
   * (fullMatch), a snapshot of it when an MCSDA defender's decision is due in the step.
   */
  void beforeStep(const Match& match);

  /** The searches of the decisions made in the match's last step (call after every Match::step()). */
  std::vector<MatchLogSearch> searchLastStep(Match& match);

private:
  MCSDAParameters parameters;
  RolloutEvaluator evaluator;
  std::uint64_t seed;
  std::vector<unsigned> lastDecision; /**< Per robot: the time of the decision seen last. */
  std::shared_ptr<const MatchSnapshot> before; /**< The match before the last step, if beforeStep took one. */
  int searched = 0; /**< Decisions so far: each one's rollouts draw from streams of their own. */
};
