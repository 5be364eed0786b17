/**
 * @file Learning/Training/RolloutEvaluator.cpp
 */

#include "RolloutEvaluator.h"
#include "Simulation/Match/MatchSeries.h"
#include <cmath>

RolloutEvaluator::RolloutEvaluator(const SimModel& model, const MCSDAParameters& parameters, int threads) : model(model), parameters(parameters), threads(threads)
{
  backend = RolloutBackends::create(parameters.backend, settings(model, parameters), parameters.rolloutsDirectory, &backendText);
}

RolloutSettings RolloutEvaluator::settings(const SimModel& model, const MCSDAParameters& parameters)
{
  RolloutSettings settings;
  settings.model = &model;
  settings.horizon = parameters.horizon;
  settings.decisionPeriod = parameters.decisionPeriod;
  settings.ballPositionNoise = parameters.ballPositionNoise;
  settings.ballVelocityNoise = parameters.ballVelocityNoise;
  settings.motion = parameters.motion;
  settings.reward = parameters.reward;
  return settings;
}

std::vector<DefenderAction::Action> RolloutEvaluator::actionsToEvaluate(const RolloutStart& state, std::uint64_t seed, int iteration, int index) const
{
  const Vector2f position = SimModel::teamToWorld(state.team).inverse() * state.world.robots[state.learner].pose.translation;
  std::vector<DefenderAction::Action> actions;
  FOREACH_ENUM(DefenderAction::Action, action)
  if(DefenderMotion::isFeasible(action, position, model.field, parameters.motion))
    actions.push_back(action);
  if(parameters.actionSubsample > 0 && parameters.actionSubsample < static_cast<int>(actions.size()))
  {
    // A random subset, kept in enum order (partial Fisher-Yates shuffle).
    SimRandom random(streamSeed(seed, RandomStream::rolloutActions, {static_cast<std::uint64_t>(iteration), static_cast<std::uint64_t>(index)}));
    for(int i = 0; i < parameters.actionSubsample; ++i)
      std::swap(actions[i], actions[i + static_cast<int>(random.next() % (actions.size() - i))]);
    actions.resize(parameters.actionSubsample);
    std::sort(actions.begin(), actions.end());
  }
  return actions;
}

std::vector<ActionValues> RolloutEvaluator::evaluate(const std::vector<RolloutStart>& states, const DefenderPolicy& policy, std::uint64_t seed, int iteration, bool trace) const
{
  struct Task
  {
    int state;
    DefenderAction::Action action;
    int simulation;
  };
  std::vector<Task> tasks;
  for(std::size_t s = 0; s < states.size(); ++s)
    for(const DefenderAction::Action action : actionsToEvaluate(states[s], seed, iteration, static_cast<int>(s)))
      for(int k = 0; k < parameters.simulations; ++k)
        tasks.push_back({static_cast<int>(s), action, k});

  std::vector<float> returns(tasks.size(), 0.f);
  std::vector<RolloutTrace> traces(trace ? tasks.size() : 0);
  MatchSeries::runInParallel(tasks.size(), threads, [&](std::size_t i) {
    const Task& task = tasks[i];
    // Common random numbers: simulation k of every action draws from the same stream.
    SimRandom random(streamSeed(seed, RandomStream::rollouts, {static_cast<std::uint64_t>(iteration), static_cast<std::uint64_t>(task.state), static_cast<std::uint64_t>(task.simulation)}));
    const RolloutStart& start = states[task.state];
    RolloutTrace* course = trace ? &traces[i] : nullptr;
    returns[i] = backend->rollout(start, task.action, policy, random, course);
  });

  std::vector<ActionValues> result(states.size());
  for(ActionValues& values : result)
    values.values.fill(std::numeric_limits<float>::quiet_NaN());
  for(std::size_t i = 0; i < tasks.size(); ++i)
  {
    float& value = result[tasks[i].state].values[tasks[i].action];
    value = (std::isnan(value) ? 0.f : value) + returns[i] / static_cast<float>(parameters.simulations);
    if(trace)
      result[tasks[i].state].traces[tasks[i].action].push_back(std::move(traces[i]));
  }
  for(ActionValues& values : result)
  {
    bool any = false;
    FOREACH_ENUM(DefenderAction::Action, action)
    if(!std::isnan(values.values[action]) && (!any || values.values[action] > values.bestValue))
    {
      any = true;
      values.best = action;
      values.bestValue = values.values[action];
    }
  }
  return result;
}
