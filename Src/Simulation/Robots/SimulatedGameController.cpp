/**
 * @file Simulation/Robots/SimulatedGameController.cpp
 */

#include "SimulatedGameController.h"
#include "Tools/Communication/RoboCupGameControlData.h"
#include <algorithm>

namespace
{
  std::uint8_t teamColor(const std::string& name, int team)
  {
    static const char* const names[] = {"blue", "red", "yellow", "black", "white", "green", "orange", "purple", "brown", "gray"};
    for(std::uint8_t i = 0; i < 10; ++i)
      if(name == names[i])
        return i;
    return team == 0 ? TEAM_RED : TEAM_BLUE;
  }
}

SimulatedGameController::SimulatedGameController(const SimModel& model, int robot) : robot(robot), ownTeamSize(model.teamSize(model.robots[robot].team))
{
  for(auto& team : robotOfPlayer)
    team.fill(-1);
  for(int i = 0; i < static_cast<int>(model.robots.size()); ++i)
  {
    const int number = model.robots[i].number;
    if(number >= 1 && number <= MAX_NUM_PLAYERS)
      robotOfPlayer[model.robots[i].team][number - 1] = i; // a later robot of the same number wins, as it would in the list
  }
  for(int team = 0; team < 2; ++team)
  {
    colors[team] = TEAM_BLUE;
    for(int i = static_cast<int>(model.robots.size()) - 1; i >= 0; --i) // the team's last robot names its colour
      if(model.robots[i].team == team)
      {
        colors[team] = teamColor(model.robots[i].teamColor, team);
        break;
      }
  }
}

void SimulatedGameController::fillTeam(const SimModel& model, const WorldState& state, int team, RoboCup::TeamInfo& teamInfo)
{
  teamInfo.teamNumber = static_cast<std::uint8_t>(teamNumber(model, team));
  teamInfo.score = static_cast<std::uint8_t>(std::clamp(state.game.score[team], 0, 255));
  teamInfo.teamColor = colors[team];
  for(int slot = 0; slot < MAX_NUM_PLAYERS; ++slot)
  {
    RoboCup::RobotInfo& player = teamInfo.players[slot];
    const int i = robotOfPlayer[team][slot];
    if(i < 0 || i >= state.robotCount)
    {
      player = RoboCup::RobotInfo{PENALTY_NONE, 0};
      continue;
    }
    const SimRobotState& robot = state.robots[i];
    player.penalty = robot.penalty;
    player.secsTillUnpenalised = static_cast<std::uint8_t>(robot.penalty == PENALTY_NONE || robot.penaltyEnd <= state.time ? 0 : std::min(255u, (robot.penaltyEnd - state.time + 999) / 1000));
  }
}

void SimulatedGameController::update(const SimModel& model, const WorldState& state, GameInfo& gameInfo, OwnTeamInfo& ownTeamInfo,
  OpponentTeamInfo& opponentTeamInfo, RobotInfo& robotInfo, ExtendedGameInfo& extendedGameInfo, FrameInfo& frameInfo, MotionInfo& motionInfo)
{
  const int team = model.robots[robot].team;
  const SimGameState& game = state.game;
  frameInfo.time = state.time;

  gameInfo.packetNumber = static_cast<std::uint8_t>(state.time / 500);
  gameInfo.playersPerTeam = static_cast<std::uint8_t>(ownTeamSize);
  gameInfo.competitionPhase = COMPETITION_PHASE_ROUNDROBIN;
  gameInfo.competitionType = COMPETITION_TYPE_NORMAL;
  gameInfo.gamePhase = GAME_PHASE_NORMAL;
  gameInfo.state = game.state;
  gameInfo.setPlay = game.setPlay;
  gameInfo.firstHalf = game.firstHalf ? 1 : 0;
  gameInfo.kickingTeam = static_cast<std::uint8_t>(teamNumber(model, game.kickingTeam));
  gameInfo.secsRemaining = static_cast<std::int16_t>((game.timeRemaining + 999) / 1000);
  int secondary = 0;
  if(game.state == STATE_READY)
    secondary = model.referee.readyDuration - static_cast<int>(state.time - game.stateStart);
  else if(game.state == STATE_PLAYING && game.setPlay != SET_PLAY_NONE)
    secondary = model.referee.setPlayDuration - static_cast<int>(state.time - game.setPlayStart);
  else if(game.state == STATE_PLAYING && game.kickOffOpen)
    secondary = model.referee.kickOffDefenderWait - static_cast<int>(state.time - game.stateStart);
  gameInfo.secondaryTime = static_cast<std::int16_t>(std::max(0, secondary) / 1000);
  gameInfo.timeLastPacketReceived = state.time;

  fillTeam(model, state, team, ownTeamInfo);
  fillTeam(model, state, 1 - team, opponentTeamInfo);

  const SimRobotState& self = state.robots[robot];
  robotInfo.number = model.robots[robot].number;
  robotInfo.mode = RobotInfo::active;
  robotInfo.penalty = self.penalty;
  robotInfo.secsTillUnpenalised = ownTeamInfo.players[std::clamp(robotInfo.number - 1, 0, MAX_NUM_PLAYERS - 1)].secsTillUnpenalised;

  switch(self.phase)
  {
    case SimRobotState::walking:
      motionInfo.executedPhase = MotionPhase::walk;
      break;
    case SimRobotState::kicking:
      motionInfo.executedPhase = MotionPhase::walk; // in-walk kicks
      break;
    case SimRobotState::fallen:
      motionInfo.executedPhase = MotionPhase::getUp;
      break;
    case SimRobotState::offField:
      motionInfo.executedPhase = MotionPhase::stand;
      break;
    default:
      motionInfo.executedPhase = MotionPhase::stand;
      break;
  }
  motionInfo.isWalkPhaseInWalkKick = self.phase == SimRobotState::kicking;
  motionInfo.isMotionStable = self.phase != SimRobotState::fallen;
  motionInfo.lastKickTimestamp = self.lastKickTimestamp;
  motionInfo.lastKickType = self.lastKickType;
  updateExtended(state, gameInfo, robotInfo, extendedGameInfo);
}

void SimulatedGameController::updateExtended(const WorldState& state, const GameInfo& gameInfo, const RobotInfo& robotInfo, ExtendedGameInfo& info)
{
  const unsigned now = state.time;
  const bool penalized = robotInfo.penalty != PENALTY_NONE;
  if(penalizedLastFrame && !penalized)
  {
    timeWhenLastPenaltyEnded = now;
    info.returnFromGameControllerPenalty = true;
  }
  else
    info.returnFromGameControllerPenalty = false;
  everPenalized = everPenalized || penalized;
  penalizedLastFrame = penalized;
  // Never penalised: as long ago as possible (B-Human's cards compare against a few seconds).
  info.timeSinceLastPenaltyEnded = penalized ? 0 : everPenalized ? static_cast<int>(now - timeWhenLastPenaltyEnded)
                                                                 : static_cast<int>(now) + 1000000;

  if(gameInfo.state != info.gameStateLastFrame)
  {
    info.gameStateBeforeCurrent = info.gameStateLastFrame;
    if(gameInfo.state == STATE_READY)
      info.timeWhenLastReadyStarted = now;
    else if(gameInfo.state == STATE_SET)
      info.timeWhenLastSetStarted = now;
    else if(gameInfo.state == STATE_PLAYING)
      info.timeWhenLastPlayingStarted = now;
  }
  info.timeSinceReadyStarted = gameInfo.state == STATE_READY ? static_cast<int>(now - info.timeWhenLastReadyStarted) : 0;
  info.timeSinceSetStarted = gameInfo.state == STATE_SET ? static_cast<int>(now - info.timeWhenLastSetStarted) : 0;
  info.timeSincePlayingStarted = gameInfo.state == STATE_PLAYING ? static_cast<int>(now - info.timeWhenLastPlayingStarted) : 0;
  const bool freeKick = gameInfo.setPlay != SET_PLAY_NONE;
  if(freeKick && !freeKickLastFrame)
    info.timeWhenLastFreeKickStarted = now;
  if(!freeKick && freeKickLastFrame)
    info.timeWhenLastFreeKickEnded = now;
  freeKickLastFrame = freeKick;
  info.timeSinceFreeKickStarted = static_cast<int>(now - info.timeWhenLastFreeKickStarted);
  info.timeSinceLastFreeKickEnded = static_cast<int>(now - info.timeWhenLastFreeKickEnded);
  info.gameStateLastFrame = gameInfo.state;
  info.gamePhaseLastFrame = gameInfo.gamePhase;
  info.setPlayLastFrame = gameInfo.setPlay;
  info.penaltyLastFrame = robotInfo.penalty;
  // The first READY of a half begins at the sidelines (after INITIAL); later ones after goals.
  info.walkingInFromSidelines = gameInfo.state == STATE_READY && info.gameStateBeforeCurrent == STATE_INITIAL;
}
