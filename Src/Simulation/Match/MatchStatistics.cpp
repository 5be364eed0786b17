/**
 * @file Simulation/Match/MatchStatistics.cpp
 */

#include "MatchStatistics.h"
#include "Tools/Math/Geometry.h"
#include "Tools/Communication/RoboCupGameControlData.h"
#include <cmath>

MatchStatistics::MatchStatistics(const SimModel& model)
{
  for(const SimModel::Robot& robot : model.robots)
  {
    PlayerStatistics player;
    player.team = robot.team;
    player.number = robot.number;
    playerStats.push_back(player);
  }
}

bool MatchStatistics::isShot(const SimModel& model, int team, const Vector2f& from, const Vector2f& velocity)
{
  const float goalX = team == 0 ? model.field.xPosOpponentGroundLine : model.field.xPosOwnGroundLine;
  const float speed = velocity.norm();
  if(speed < 1.f || (goalX - from.x()) * velocity.x() <= 0.f)
    return false;
  const float t = (goalX - from.x()) / velocity.x(); // s at constant speed
  const float distance = speed * t;
  const float rollDistance = speed * speed / (2.f * model.ballDeceleration);
  const float y = from.y() + velocity.y() * t;
  return distance <= rollDistance && std::abs(y) < model.field.yPosLeftGoal + 250.f;
}

void MatchStatistics::addEvents(const SimModel& model, const WorldState& state, const std::vector<SimEvent>& events)
{
  for(const SimEvent& event : events)
  {
    PlayerStatistics* player = event.robot >= 0 ? &playerStats[event.robot] : nullptr;
    switch(event.type)
    {
      case SimEvent::touch:
      case SimEvent::kick:
      {
        const int team = event.team;
        ++teamStats[team].touches;
        ++player->touches;
        if(lastTouchTeam >= 0 && lastTouchTeam != team)
        {
          ++teamStats[team].interceptions;
          ++player->interceptions;
        }
        lastTouchTeam = team;
        shotPending[team] = false; // the defending team touched the ball: a shot at its goal is over
        if(event.type == SimEvent::kick)
        {
          ++player->kicks;
          if(isShot(model, team, state.ball.position, state.ball.velocity))
          {
            ++teamStats[team].shots;
            ++player->shots;
            lastShotAgainst[1 - team] = situation(model, state, 1 - team);
            lastShotAgainst[1 - team].atShot = true;
            shotPending[1 - team] = true;
          }
        }
        break;
      }
      case SimEvent::goal:
      {
        ++teamStats[event.team].goals;
        if(player && player->team == event.team)
          ++player->goals;
        lastTouchTeam = -1;
        const int conceding = 1 - event.team;
        const int defender = model.robotIndex(conceding, model.defenderNumber);
        if(defender >= 0)
          playerStats[defender].diagnosis.concededGoals.push_back(shotPending[conceding] ? lastShotAgainst[conceding] : situation(model, state, conceding));
        shotPending = {false, false};
        break;
      }
      case SimEvent::out:
        lastTouchTeam = -1;
        shotPending = {false, false};
        break;
      case SimEvent::fall:
        ++player->falls;
        break;
      case SimEvent::penalty:
        ++player->penalties;
        break;
      default:
        break;
    }
  }
}

void MatchStatistics::addStep(const SimModel& model, const WorldState& state)
{
  if(state.game.state != STATE_PLAYING)
    return;
  const unsigned step = static_cast<unsigned>(model.match.stepDuration);
  playing += step;
  if(lastTouchTeam >= 0)
    teamStats[lastTouchTeam].possession += step;
  if(playing < nextRewardSample)
    return;
  nextRewardSample = playing + static_cast<unsigned>(model.match.rewardSamplePeriod);
  const float diagonal = model.fieldDiagonal();
  for(int i = 0; i < state.robotCount; ++i)
    if(model.robots[i].number == model.defenderNumber && state.robots[i].phase != SimRobotState::offField)
    {
      const Vector2f& robot = state.robots[i].pose.translation;
      const float distance = (robot - state.ball.position).norm();
      playerStats[i].rewardSum += (diagonal - distance) / diagonal;
      ++playerStats[i].rewardSamples;
      const Vector2f ownGoal = SimModel::teamToWorld(model.robots[i].team) * Vector2f(model.field.xPosOwnGroundLine, 0.f);
      const float toBallGoalSegment = Geometry::getDistanceToEdge(Geometry::Line(state.ball.position, ownGoal - state.ball.position), robot);
      playerStats[i].ballGoalDistanceSum += toBallGoalSegment;
      playerStats[i].goalSideSamples += toBallGoalSegment <= goalSideWidth;
      const Pose2f toTeam = -SimModel::teamToWorld(model.robots[i].team);
      playerStats[i].diagnosis.onField.add(toTeam * robot);
      playerStats[i].diagnosis.fromBall.add(toTeam * robot - toTeam * state.ball.position);
    }
}

ConcededGoalSituation MatchStatistics::situation(const SimModel& model, const WorldState& state, int team) const
{
  ConcededGoalSituation result;
  const Pose2f toTeam = -SimModel::teamToWorld(team);
  result.ball = toTeam * state.ball.position;
  const int defender = model.robotIndex(team, model.defenderNumber), keeper = model.robotIndex(team, 1);
  if(defender >= 0)
    result.defender = toTeam * state.robots[defender].pose.translation;
  if(keeper >= 0)
    result.keeper = toTeam * state.robots[keeper].pose.translation;
  const Vector2f ownGoal(model.field.xPosOwnGroundLine, 0.f);
  result.defenderToSegment = Geometry::getDistanceToEdge(Geometry::Line(result.ball, ownGoal - result.ball), result.defender);
  return result;
}
