/**
 * @file Learning/Training/RollIn.h
 *
 * The roll-in of one MCSDA iteration: a match of the learner team against the expert team,
 * started at a kick-off in PLAYING (the initial state distribution: a random 0..maxWarmUp ms of
 * play with the current policy first), in which the learner's defender plays with the current
 * policy. Every decision it then makes in PLAYING, while on the field, is a state s_t: the true
 * world for the rollouts and the features it perceived for the label; T of them.
 */

#pragma once

#include "MCSDAParameters.h"
#include "Representations/BehaviorControl/DefenderPolicy.h"
#include "RolloutStart.h"
#include "Simulation/Match/Match.h"
#include "Simulation/Match/MatchRecorder.h"
#include "Simulation/World/SimModel.h"
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

class RollIn
{
public:
  RollIn(const SimModel& model, const std::string& configDirectory, const MCSDAParameters& parameters);

  /** The states of iteration `iteration`'s roll-in (fewer than T if maxRollInTime runs out). */
  std::vector<RolloutStart> play(const DefenderPolicy& policy, std::uint64_t seed, int iteration) const;

  /**
   * The same, in a match built beforehand by prepare() for this seed and iteration. Every step goes
   * to the recorder if given, and the match then goes on for H decision periods after the last state.
   */
  std::vector<RolloutStart> play(const DefenderPolicy& policy, std::uint64_t seed, int iteration, Match& match, MatchRecorder* recorder = nullptr) const;

  /**
   * Builds the match of an iteration's roll-in. It does not depend on the policy, so the
   * trainer builds the next iteration's match on another thread while this one plays.
   */
  std::unique_ptr<Match> prepare(std::uint64_t seed, int iteration) const;

  /** A roll-in match of the given match seed and kick-off team (0 or 1). */
  std::unique_ptr<Match> prepareMatch(std::uint64_t matchSeed, int kickOffTeam) const;

  /**
   * The roll-in from a match that is already under way (a start drawn from a bank of snapshots):
   * no warm-up, every decision from the match's first step on is a state.
   */
  std::vector<RolloutStart> playFrom(const DefenderPolicy& policy, Match& match, MatchRecorder* recorder = nullptr) const;

  /** Whether every state gets a snapshot of the match just before the learner's decision (RolloutStart::match). */
  void takeMatchSnapshots(bool take) { snapshots = take; }

  /** The learner's robot index in a roll-in's match (throws std::runtime_error if the scene has none). */
  int learnerIndex() const;

private:
  /** Plays until T states are labelled or maxRollInTime ran out after warmUpEnd (playing time, ms). */
  std::vector<RolloutStart> collect(Match& match, unsigned warmUpEnd, MatchRecorder* recorder) const;

  const SimModel& model;
  std::string configDirectory;
  const MCSDAParameters& parameters;
  bool snapshots = false;
};
