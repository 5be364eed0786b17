/**
 * @file Learning/Demonstrations/DemonstrationCollector.cpp
 */

#include "DemonstrationCollector.h"
#include "Learning/Training/MCSDAParametersFile.h"
#include "Modules/BehaviorControl/OpponentDefenderObserver/OpponentDefenderObserver.h"
#include "Tools/Communication/RoboCupGameControlData.h"
#include "Tools/Global.h"
#include <algorithm>
#include <cmath>
#include <limits>

int RecognitionScore::total() const
{
  int sum = 0;
  for(const auto& row : confusion)
    for(const int count : row)
      sum += count;
  return sum;
}

int RecognitionScore::correct() const
{
  int sum = 0;
  for(std::size_t i = 0; i < confusion.size(); ++i)
    sum += confusion[i][i];
  return sum;
}

void RecognitionScore::add(const RecognitionScore& other)
{
  for(std::size_t i = 0; i < confusion.size(); ++i)
    for(std::size_t j = 0; j < confusion.size(); ++j)
      confusion[i][j] += other.confusion[i][j];
  misidentified += other.misidentified;
  for(std::size_t i = 0; i < misidentifiedAs.size(); ++i)
    misidentifiedAs[i] += other.misidentifiedAs[i];
  periodsPlaying += other.periodsPlaying;
  periodsInRange += other.periodsInRange;
}

DemonstrationCollector::DemonstrationCollector(Match& match, int learnerTeam) : learnerTeam(learnerTeam)
{
  const SimModel& model = match.model();
  for(std::size_t i = 0; i < model.robots.size(); ++i)
    if(model.robots[i].team == learnerTeam)
      observers.push_back(&match.robot(static_cast<int>(i)).process().get<DefenderDemonstrations>("DefenderDemonstrations"));
  counts.assign(observers.size(), 0);
  expert = model.robotIndex(1 - learnerTeam, model.defenderNumber);
  // The recogniser's own parameters, as the learner team's robots read them.
  Settings settings;
  settings.scenario = match.setup().scenarios[learnerTeam];
  Global::Scope scope(settings, match.setup().configDirectory);
  OpponentDefenderObserverModule::Parameters parameters;
  loadModuleParameters(parameters, "OpponentDefenderObserver", nullptr);
  standSpeed = parameters.standSpeed;
  actionMapping = OpponentDefenderObserver::usableActionMapping(parameters.actionMapping);
  // Demonstrations are cut into the defender's decision periods (DefenderAction::decisionPeriod).
  decisionPeriod = readDecisionPeriod();
  obstacleRange = model.perception.oracle ? std::numeric_limits<float>::max() : model.perception.obstacleMaxDistance;
}

Vector2f DemonstrationCollector::truthVelocity(const std::vector<unsigned>& times, const std::vector<Vector2f>& worldPositions, int expertTeam)
{
  return OpponentDefenderObserver::fitVelocity(times, worldPositions).rotated(-SimModel::teamToWorld(expertTeam).rotation);
}

DefenderAction::Action DemonstrationCollector::truth(const std::vector<unsigned>& times, const std::vector<Vector2f>& worldPositions, int expertTeam, float standSpeed,
  const std::vector<DefenderAction::Action>& actionMapping)
{
  const DefenderAction::Action observed = OpponentDefenderObserver::classify(truthVelocity(times, worldPositions, expertTeam), standSpeed);
  return static_cast<std::size_t>(observed) < actionMapping.size() ? actionMapping[observed] : observed;
}

void DemonstrationCollector::afterStep(const Match& match)
{
  if(expert < 0 || !match.thoughtInLastStep())
    return;
  const WorldState& state = match.state();
  expertTrack.emplace_back(state.time, state.robots[expert].pose.translation);
  robotTrack.emplace_back(static_cast<std::size_t>(state.robotCount), Vector2f::Constant(std::numeric_limits<float>::quiet_NaN()));
  for(int i = 0; i < state.robotCount; ++i)
    if(state.robots[i].phase != SimRobotState::offField)
      robotTrack.back()[i] = state.robots[i].pose.translation;
  const SimModel& model = match.model();
  // Coverage: the periods of play in which some learner robot had the expert within obstacle range.
  if(state.game.state == STATE_PLAYING)
  {
    const int period = static_cast<int>(state.time / static_cast<unsigned>(decisionPeriod));
    if(period != currentPeriod)
    {
      currentPeriod = period;
      currentInRange = false;
      ++recognition.periodsPlaying;
    }
    const SimRobotState& expertState = state.robots[expert];
    if(!currentInRange && expertState.phase != SimRobotState::offField)
      for(int i = 0; i < state.robotCount; ++i)
        if(model.robots[i].team == learnerTeam && state.robots[i].phase != SimRobotState::offField &&
          (state.robots[i].pose.translation - expertState.pose.translation).norm() <= obstacleRange)
        {
          currentInRange = true;
          ++recognition.periodsInRange;
          break;
        }
  }
  // The demonstrations completed in this frame. Several robots apply the identification rule to
  // what each of them sees; the team's answer is the candidate nearest to the expert's own goal
  // (in the expert's frame, where the demonstrations are expressed), as the rule itself prefers.
  const Vector2f expertGoal(model.field.xPosOwnGroundLine, 0.f);
  const DefenderDemonstration* best = nullptr;
  for(std::size_t i = 0; i < observers.size(); ++i)
  {
    const DefenderDemonstrations& demonstrations = *observers[i];
    if(demonstrations.count == counts[i])
      continue;
    counts[i] = demonstrations.count;
    if(!periodsTaken.count(demonstrations.latest.start) &&
      (!best || (demonstrations.latest.features.robot - expertGoal).norm() < (best->features.robot - expertGoal).norm()))
      best = &demonstrations.latest;
  }
  if(!best)
    return;
  const DefenderDemonstration& demonstration = *best;
  periodsTaken[demonstration.start] = true;

  DefenderSample sample;
  sample.features = demonstration.features;
  sample.action = demonstration.action;
  sample.source = DefenderSample::demonstration;
  collected.push_back(sample);

  // Ground truth over the same period, from the expert's true positions.
  std::vector<unsigned> times;
  std::vector<Vector2f> positions;
  std::size_t startFrame = expertTrack.size();
  for(std::size_t k = 0; k < expertTrack.size(); ++k)
    if(expertTrack[k].first + model.match.stepDuration >= demonstration.start && expertTrack[k].first <= demonstration.end + model.match.stepDuration)
    {
      startFrame = std::min(startFrame, k);
      times.push_back(expertTrack[k].first);
      positions.push_back(expertTrack[k].second);
    }
  const int expertTeam = 1 - learnerTeam;
  const DefenderAction::Action actual = truth(times, positions, expertTeam, standSpeed, actionMapping);
  ++recognition.confusion[actual][demonstration.action];
  if(!positions.empty())
  {
    const Vector2f trueStart = SimModel::teamToWorld(expertTeam).inverse() * positions.front();
    if((trueStart - demonstration.features.robot).norm() > 600.f)
    {
      ++recognition.misidentified;
      // Which robot it followed: the one truly nearest to its start position (scoring only).
      const Vector2f startInWorld = SimModel::teamToWorld(expertTeam) * demonstration.features.robot;
      int nearest = -1;
      float nearestDistance = std::numeric_limits<float>::max();
      const std::vector<Vector2f>& atStart = robotTrack[startFrame];
      for(int i = 0; i < static_cast<int>(atStart.size()); ++i)
      {
        const float distance = (atStart[i] - startInWorld).norm();
        if(std::isfinite(distance) && distance < nearestDistance)
        {
          nearestDistance = distance;
          nearest = i;
        }
      }
      if(nearest >= 0)
        ++recognition.misidentifiedAs[model.robots[nearest].team == learnerTeam ? 0 : std::max(1, std::min(5, model.robots[nearest].number))];
    }
  }
  // Keep only what a period can still need.
  while(expertTrack.size() > 200)
  {
    expertTrack.erase(expertTrack.begin());
    robotTrack.erase(robotTrack.begin());
  }
}
