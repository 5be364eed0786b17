/**
 * @file Learning/Training/MCSDATrainer.cpp
 */

#include "MCSDATrainer.h"
#include "Simulation/Match/MatchLogCrc.h"
#include "Tools/Streams/OutStreams.h"
#include <stdexcept>

MCSDATrainer::MCSDATrainer(const SimModel& model, const std::string& configDirectory, const MCSDAParameters& parameters, std::uint64_t seed, int threads) : model(model), parameters(parameters), learner(learnerSettings(parameters, seed)), rollIn(model, configDirectory, this->parameters), evaluator(model, this->parameters, threads)
{
  state.seed = seed;
  state.fingerprint = fingerprint(parameters, seed);
}

std::uint64_t MCSDATrainer::fingerprint(const MCSDAParameters& parameters, std::uint64_t seed)
{
  OutMapString text;
  text << parameters;
  const std::string bytes = text.text();
  return RolloutEvaluator::streamSeed(seed, MatchLogCrc::compute(bytes.data(), bytes.size()), bytes.size());
}

PolicyLearnerSettings MCSDATrainer::learnerSettings(const MCSDAParameters& parameters, std::uint64_t seed)
{
  PolicyLearnerSettings settings;
  settings.kind = classifierKind(parameters.classifier);
  if(!isExportable(settings.kind))
    throw std::invalid_argument("classifier '" + parameters.classifier + "' cannot be exported to the plugin's policy (use tree or forest)");
  settings.trees = parameters.trees;
  settings.maxDepth = parameters.maxDepth;
  settings.minSampleCount = parameters.minSampleCount;
  settings.seed = seed;
  return settings;
}

void MCSDATrainer::start(const std::vector<DefenderSample>& demonstrations)
{
  if(demonstrations.empty())
    throw std::invalid_argument("no demonstrations to imitate");
  state.iteration = 0;
  state.meanValues.clear();
  state.dataset = demonstrations;
  for(DefenderSample& sample : state.dataset)
  {
    sample.source = DefenderSample::demonstration;
    sample.iteration = 0;
  }
  retrain();
}

void MCSDATrainer::resume(const TrainerCheckpoint& checkpoint)
{
  if(checkpoint.fingerprint != state.fingerprint || checkpoint.seed != state.seed)
    throw std::runtime_error("the checkpoint was made with other training parameters or another seed");
  state = checkpoint;
}

void MCSDATrainer::iterate()
{
  const int iteration = state.iteration + 1;
  states = rollIn.play(state.policy, state.seed, iteration);
  values = evaluator.evaluate(states, state.policy, state.seed, iteration);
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
}

void MCSDATrainer::retrain()
{
  state.policy = learnDefenderPolicy(state.dataset, learner);
  state.policy.iteration = state.iteration;
  state.policy.name = (state.iteration == 0 ? std::string("imitation of ") : "mcsda iteration " + std::to_string(state.iteration) + ": ") + state.policy.name;
}
