/**
 * @file Learning/Training/SnapshotBank.cpp
 */

#include "SnapshotBank.h"
#include "LearnerPolicy.h"
#include "Simulation/Match/MatchSeries.h"
#include "Simulation/World/RandomStreams.h"
#include <algorithm>
#include <stdexcept>

void SnapshotBank::fill(const DefenderPolicy& policy, std::uint64_t seed, int fill, int threads)
{
  const std::size_t matches = static_cast<std::size_t>(std::max(1, parameters.bankMatches));
  const int size = std::max(1, parameters.bankSize);
  std::vector<std::vector<std::shared_ptr<const MatchSnapshot>>> taken(matches);
  MatchSeries::runInParallel(matches, threads, [&](std::size_t m) {
    SimRandom random(streamSeed(seed, RandomStream::snapshotBankFill, {static_cast<std::uint64_t>(fill), m}));
    // Match m takes every matches-th of the bank's snapshots, at times a warm-up could end.
    std::vector<unsigned> times;
    for(int i = static_cast<int>(m); i < size; i += static_cast<int>(matches))
      times.push_back(static_cast<unsigned>(random.uniform() * static_cast<float>(std::max(0, parameters.maxWarmUp))));
    std::sort(times.begin(), times.end());
    const std::unique_ptr<Match> match = rollIn.prepareMatch(random.next(), static_cast<int>(m % 2));
    installPolicy(*match, rollIn.learnerIndex(), policy);
    for(const unsigned time : times)
    {
      while(match->statistics().playingTime() < time && match->step())
        continue;
      taken[m].push_back(std::make_shared<const MatchSnapshot>(*match));
    }
  });
  filled = fill;
  bank.clear();
  for(auto& snapshots : taken)
    for(auto& snapshot : snapshots)
      bank.push_back(std::move(snapshot));
}

std::unique_ptr<Match> SnapshotBank::start(std::uint64_t seed, int iteration, const std::function<DefenderPolicy(int iteration)>& policyAt, int threads)
{
  const int refresh = std::max(1, parameters.bankRefresh);
  const int due = (iteration - 1) / refresh;
  if(due != filled)
    fill(policyAt(due * refresh), seed, due, threads);
  return draw(seed, iteration);
}

std::unique_ptr<Match> SnapshotBank::draw(std::uint64_t seed, int iteration) const
{
  if(bank.empty())
    throw std::logic_error("the bank of roll-in starts is empty (fill it first)");
  SimRandom random(streamSeed(seed, RandomStream::snapshotBankDraw, {static_cast<std::uint64_t>(iteration)}));
  std::unique_ptr<Match> match = bank[static_cast<std::size_t>(random.next() % bank.size())]->start();
  match->reseed(random);
  return match;
}
