/**
 * @file Simulation/Match/MatchSnapshot.h
 *
 * A whole running match frozen at one step: the world and its random generator, the referee and
 * GameController state, the team messages in transit, the statistics, and every robot's mind —
 * its blackboard, every module, card (with its option state) and skill, its perception state.
 * Any number of matches can be started from one snapshot, on any threads at once; each goes on
 * exactly as the original would have (the same steps give the same match log, byte for byte),
 * unless it is reseeded (Match::reseed). How: every object is copied with its copy constructor,
 * the references of the module forms bound anew to the copy's blackboard (Docs/Snapshots.md).
 */

#pragma once

#include "Match.h"
#include <memory>
#include <stdexcept>
#include <string>

class MatchSnapshot
{
public:
  /** Takes a snapshot of a match (which is not changed and may go on). */
  explicit MatchSnapshot(const Match& match);

  /** A new match that continues from the snapshot, independent of it and of every other. May be called from several threads at once. */
  std::unique_ptr<Match> start() const;

  /** The match as it was when the snapshot was taken. */
  const Match& match() const { return *frozen; }

private:
  std::unique_ptr<const Match> frozen;
};

/** Two matches that should be equal are not. */
class SnapshotMismatch : public std::runtime_error
{
public:
  explicit SnapshotMismatch(const std::string& message) : std::runtime_error(message) {}
};

namespace MatchSnapshots
{
  /**
   * The first difference of two matches' minds, "" if none: robot by robot, every representation
   * of the blackboards (as .cfg text), with the module that provides it; then the world's clock.
   */
  std::string firstDifference(Match& a, Match& b);

  /**
   * Checks that a snapshot of `match` is complete: a copy and the match itself are stepped side by
   * side for `frames` behaviour frames and compared after each (firstDifference). Throws
   * SnapshotMismatch naming the frame, the robot, the representation and its provider (a module
   * whose copy forgot state). Steps `match` on.
   */
  void verify(Match& match, int frames);
}
