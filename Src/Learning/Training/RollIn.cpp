/**
 * @file Learning/Training/RollIn.cpp
 */

#include "RollIn.h"
#include "LearnerPolicy.h"
#include "RolloutEvaluator.h"
#include "Modules/BehaviorControl/DefenderActionProvider/DefenderActionProvider.h"
#include "Simulation/World/RandomStreams.h"
#include "Simulation/Match/Match.h"
#include "Tools/Communication/RoboCupGameControlData.h"
#include <algorithm>
#include <stdexcept>

namespace
{
  constexpr int learnerTeam = 0;
}

RollIn::RollIn(const SimModel& model, const std::string& configDirectory, const MCSDAParameters& parameters) : model(model), configDirectory(configDirectory), parameters(parameters)
{}

std::unique_ptr<Match> RollIn::prepare(std::uint64_t seed, int iteration) const
{
  return prepareMatch(streamSeed(seed, RandomStream::rollInMatch, {static_cast<std::uint64_t>(iteration)}), iteration % 2);
}

std::unique_ptr<Match> RollIn::prepareMatch(std::uint64_t matchSeed, int kickOffTeam) const
{
  MatchSetup setup;
  setup.configDirectory = configDirectory;
  setup.scenarios = {parameters.learnerScenario, parameters.opponentScenario};
  setup.seed = matchSeed;
  setup.kickOffTeam = kickOffTeam;
  setup.startPlaying = true;
  return std::make_unique<Match>(setup, model);
}

std::vector<RolloutStart> RollIn::play(const DefenderPolicy& policy, std::uint64_t seed, int iteration) const
{
  const std::unique_ptr<Match> match = prepare(seed, iteration);
  return play(policy, seed, iteration, *match);
}

int RollIn::learnerIndex() const
{
  const int learner = model.robotIndex(learnerTeam, model.defenderNumber);
  if(learner < 0)
    throw std::runtime_error("the scene has no player " + std::to_string(model.defenderNumber) + " (the defender) in the first team");
  return learner;
}

std::vector<RolloutStart> RollIn::play(const DefenderPolicy& policy, std::uint64_t seed, int iteration, Match& match, MatchRecorder* recorder) const
{
  installPolicy(match, learnerIndex(), policy);
  SimRandom random(streamSeed(seed, RandomStream::rollInWarmUp, {static_cast<std::uint64_t>(iteration)}));
  const unsigned warmUp = static_cast<unsigned>(random.uniform() * static_cast<float>(std::max(0, parameters.maxWarmUp)));
  return collect(match, warmUp, recorder);
}

std::vector<RolloutStart> RollIn::playFrom(const DefenderPolicy& policy, Match& match, MatchRecorder* recorder) const
{
  installPolicy(match, learnerIndex(), policy);
  return collect(match, match.statistics().playingTime(), recorder);
}

std::vector<RolloutStart> RollIn::collect(Match& match, unsigned warmUpEnd, MatchRecorder* recorder) const
{
  const int learner = learnerIndex();
  const unsigned giveUp = warmUpEnd + static_cast<unsigned>(std::max(0, parameters.maxRollInTime));
  const DefenderAction& decision = match.robot(learner).process().get<DefenderAction>("DefenderAction");
  unsigned lastDecision = decision.timeWhenDecided;

  std::vector<RolloutStart> states;
  while(static_cast<int>(states.size()) < parameters.rollInSteps && match.statistics().playingTime() < giveUp)
  {
    // A back-end that plays the whole match on needs it as it was before the decision's frame.
    std::shared_ptr<const MatchSnapshot> before;
    if(snapshots && match.statistics().playingTime() + static_cast<unsigned>(std::max(0, model.match.stepDuration)) >= warmUpEnd && match.thinksInNextStep() &&
      DefenderActionProvider::isDue(decision, match.state().time, decision.decisionPeriod))
      before = std::make_shared<const MatchSnapshot>(match);
    if(!match.step())
      break;
    if(recorder)
      recorder->record(match);
    if(decision.timeWhenDecided == lastDecision)
      continue;
    lastDecision = decision.timeWhenDecided;
    const WorldState& world = match.state();
    if(match.statistics().playingTime() < warmUpEnd || world.game.state != STATE_PLAYING || world.robots[learner].phase == SimRobotState::offField)
      continue;
    if(snapshots && !before)
      throw std::logic_error("the learner decided at " + std::to_string(world.time) + " ms, when DefenderActionProvider::isDue said it would not");
    states.push_back({world, learner, learnerTeam, decision.features, decision.chosenAction, std::move(before), match.statistics().playingTime()});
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
