/**
 * @file Learning/Training/DecisionSearch.cpp
 */

#include "DecisionSearch.h"
#include "SearchRecord.h"
#include "Modules/BehaviorControl/DefenderActionProvider/DefenderActionProvider.h"
#include "Tools/Communication/RoboCupGameControlData.h"

DecisionSearch::DecisionSearch(const Match& match, const MCSDAParameters& parameters, int threads) : parameters(parameters), evaluator(match.model(), this->parameters, threads), seed(streamSeed(match.setup().seed, RandomStream::decisionSearch)), lastDecision(match.model().robots.size(), 0u)
{}

void DecisionSearch::beforeStep(const Match& match)
{
  before.reset();
  if(!evaluator.needsMatchSnapshots() || !match.thinksInNextStep())
    return;
  for(int i = 0; i < match.state().robotCount; ++i)
  {
    const DefenderAction* decision = match.robot(i).defenderAction();
    if(decision && DefenderActionProvider::isDue(*decision, match.state().time, decision->decisionPeriod))
    {
      before = std::make_shared<const MatchSnapshot>(match);
      return;
    }
  }
}

std::vector<MatchLogSearch> DecisionSearch::searchLastStep(Match& match)
{
  std::vector<MatchLogSearch> searches;
  if(!match.thoughtInLastStep())
    return searches;
  const WorldState& world = match.state();
  for(int i = 0; i < world.robotCount; ++i)
  {
    SimulatedRobot& robot = match.robot(i);
    const DefenderAction* decision = robot.defenderAction();
    if(!decision || robot.behaviorStatus().activity != BehaviorStatus::mcsdaDefender || decision->timeWhenDecided == lastDecision[i])
      continue;
    lastDecision[i] = decision->timeWhenDecided;
    if(world.game.state != STATE_PLAYING || world.robots[i].phase == SimRobotState::offField)
      continue;
    const DefenderPolicy& policy = robot.process().get<DefenderPolicy>("DefenderPolicy");
    const std::vector<RolloutStart> state = {{world, i, match.model().robots[i].team, decision->features, decision->chosenAction, before, match.statistics().playingTime()}};
    // The number of decisions before this one stands for the iteration of the evaluator's streams.
    const std::vector<ActionValues> values = evaluator.evaluate(state, policy, seed, searched++, true);
    searches.push_back(searchRecord(state[0], values[0], policy.iteration));
  }
  return searches;
}
