/**
 * @file Learning/Training/RollIn.cpp
 */

#include "RollIn.h"
#include "LearnerPolicy.h"
#include "RolloutEvaluator.h"
#include "Simulation/Match/Match.h"
#include "Tools/Communication/RoboCupGameControlData.h"
#include <algorithm>
#include <stdexcept>

RollIn::RollIn(const SimModel& model, const std::string& configDirectory, const MCSDAParameters& parameters) : model(model), configDirectory(configDirectory), parameters(parameters)
{}

std::unique_ptr<Match> RollIn::prepare(std::uint64_t seed, int iteration) const
{
  MatchSetup setup;
  setup.configDirectory = configDirectory;
  setup.scenarios = {parameters.learnerScenario, parameters.opponentScenario};
  setup.seed = streamSeed(seed, RandomStream::rollInMatch, {static_cast<std::uint64_t>(iteration)});
  setup.kickOffTeam = iteration % 2;
  setup.startPlaying = true;
  return std::make_unique<Match>(setup, model);
}

std::vector<RolloutStart> RollIn::play(const DefenderPolicy& policy, std::uint64_t seed, int iteration) const
{
  const std::unique_ptr<Match> match = prepare(seed, iteration);
  return play(policy, seed, iteration, *match);
}

std::vector<RolloutStart> RollIn::play(const DefenderPolicy& policy, std::uint64_t seed, int iteration, Match& match, MatchRecorder* recorder) const
{
  constexpr int learnerTeam = 0;
  const int learner = model.robotIndex(learnerTeam, model.match.defenderNumber);
  if(learner < 0)
    throw std::runtime_error("the scene has no player " + std::to_string(model.match.defenderNumber) + " (the defender) in the first team");
  installPolicy(match, learner, policy);

  SimRandom random(streamSeed(seed, RandomStream::rollInWarmUp, {static_cast<std::uint64_t>(iteration)}));
  const unsigned warmUp = static_cast<unsigned>(random.uniform() * static_cast<float>(std::max(0, parameters.maxWarmUp)));
  const unsigned giveUp = warmUp + static_cast<unsigned>(std::max(0, parameters.maxRollInTime));
  const DefenderAction& decision = match.robot(learner).process().get<DefenderAction>("DefenderAction");
  unsigned lastDecision = decision.timeWhenDecided;

  std::vector<RolloutStart> states;
  while(static_cast<int>(states.size()) < parameters.rollInSteps && match.statistics().playingTime() < giveUp && match.step())
  {
    if(recorder)
      recorder->record(match);
    if(decision.timeWhenDecided == lastDecision)
      continue;
    lastDecision = decision.timeWhenDecided;
    const WorldState& world = match.state();
    if(match.statistics().playingTime() < warmUp || world.game.state != STATE_PLAYING || world.robots[learner].phase == SimRobotState::offField)
      continue;
    states.push_back({world, learner, learnerTeam, decision.features, decision.chosenAction});
  }
  // A recording goes on for the horizon of the last decision, so that a replay shows what followed
  // it; the states are taken, so this changes nothing else.
  if(recorder)
  {
    const unsigned end = match.state().time + static_cast<unsigned>(std::max(0, parameters.horizon * parameters.decisionPeriod));
    while(match.state().time < end && match.step())
      recorder->record(match);
  }
  return states;
}
