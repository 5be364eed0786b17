/**
 * @file Learning/Evaluation/SeedRegistry.cpp
 */

#include "SeedRegistry.h"
#include "Learning/Training/TrainerCheckpoint.h"
#include "Simulation/World/RandomStreams.h"
#include "Tools/Messages.h"
#include "Tools/Streams/InStreams.h"
#include "Tools/Streams/ParameterRules.h"
#include <unordered_map>

namespace
{
  std::string range(const SeedRange& seeds)
  {
    return std::to_string(seeds.first) + "-" + std::to_string(seeds.last);
  }

  void checkRange(ParameterRules& rules, const std::string& attribute, const SeedRange& seeds)
  {
    if(seeds.last < seeds.first)
      rules.broken(attribute + ".last", static_cast<double>(seeds.last), "at least its first, " + std::to_string(seeds.first));
  }

  /** What the seed was used for ("" if it was not), the derived roll-in seeds looked up in rollIns. */
  std::string use(const SeedRegistry& registry, std::uint64_t seed, const std::unordered_map<std::uint64_t, std::pair<std::uint64_t, int>>& rollIns)
  {
    for(const SeedRange& seeds : registry.used)
      if(seed >= seeds.first && seed <= seeds.last)
        return "seed " + std::to_string(seed) + " is one of the seeds " + range(seeds) + " used for " + seeds.use;
    for(const std::uint64_t training : registry.training.seeds)
      if(seed == training)
        return "seed " + std::to_string(seed) + " is a training seed (" + registry.training.use + ")";
    const auto rollIn = rollIns.find(seed);
    if(rollIn != rollIns.end())
      return "seed " + std::to_string(seed) + " is the roll-in match seed of iteration " + std::to_string(rollIn->second.second) + " of the training with seed " +
        std::to_string(rollIn->second.first) + " (" + registry.training.use + ")";
    return "";
  }

  /** The roll-in match seeds of the trainings: seed -> (training seed, iteration). */
  std::unordered_map<std::uint64_t, std::pair<std::uint64_t, int>> rollInSeeds(const TrainingSeeds& training)
  {
    std::unordered_map<std::uint64_t, std::pair<std::uint64_t, int>> seeds;
    for(const std::uint64_t seed : training.seeds)
      for(int iteration = 1; iteration <= training.iterations; ++iteration)
        seeds.emplace(streamSeed(seed, RandomStream::rollInMatch, {static_cast<std::uint64_t>(iteration)}), std::make_pair(seed, iteration));
    return seeds;
  }
}

SeedRegistry SeedRegistry::read(const std::string& path)
{
  InMapFile stream(path);
  if(!stream.exists())
    throw UnreadableFileError(path);
  SeedRegistry registry;
  stream >> registry;
  ParameterRules rules(stream);
  for(std::size_t i = 0; i < registry.used.size(); ++i)
    checkRange(rules, "used[" + std::to_string(i) + "]", registry.used[i]);
  checkRange(rules, "heldOut", registry.heldOut);
  rules.within("training.iterations", registry.training.iterations, 0, TrainerCheckpointFile::maxIterations);
  rules.check();
  return registry;
}

std::string SeedRegistry::firstUsed(const std::vector<std::uint64_t>& seeds) const
{
  const auto rollIns = rollInSeeds(training);
  for(const std::uint64_t seed : seeds)
  {
    const std::string found = use(*this, seed, rollIns);
    if(!found.empty())
      return found;
  }
  return "";
}

std::string SeedRegistry::heldOutUsed() const
{
  for(const SeedRange& seeds : used)
    if(seeds.first <= heldOut.last && heldOut.first <= seeds.last)
      return "the held-out seeds " + heldOutRange() + " overlap the seeds " + range(seeds) + " used for " + seeds.use;
  // The training seeds and their roll-in seeds in order (a set of them would be no faster: they are looked up once).
  std::vector<std::uint64_t> trainingSeeds;
  for(const std::uint64_t seed : training.seeds)
  {
    trainingSeeds.push_back(seed);
    for(int iteration = 1; iteration <= training.iterations; ++iteration)
      trainingSeeds.push_back(streamSeed(seed, RandomStream::rollInMatch, {static_cast<std::uint64_t>(iteration)}));
  }
  for(const std::uint64_t seed : trainingSeeds)
    if(seed >= heldOut.first && seed <= heldOut.last)
      return "among the held-out seeds " + heldOutRange() + ", " + use(*this, seed, rollInSeeds(training));
  return "";
}

std::string SeedRegistry::heldOutRange() const
{
  return range(heldOut);
}
