/**
 * @file Learning/Training/Rollouts/FullMatch/FullMatchRollout.cpp
 */

#include "FullMatchRollout.h"
#include "Learning/Training/DefenderReward.h"
#include "Learning/Training/LearnerPolicy.h"
#include <stdexcept>

void checkRules(ParameterRules&, const FullMatchParameters&) {} // only a bool: no ranges

MCSDA_ROLLOUT_BACKEND(FullMatchRollout, FullMatchParameters, "fullMatch", "the whole match played on from a snapshot before the decision; every robot keeps thinking");

FullMatchRollout::FullMatchRollout(const RolloutSettings& settings, const FullMatchParameters& parameters) : settings(settings), parameters(parameters) {}

float FullMatchRollout::rollout(const RolloutStart& start, DefenderAction::Action first, const DefenderPolicy& policy, SimRandom& random, RolloutTrace* trace) const
{
  if(!start.match)
    throw std::invalid_argument("the rollout back-end fullMatch needs a snapshot of the match before the decision (mcsda train's roll-in and match or evaluate --search take one; this state has none)");
  const std::unique_ptr<Match> match = start.match->start();
  if(parameters.reseed)
    match->reseed(random);
  RobotProcess& learner = match->robot(start.learner).process();
  DefenderPolicy& installed = learner.get<DefenderPolicy>("DefenderPolicy");
  const DefenderAction& decision = learner.get<DefenderAction>("DefenderAction");
  const WorldState& world = match->state();
  const float diagonal = match->model().fieldDiagonal();
  const Pose2f worldToOwn = SimModel::teamToWorld(start.team).inverse();
  const Vector2f ownGoal(match->model().field.xPosOwnGroundLine, 0.f);

  // The decision's frame, with a policy that chooses the evaluated action.
  installed = singleActionPolicy(first, "the evaluated action");
  const unsigned before = decision.timeWhenDecided;
  while(decision.timeWhenDecided == before && match->step())
    continue;
  installed = policy;
  if(trace)
    trace->add(world.robots[start.learner].pose.translation, world.ball.position);

  const unsigned decided = world.time;
  float value = 0.f;
  for(int h = 0; h < settings.horizon; ++h)
  {
    const unsigned stepEnd = decided + static_cast<unsigned>((h + 1) * settings.decisionPeriod);
    while(world.time < stepEnd && match->step())
      continue;
    value += defenderReward(settings.reward, worldToOwn * world.robots[start.learner].pose.translation, worldToOwn * world.ball.position, ownGoal, diagonal);
    if(trace)
      trace->add(world.robots[start.learner].pose.translation, world.ball.position);
  }
  if(trace)
    trace->value = value;
  return value;
}
