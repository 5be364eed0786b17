/**
 * @file Learning/Training/MCSDATrainer.cpp
 */

#include "MCSDATrainer.h"
#include "LearnerPolicy.h"
#include "SearchRecord.h"
#include "TrainingDescription.h"
#include "Learning/SearchLog/SearchLog.h"
#include "Modules/BehaviorControl/DefenderActionProvider/DefenderActionProvider.h"
#include "Simulation/Match/MatchLogPaths.h"
#include "Simulation/World/RandomStreams.h"
#include "Simulation/World/SimRandom.h"
#include "Tools/Streams/Crc32.h"
#include <algorithm>
#include <chrono>
#include <stdexcept>

MCSDATrainer::MCSDATrainer(const SimModel& model, const std::string& configDirectory, const MCSDAParameters& parameters, std::uint64_t seed, int threads, TrainingInit init) : model(model), parameters(parameters), initialisation(init), learner(learnerSettings(parameters, seed, DefenderActionProvider::ownGoal(model.field))), rollIn(model, configDirectory, this->parameters), evaluator(model, this->parameters, threads), threads(threads), bank(rollIn, this->parameters)
{
  state.seed = seed;
  rollIn.takeMatchSnapshots(evaluator.needsMatchSnapshots());
}

std::string MCSDATrainer::description(const std::vector<DefenderSample>& demonstrations) const
{
  if(initialisation == TrainingInit::none)
    return TrainingDescription::describeUninitialised(parameters, evaluator.backendParameters());
  // The CRC-32 that their dataset file ends with (that of the whole file, CRC included, is the same for every file).
  const std::string bytes = DefenderDataset::encode(demonstrations);
  return TrainingDescription::describe(parameters, evaluator.backendParameters(), Crc32::compute(bytes.data(), bytes.size() - 4));
}

PolicyLearnerSettings MCSDATrainer::learnerSettings(const MCSDAParameters& parameters, std::uint64_t seed, const Vector2f& ownGoal)
{
  PolicyLearnerSettings settings;
  settings.kind = classifierKind(parameters.classifier);
  if(!isExportable(settings.kind))
    throw std::invalid_argument("classifier '" + parameters.classifier + "' cannot be exported to the plugin's policy (use tree or forest)");
  settings.trees = parameters.trees;
  settings.maxDepth = parameters.maxDepth;
  settings.minSampleCount = parameters.minSampleCount;
  settings.goalLineFeatures = parameters.features == FeatureSets::goalLine;
  settings.ownGoal = ownGoal;
  settings.seed = seed;
  return settings;
}

std::vector<DefenderSample> MCSDATrainer::imitationSet(const std::vector<DefenderSample>& demonstrations, int count, std::uint64_t seed)
{
  if(count <= 0 || static_cast<std::size_t>(count) >= demonstrations.size())
    return demonstrations;
  // A partial Fisher-Yates draw (no std::uniform_int_distribution: portable), kept in file order.
  std::vector<std::size_t> indices(demonstrations.size());
  for(std::size_t i = 0; i < indices.size(); ++i)
    indices[i] = i;
  SimRandom random(streamSeed(seed, RandomStream::imitationSet));
  for(std::size_t i = 0; i < static_cast<std::size_t>(count); ++i)
    std::swap(indices[i], indices[i + static_cast<std::size_t>(random.next() % (indices.size() - i))]);
  indices.resize(static_cast<std::size_t>(count));
  std::sort(indices.begin(), indices.end());
  std::vector<DefenderSample> chosen;
  chosen.reserve(indices.size());
  for(const std::size_t index : indices)
    chosen.push_back(demonstrations[index]);
  return chosen;
}

DefenderPolicy MCSDATrainer::standingPolicy()
{
  return singleActionPolicy(DefenderAction::stand, "no initialisation: always stand");
}

void MCSDATrainer::start(const std::vector<DefenderSample>& demonstrations)
{
  if(initialisation == TrainingInit::none && !demonstrations.empty())
    throw std::invalid_argument("a training without initialisation imitates no demonstrations");
  if(initialisation == TrainingInit::imitation && demonstrations.empty())
    throw std::invalid_argument("no demonstrations to imitate");
  state.description = description(demonstrations);
  state.fingerprint = TrainingDescription::fingerprint(state.description, state.seed);
  state.iteration = 0;
  state.meanValues.clear();
  if(initialisation == TrainingInit::none)
  {
    state.dataset.clear();
    state.policy = standingPolicy();
    return;
  }
  state.dataset = imitationSet(demonstrations, parameters.demonstrations, state.seed);
  for(DefenderSample& sample : state.dataset)
  {
    sample.source = DefenderSample::demonstration;
    sample.iteration = 0;
  }
  retrain();
}

std::string MCSDATrainer::initMismatch(const TrainerCheckpoint& checkpoint, TrainingInit init)
{
  const TrainingInit made = TrainingDescription::init(checkpoint.description);
  if(made == init)
    return "";
  return "the checkpoint is of a training with --init " + TrainingInits::name(made) + ", not --init " + TrainingInits::name(init) + " (give --init " + TrainingInits::name(made) + " to go on with it)";
}

void MCSDATrainer::resume(const TrainerCheckpoint& checkpoint, const std::vector<DefenderSample>& demonstrations, const std::string& demonstrationsName)
{
  const std::string otherInit = initMismatch(checkpoint, initialisation);
  if(!otherInit.empty())
    throw std::runtime_error(otherInit);
  const std::string now = description(demonstrations);
  std::string differences;
  const auto add = [&differences](const std::string& what, const std::string& before, const std::string& after) {
    differences += (differences.empty() ? "" : "; ") + what + " " + before + " in the checkpoint, " + after + " now";
  };
  if(checkpoint.seed != state.seed)
    add("seed", std::to_string(checkpoint.seed), std::to_string(state.seed));
  for(const std::string& name : TrainingDescription::differing(checkpoint.description, now))
    add(name == TrainingDescription::demonstrationsChecksum ? "the CRC-32 of the demonstrations (" + demonstrationsName + ")" : name,
      TrainingDescription::value(checkpoint.description, name), TrainingDescription::value(now, name));
  if(differences.empty() && checkpoint.fingerprint != TrainingDescription::fingerprint(now, state.seed))
    differences = "its fingerprint does not match its values";
  if(!differences.empty())
    throw std::runtime_error("the checkpoint was made with other training parameters: " + differences);
  state = checkpoint;
}

void MCSDATrainer::iterate(const RollInLog* log)
{
  const int iteration = state.iteration + 1;
  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<Match> match = rollInMatch(iteration);
  std::unique_ptr<MatchRecorder> recorder;
  if(log)
  {
    MatchLogHeader header = MatchRecorder::header(*match, log->created);
    MatchLogPaths::record(header, log->scene, match->setup().configDirectory);
    recorder = std::make_unique<MatchRecorder>(log->path, header, *match);
  }
  states = fromBank() ? rollIn.playFrom(state.policy, *match, recorder.get()) : rollIn.play(state.policy, state.seed, iteration, *match, recorder.get());
  const auto rolledIn = std::chrono::steady_clock::now();
  values = evaluator.evaluate(states, state.policy, state.seed, iteration, recorder != nullptr);
  const auto evaluated = std::chrono::steady_clock::now();
  if(recorder)
  {
    for(std::size_t i = 0; i < states.size(); ++i)
      SearchLog::write(recorder->log(), searchRecord(states[i], values[i], iteration));
    recorder->close(*match);
    for(ActionValues& value : values)
      for(std::vector<RolloutTrace>& traces : value.traces)
        traces.clear();
  }
  match.reset();
  timing.rollIn += std::chrono::duration<double>(rolledIn - start).count();
  timing.rollouts += std::chrono::duration<double>(evaluated - rolledIn).count();
  float sum = 0.f;
  for(std::size_t i = 0; i < states.size(); ++i)
  {
    DefenderSample sample;
    sample.features = states[i].features;
    sample.action = values[i].best;
    sample.source = DefenderSample::mcsda;
    sample.iteration = static_cast<std::uint32_t>(iteration);
    state.dataset.push_back(sample);
    sum += values[i].bestValue;
  }
  state.meanValues.push_back(states.empty() ? 0.f : sum / static_cast<float>(states.size()));
  state.iteration = iteration;
  retrain();
  timing.retraining += std::chrono::duration<double>(std::chrono::steady_clock::now() - evaluated).count();
}

std::unique_ptr<Match> MCSDATrainer::rollInMatch(int iteration)
{
  if(fromBank())
    return bank.start(
      state.seed, iteration, [this](int k) { return policyOfIteration(k); }, threads);
  std::unique_ptr<Match> match = nextMatchIteration == iteration ? nextMatch.get() : rollIn.prepare(state.seed, iteration);
  // The next iteration's match does not depend on this iteration's policy: build it meanwhile.
  nextMatch = std::async(std::launch::async, [this, seed = state.seed, iteration] { return rollIn.prepare(seed, iteration + 1); });
  nextMatchIteration = iteration + 1;
  return match;
}

DefenderPolicy MCSDATrainer::policyOfIteration(int k) const
{
  if(k == state.iteration)
    return state.policy;
  if(k > state.iteration || k < 0)
    throw std::logic_error("the policy of iteration " + std::to_string(k) + " is asked for at iteration " + std::to_string(state.iteration));
  std::vector<DefenderSample> samples;
  for(const DefenderSample& sample : state.dataset)
    if(static_cast<int>(sample.iteration) <= k)
      samples.push_back(sample);
  if(samples.empty())
    return standingPolicy();
  DefenderPolicy policy = learnDefenderPolicy(samples, learner);
  policy.iteration = k;
  return policy;
}

void MCSDATrainer::retrain()
{
  state.policy = learnDefenderPolicy(state.dataset, learner);
  state.policy.iteration = state.iteration;
  const std::string uninitialised = initialisation == TrainingInit::none ? " without initialisation" : "";
  state.policy.name = (state.iteration == 0 ? std::string("imitation of ") : "mcsda iteration " + std::to_string(state.iteration) + uninitialised + ": ") + state.policy.name;
}
