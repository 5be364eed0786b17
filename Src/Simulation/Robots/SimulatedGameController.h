/**
 * @file Simulation/Robots/SimulatedGameController.h
 *
 * What a robot hears from the GameController and its own infrastructure: GameInfo,
 * OwnTeamInfo, OpponentTeamInfo, RobotInfo, ExtendedGameInfo (with the times since the last
 * state changes, kept per robot), FrameInfo and MotionInfo, filled from the WorldState.
 */

#pragma once

#include "Representations/Communication/GameInfo.h"
#include "Representations/Communication/RobotInfo.h"
#include "Representations/Communication/TeamInfo.h"
#include "Representations/Infrastructure/ExtendedGameInfo.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/MotionControl/MotionInfo.h"
#include "Simulation/World/SimModel.h"
#include "Simulation/World/WorldState.h"
#include "Tools/Communication/RoboCupGameControlData.h"
#include <array>

class SimulatedGameController
{
public:
  /** The controller of one robot of the model (each team's colour is looked up by name here, once). */
  SimulatedGameController(const SimModel& model, int robot);

  void update(const SimModel& model, const WorldState& state, GameInfo& gameInfo, OwnTeamInfo& ownTeamInfo, OpponentTeamInfo& opponentTeamInfo,
    RobotInfo& robotInfo, ExtendedGameInfo& extendedGameInfo, FrameInfo& frameInfo, MotionInfo& motionInfo);

  /** The GameController's team number of a team index. */
  static int teamNumber(const SimModel& model, int team) { return team == 0 ? model.match.firstTeamNumber : model.match.secondTeamNumber; }

private:
  /** A team's GameController data (both teams' robots, by player number). */
  void fillTeam(const SimModel& model, const WorldState& state, int team, RoboCup::TeamInfo& teamInfo);

  void updateExtended(const WorldState& state, const GameInfo& gameInfo, const RobotInfo& robotInfo, ExtendedGameInfo& info);

  int robot;
  std::uint8_t colors[2]; /**< Each team's GameController colour (TEAM_BLUE, ...). */
  std::array<std::array<int, MAX_NUM_PLAYERS>, 2> robotOfPlayer; /**< [team][number - 1]: the model's robot index, -1 if none. */
  int ownTeamSize; /**< The robots of this robot's team (GameInfo::playersPerTeam). */
  bool penalizedLastFrame = false;
  bool everPenalized = false;
  unsigned timeWhenLastPenaltyEnded = 0;
  bool freeKickLastFrame = false;
};
