/**
 * @file Simulation/World/RandomStreams.h
 *
 * Every random stream of the project in one table, one mixing function and one generator family
 * (SimRandom). A stream's generator is seeded with streamSeed(seed, stream, indices): the root
 * seed (a match's or a training's) mixed with the stream's number, then with each index (for
 * example iteration, state and simulation of a rollout). A stream with a range of numbers
 * (robotPerception: one per robot) is mixed with its number plus the member instead. The world
 * itself (physics, walk noise, the referee) draws from a match's root seed. Docs/Randomness.md
 * lists what each stream drives; RandomStreamsTest checks that no two streams share a number.
 */

#pragma once

#include <cstdint>
#include <initializer_list>
#include <vector>

/** The streams; the value is the stream's (first) number. */
enum class RandomStream : std::uint64_t
{
  robotPerception = 0, /**< + the robot's index: its simulated perception (ball, obstacles, pose errors). */
  teamCommunication = 1000, /**< The simulated team messages: loss and delay. */
  rolloutActions = 2001, /**< MCSDA: the actions evaluated in a state (actionSubsample), per iteration and state. */
  rollouts = 2002, /**< MCSDA: one rollout's noise, per iteration, state and simulation (the same for every action). */
  rollInMatch = 2003, /**< MCSDA: the seed of an iteration's roll-in match. */
  rollInWarmUp = 2004, /**< MCSDA: how long an iteration's roll-in plays before its first state. */
  imitationSet = 2005, /**< MCSDA: which demonstrations form the imitation set D_e. */
  decisionSearch = 2006, /**< match/evaluate --search: the rollouts of a match's decisions (their number as iteration). */
  crossValidationFolds = 2007, /**< learn --compare: the stratified folds. */
  classifier = 2008, /**< The classifier's own generator (OpenCV's cv::RNG: the one other family, seeded from this stream). */
  ratioBootstrap = 2009, /**< evaluate --head-to-head: the resampled seeds of the interception ratio's bootstrap interval. */
  snapshotBankFill = 2010, /**< MCSDA: the matches that fill a bank of roll-in starts and the times of their snapshots, per fill and match. */
  snapshotBankDraw = 2011, /**< MCSDA: which snapshot of the bank an iteration's roll-in starts from, and the reseeding of its copy. */
};

struct RandomStreamInfo
{
  RandomStream stream;
  std::uint64_t count; /**< Numbers it takes: 1, or one per member. */
  const char* name;
  const char* drives; /**< What it drives, for Docs and tools. */
};

namespace RandomStreams
{
  /** The table of all streams (in the order of their numbers). */
  const std::vector<RandomStreamInfo>& all();

  /** The one mixing function: a 64-bit value from x and n, different for every n (SimRandom's splitmix64 seeding). */
  std::uint64_t mix(std::uint64_t x, std::uint64_t n);
}

/** The seed of a stream's generator: the root seed mixed with the stream's number, then with each index. */
std::uint64_t streamSeed(std::uint64_t seed, RandomStream stream, std::initializer_list<std::uint64_t> indices = {});

/** The seed of one member of a stream with a range of numbers (e.g. one robot's perception). */
std::uint64_t memberSeed(std::uint64_t seed, RandomStream stream, std::uint64_t member);
