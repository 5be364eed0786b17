/**
 * @file Simulation/World/RandomStreams.cpp
 */

#include "RandomStreams.h"
#include "SimRandom.h"
#include <stdexcept>
#include <string>

const std::vector<RandomStreamInfo>& RandomStreams::all()
{
  static const std::vector<RandomStreamInfo> streams = {
    {RandomStream::robotPerception, 1000, "robotPerception", "a robot's simulated perception: ball, obstacles and pose errors (member: the robot's index)"},
    {RandomStream::teamCommunication, 1, "teamCommunication", "the simulated team messages: loss and delay"},
    {RandomStream::rolloutActions, 1, "rolloutActions", "MCSDA: the actions evaluated in a state when actionSubsample > 0 (indices: iteration, state)"},
    {RandomStream::rollouts, 1, "rollouts", "MCSDA: one rollout's noise, the same for every action (indices: iteration, state, simulation)"},
    {RandomStream::rollInMatch, 1, "rollInMatch", "MCSDA: the seed of an iteration's roll-in match (index: iteration)"},
    {RandomStream::rollInWarmUp, 1, "rollInWarmUp", "MCSDA: the warm-up before a roll-in's first state (index: iteration)"},
    {RandomStream::imitationSet, 1, "imitationSet", "MCSDA: which demonstrations form the imitation set"},
    {RandomStream::decisionSearch, 1, "decisionSearch", "match/evaluate --search: the rollouts of a match's decisions (index: the decision's number)"},
    {RandomStream::crossValidationFolds, 1, "crossValidationFolds", "learn --compare: the stratified folds"},
    {RandomStream::classifier, 1, "classifier", "the classifier's training (seeds OpenCV's cv::RNG)"},
    {RandomStream::ratioBootstrap, 1, "ratioBootstrap", "evaluate --head-to-head: the seeds resampled for the interception ratio's bootstrap interval"},
    {RandomStream::snapshotBankFill, 1, "snapshotBankFill", "mcsda train (rollInStart = snapshotBank): the matches that fill the bank of roll-in starts and the times of their snapshots, per fill and match"},
    {RandomStream::snapshotBankDraw, 1, "snapshotBankDraw", "mcsda train (rollInStart = snapshotBank): the snapshot an iteration's roll-in starts from and the reseeding of its copy, per iteration"},
  };
  return streams;
}

std::uint64_t RandomStreams::mix(std::uint64_t x, std::uint64_t n)
{
  return SimRandom(x ^ (0x51ed2701ull * (n + 1))).next();
}

std::uint64_t streamSeed(std::uint64_t seed, RandomStream stream, std::initializer_list<std::uint64_t> indices)
{
  std::uint64_t x = RandomStreams::mix(seed, static_cast<std::uint64_t>(stream));
  for(const std::uint64_t index : indices)
    x = RandomStreams::mix(x, index);
  return x;
}

std::uint64_t memberSeed(std::uint64_t seed, RandomStream stream, std::uint64_t member)
{
  for(const RandomStreamInfo& info : RandomStreams::all())
    if(info.stream == stream && member >= info.count)
      throw std::out_of_range(std::string("member ") + std::to_string(member) + " of the random stream " + info.name + ", which has " + std::to_string(info.count));
  return RandomStreams::mix(seed, static_cast<std::uint64_t>(stream) + member);
}
