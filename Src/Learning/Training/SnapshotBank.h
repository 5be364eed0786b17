/**
 * @file Learning/Training/SnapshotBank.h
 *
 * The initial state distribution of Algorithm 1 as a bank of whole-match snapshots (MatchSnapshot)
 * rather than a warm-up played anew before every roll-in. A fill plays bankMatches roll-in matches
 * (half with each kick-off team) with the current policy and takes bankSize snapshots in all, at
 * playing times drawn uniformly from 0..maxWarmUp — the times at which a warm-up would end. Every
 * bankRefresh iterations the bank is filled anew with the then current policy, so that its states
 * follow the policy as it changes. An iteration's roll-in starts from a copy of a snapshot drawn
 * for it, reseeded, so that two iterations that draw one snapshot still play different futures.
 * Everything is drawn from the streams snapshotBankFill and snapshotBankDraw: the same seed gives
 * the same bank and the same starts on any number of threads.
 */

#pragma once

#include "MCSDAParameters.h"
#include "RollIn.h"
#include "Representations/BehaviorControl/DefenderPolicy.h"
#include "Simulation/Match/MatchSnapshot.h"
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

class SnapshotBank
{
public:
  SnapshotBank(const RollIn& rollIn, const MCSDAParameters& parameters) : rollIn(rollIn), parameters(parameters) {}

  /**
   * The match iteration `iteration`'s roll-in starts from: the bank filled first if this iteration
   * is due a fill (fill f before iteration 1 + f * bankRefresh, with policyAt(f * bankRefresh), the
   * policy after that iteration), then a reseeded copy of the snapshot drawn for it.
   */
  std::unique_ptr<Match> start(std::uint64_t seed, int iteration, const std::function<DefenderPolicy(int iteration)>& policyAt, int threads);

  /** Fills the bank anew: fill number `fill` (0, 1, ...) of a training with this seed, played with `policy` on `threads` threads. */
  void fill(const DefenderPolicy& policy, std::uint64_t seed, int fill, int threads);

  /** A match to start iteration `iteration`'s roll-in from: a reseeded copy of the snapshot drawn for it. */
  std::unique_ptr<Match> draw(std::uint64_t seed, int iteration) const;

  /** The snapshots, in the order of their matches and times. */
  const std::vector<std::shared_ptr<const MatchSnapshot>>& snapshots() const { return bank; }

private:
  const RollIn& rollIn;
  const MCSDAParameters& parameters;
  std::vector<std::shared_ptr<const MatchSnapshot>> bank;
  int filled = -1; /**< The number of the last fill, -1 before the first. */
};
