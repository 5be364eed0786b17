/**
 * @file Simulation/World/SimReferee.cpp
 */

#include "SimReferee.h"
#include "Tools/Communication/RoboCupGameControlData.h"
#include "Tools/Math/BHMath.h"
#include <algorithm>
#include <cmath>

namespace
{
  void setState(WorldState& state, std::uint8_t gameState, std::vector<SimEvent>* events)
  {
    state.game.state = gameState;
    state.game.stateStart = state.time;
    if(events)
      events->push_back({SimEvent::gameState, state.time, -1, -1, gameState, state.ball.position});
  }

  void resetBall(WorldState& state)
  {
    state.ball.position = Vector2f::Zero();
    state.ball.velocity = Vector2f::Zero();
    state.ball.lastTouch = -1;
  }

  /** Pushes the robots of a team that are closer than distance to a point out to that distance. */
  void keepAway(const SimModel& model, WorldState& state, int team, const Vector2f& point, float distance)
  {
    for(int i = 0; i < state.robotCount; ++i)
    {
      SimRobotState& robot = state.robots[i];
      if(model.robots[i].team != team || robot.phase == SimRobotState::offField)
        continue;
      const Vector2f offset = robot.pose.translation - point;
      const float d = offset.norm();
      if(d >= distance)
        continue;
      const Vector2f direction = d > 1.f ? Vector2f(offset / d) : Vector2f(team == 0 ? -1.f : 1.f, 0.f);
      robot.pose.translation = point + direction * distance;
    }
  }

  /** The point on the own half's sideline where a robot comes back from a penalty: the side farther from the ball. */
  Pose2f returnPose(const SimModel& model, const WorldState& state, int team)
  {
    const float sideSign = state.ball.position.y() > 0.f ? -1.f : 1.f;
    const float x = (team == 0 ? 1.f : -1.f) * model.field.xPosOwnPenaltyMark;
    return Pose2f(-sideSign * pi_2, x, sideSign * model.field.yPosLeftSideline);
  }

  void penalize(const SimModel& model, WorldState& state, int index, std::uint8_t penalty, std::vector<SimEvent>* events)
  {
    SimRobotState& robot = state.robots[index];
    robot.penalty = penalty;
    robot.phase = SimRobotState::offField;
    robot.penaltyEnd = state.time + static_cast<unsigned>(model.referee.penaltyDuration);
    robot.timeWhenPenalized = state.time;
    robot.speed = Pose2f();
    robot.kickContact = 0;
    // Parked beside the field on the carpet, where nothing collides with it.
    const float side = robot.pose.translation.y() >= 0.f ? 1.f : -1.f;
    robot.pose.translation.y() = side * (model.field.yPosLeftFieldBorder - model.robot.radius);
    if(events)
      events->push_back({SimEvent::penalty, state.time, index, model.robots[index].team, penalty, state.ball.position});
  }
}

void SimReferee::start(const SimModel& model, WorldState& state, int kickOffTeam)
{
  state.robotCount = static_cast<int>(model.robots.size());
  for(int i = 0; i < state.robotCount; ++i)
  {
    state.robots[i] = SimRobotState();
    state.robots[i].pose = model.robots[i].startPose;
  }
  resetBall(state);
  state.game = SimGameState();
  state.game.state = STATE_INITIAL;
  state.game.stateStart = state.time;
  state.game.kickingTeam = kickOffTeam;
  state.game.firstKickOffTeam = kickOffTeam;
  state.game.timeRemaining = model.referee.halfDuration;
}

void SimReferee::startPlaying(const SimModel& model, WorldState& state)
{
  for(int i = 0; i < state.robotCount; ++i)
  {
    state.robots[i] = SimRobotState();
    state.robots[i].pose = placement(model, model.robots[i].team, model.robots[i].number);
  }
  resetBall(state);
  state.game.state = STATE_PLAYING;
  state.game.stateStart = state.time;
  state.game.kickOffOpen = true;
}

int SimReferee::scoringTeam(const SimModel& model, const Vector2f& ball)
{
  const FieldDimensions& f = model.field;
  const float goalLine = f.xPosOpponentGroundLine + f.fieldLinesWidth / 2.f + model.ballRadius;
  if(std::abs(ball.x()) <= goalLine || std::abs(ball.y()) >= f.yPosLeftGoal)
    return -1;
  return ball.x() > 0.f ? 0 : 1;
}

bool SimReferee::isOut(const SimModel& model, const Vector2f& ball)
{
  const FieldDimensions& f = model.field;
  const float margin = f.fieldLinesWidth / 2.f + model.ballRadius;
  return std::abs(ball.x()) > f.xPosOpponentGroundLine + margin || std::abs(ball.y()) > f.yPosLeftSideline + margin;
}

Vector2f SimReferee::restartPosition(const SimModel& model, const Vector2f& ball, int lastTouchTeam, int& setPlay, int& kickingTeam)
{
  const FieldDimensions& f = model.field;
  const float margin = f.fieldLinesWidth / 2.f + model.ballRadius;
  const float ySign = ball.y() >= 0.f ? 1.f : -1.f;
  if(std::abs(ball.x()) > f.xPosOpponentGroundLine + margin)
  {
    const float xSign = ball.x() > 0.f ? 1.f : -1.f;
    const int defendingTeam = xSign > 0.f ? 1 : 0; // team 1 defends positive x
    if(lastTouchTeam == defendingTeam)
    {
      setPlay = SET_PLAY_CORNER_KICK;
      kickingTeam = 1 - defendingTeam;
      return Vector2f(xSign * f.xPosOpponentGroundLine, ySign * f.yPosLeftSideline);
    }
    setPlay = SET_PLAY_GOAL_KICK;
    kickingTeam = defendingTeam;
    return Vector2f(xSign * f.xPosOpponentGoalArea, ySign * f.yPosLeftGoalArea);
  }
  setPlay = SET_PLAY_KICK_IN;
  kickingTeam = lastTouchTeam < 0 ? (ball.x() > 0.f ? 1 : 0) : 1 - lastTouchTeam;
  return Vector2f(std::clamp(ball.x(), -f.xPosOpponentGroundLine, f.xPosOpponentGroundLine), ySign * f.yPosLeftSideline);
}

bool SimReferee::isLegalKickOffPosition(const SimModel& model, int team, bool kickingTeam, const Vector2f& position)
{
  const Vector2f own = SimModel::teamToWorld(team).inverse() * position;
  if(own.x() > 0.f)
    return false;
  const FieldDimensions& f = model.field;
  if(std::abs(own.x()) > f.xPosOpponentGroundLine || std::abs(own.y()) > f.yPosLeftSideline)
    return false;
  return kickingTeam || own.norm() >= f.centerCircleRadius + model.robot.radius;
}

Pose2f SimReferee::placement(const SimModel& model, int team, int number)
{
  const std::vector<Vector2f>& table = model.referee.placements;
  Vector2f own = table.empty() ? Vector2f(-1000.f * static_cast<float>(number), 0.f) : table[std::clamp(number - 1, 0, static_cast<int>(table.size()) - 1)];
  return SimModel::teamToWorld(team) * Pose2f(own);
}

void SimReferee::step(const SimModel& model, WorldState& state, std::vector<SimEvent>* events)
{
  SimGameState& game = state.game;
  const unsigned inState = state.time - game.stateStart;
  const SimRefereeParameters& rules = model.referee;

  // Penalties end.
  for(int i = 0; i < state.robotCount; ++i)
  {
    SimRobotState& robot = state.robots[i];
    if(robot.penalty != PENALTY_NONE && state.time >= robot.penaltyEnd)
    {
      robot.penalty = PENALTY_NONE;
      robot.phase = SimRobotState::standing;
      robot.pose = returnPose(model, state, model.robots[i].team);
      if(events)
        events->push_back({SimEvent::unpenalized, state.time, i, model.robots[i].team, 0, state.ball.position});
    }
  }

  switch(game.state)
  {
    case STATE_INITIAL:
      if(inState >= static_cast<unsigned>(rules.initialDuration))
      {
        resetBall(state);
        setState(state, STATE_READY, events);
      }
      return;
    case STATE_READY:
      resetBall(state);
      if(inState >= static_cast<unsigned>(rules.readyDuration))
      {
        setState(state, STATE_SET, events);
        for(int i = 0; i < state.robotCount; ++i)
        {
          SimRobotState& robot = state.robots[i];
          const int team = model.robots[i].team;
          if(robot.phase == SimRobotState::offField || isLegalKickOffPosition(model, team, team == game.kickingTeam, robot.pose.translation))
            continue;
          robot.pose = placement(model, team, model.robots[i].number);
          robot.speed = Pose2f();
          if(events)
            events->push_back({SimEvent::placement, state.time, i, team, 0, state.ball.position});
        }
      }
      break;
    case STATE_SET:
      resetBall(state);
      if(inState >= static_cast<unsigned>(rules.setDuration))
      {
        setState(state, STATE_PLAYING, events);
        game.kickOffOpen = true;
      }
      return;
    case STATE_PLAYING:
    {
      game.timeRemaining -= model.match.stepDuration;
      if(game.kickOffOpen)
      {
        if(state.ball.lastTouch >= 0 || inState >= static_cast<unsigned>(rules.kickOffDefenderWait))
          game.kickOffOpen = false;
        else
          keepAway(model, state, 1 - game.kickingTeam, Vector2f::Zero(), model.field.centerCircleRadius + model.robot.radius);
      }
      if(game.setPlay != SET_PLAY_NONE)
      {
        const bool touchedByKickers = state.ball.lastTouch >= 0 && model.robots[state.ball.lastTouch].team == game.kickingTeam && state.ball.lastTouchTime > game.setPlayStart;
        if(touchedByKickers || state.time >= game.setPlayStart + static_cast<unsigned>(rules.setPlayDuration))
          game.setPlay = SET_PLAY_NONE;
        else
          keepAway(model, state, 1 - game.kickingTeam, state.ball.position, rules.setPlayDistance);
      }
      const int scorer = scoringTeam(model, state.ball.position);
      if(scorer >= 0)
      {
        ++game.score[scorer];
        if(events)
          events->push_back({SimEvent::goal, state.time, state.ball.lastTouch, scorer, game.score[scorer], state.ball.position});
        game.kickingTeam = 1 - scorer;
        game.setPlay = SET_PLAY_NONE;
        game.kickOffOpen = false;
        resetBall(state);
        setState(state, STATE_READY, events);
      }
      else if(isOut(model, state.ball.position))
      {
        const int lastTeam = state.ball.lastTouch >= 0 ? model.robots[state.ball.lastTouch].team : -1;
        int setPlay = SET_PLAY_NONE, kickingTeam = 0;
        const Vector2f where = restartPosition(model, state.ball.position, lastTeam, setPlay, kickingTeam);
        if(events)
          events->push_back({SimEvent::out, state.time, state.ball.lastTouch, kickingTeam, setPlay, state.ball.position});
        state.ball.position = where;
        state.ball.velocity = Vector2f::Zero();
        game.setPlay = static_cast<std::uint8_t>(setPlay);
        game.kickingTeam = kickingTeam;
        game.setPlayStart = state.time;
        game.kickOffOpen = false;
      }
      if(game.timeRemaining <= 0)
      {
        game.timeRemaining = 0;
        game.setPlay = SET_PLAY_NONE;
        setState(state, STATE_FINISHED, events);
      }
      break;
    }
    case STATE_FINISHED:
      if(game.firstHalf)
      {
        game.firstHalf = false;
        game.timeRemaining = rules.halfDuration;
        game.kickingTeam = 1 - game.firstKickOffTeam;
        resetBall(state);
        setState(state, STATE_INITIAL, events);
      }
      else
        game.over = true;
      return;
    default:
      return;
  }

  // Leaving the field (READY and PLAYING).
  const float maxX = model.field.xPosOpponentGroundLine + rules.leavingFieldMargin;
  const float maxY = model.field.yPosLeftSideline + rules.leavingFieldMargin;
  for(int i = 0; i < state.robotCount; ++i)
  {
    const SimRobotState& robot = state.robots[i];
    if(robot.phase != SimRobotState::offField && (std::abs(robot.pose.translation.x()) > maxX || std::abs(robot.pose.translation.y()) > maxY))
      penalize(model, state, i, PENALTY_SPL_LEAVING_THE_FIELD, events);
  }
}
