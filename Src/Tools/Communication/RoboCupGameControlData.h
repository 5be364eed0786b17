/**
 * @file Tools/Communication/RoboCupGameControlData.h
 *
 * The data structures and constants of the GameController (version of 2021, packet version 13)
 * in the namespace RoboCup. The constants are macros, as in the GameController's own header,
 * so they are global. A team colour attribute is called teamColor here, the name B-Human's
 * wrapper gives it. The arrays of players and teams are std::arrays (same layout as the C arrays
 * of the original).
 */

#pragma once

#include <array>
#include <cstdint>

#define GAMECONTROLLER_DATA_PORT 3838
#define GAMECONTROLLER_RETURN_PORT 3939

#define GAMECONTROLLER_STRUCT_HEADER "RGme"
#define GAMECONTROLLER_STRUCT_VERSION 13

#define MAX_NUM_PLAYERS 6

// Team colours (SPL)
#define TEAM_BLUE 0
#define TEAM_RED 1
#define TEAM_YELLOW 2
#define TEAM_BLACK 3
#define TEAM_WHITE 4
#define TEAM_GREEN 5
#define TEAM_ORANGE 6
#define TEAM_PURPLE 7
#define TEAM_BROWN 8
#define TEAM_GRAY 9

#define COMPETITION_PHASE_ROUNDROBIN 0
#define COMPETITION_PHASE_PLAYOFF 1

#define COMPETITION_TYPE_NORMAL 0
#define COMPETITION_TYPE_1VS1_CHALLENGE 1
#define COMPETITION_TYPE_PASSING_CHALLENGE 2

#define GAME_PHASE_NORMAL 0
#define GAME_PHASE_PENALTYSHOOT 1
#define GAME_PHASE_OVERTIME 2
#define GAME_PHASE_TIMEOUT 3

#define STATE_INITIAL 0
#define STATE_READY 1
#define STATE_SET 2
#define STATE_PLAYING 3
#define STATE_FINISHED 4

#define SET_PLAY_NONE 0
#define SET_PLAY_GOAL_KICK 1
#define SET_PLAY_PUSHING_FREE_KICK 2
#define SET_PLAY_CORNER_KICK 3
#define SET_PLAY_KICK_IN 4
#define SET_PLAY_PENALTY_KICK 5

#define PENALTY_NONE 0
// SPL penalties
#define PENALTY_SPL_ILLEGAL_BALL_CONTACT 1
#define PENALTY_SPL_PLAYER_PUSHING 2
#define PENALTY_SPL_ILLEGAL_MOTION_IN_SET 3
#define PENALTY_SPL_INACTIVE_PLAYER 4
#define PENALTY_SPL_ILLEGAL_POSITION 5
#define PENALTY_SPL_LEAVING_THE_FIELD 6
#define PENALTY_SPL_REQUEST_FOR_PICKUP 7
#define PENALTY_SPL_LOCAL_GAME_STUCK 8
#define PENALTY_SPL_ILLEGAL_POSITION_IN_SET 9

#define PENALTY_SUBSTITUTE 14
#define PENALTY_MANUAL 15

#define GAMECONTROLLER_RETURN_STRUCT_HEADER "RGrt"
#define GAMECONTROLLER_RETURN_STRUCT_VERSION 3

#define GAMECONTROLLER_RETURN_MSG_ALIVE 0

namespace RoboCup
{
  /** The state of one player as sent by the GameController. */
  struct RobotInfo
  {
    uint8_t penalty; /**< The penalty (PENALTY_NONE, PENALTY_SPL_...). */
    uint8_t secsTillUnpenalised; /**< Estimated seconds until the penalty ends. */
  };

  /** The state of one team as sent by the GameController. */
  struct TeamInfo
  {
    uint8_t teamNumber; /**< The unique team number. */
    uint8_t teamColor; /**< The jersey colour (TEAM_BLUE, TEAM_RED, ...). */
    uint8_t score; /**< The number of goals scored. */
    uint8_t penaltyShot; /**< The penalty shot counter. */
    uint16_t singleShots; /**< One bit per penalty shot: whether it was successful. */
    std::array<RobotInfo, MAX_NUM_PLAYERS> players; /**< The players, indexed by player number - 1. */
  };

  /** The packet the GameController broadcasts. */
  struct RoboCupGameControlData
  {
    char header[4]; /**< GAMECONTROLLER_STRUCT_HEADER. */
    uint8_t version; /**< GAMECONTROLLER_STRUCT_VERSION. */
    uint8_t packetNumber; /**< Incremented with every packet (wraps around). */
    uint8_t playersPerTeam; /**< The number of players in a team. */
    uint8_t competitionPhase; /**< COMPETITION_PHASE_ROUNDROBIN or COMPETITION_PHASE_PLAYOFF. */
    uint8_t competitionType; /**< COMPETITION_TYPE_NORMAL, ... */
    uint8_t gamePhase; /**< GAME_PHASE_NORMAL, GAME_PHASE_PENALTYSHOOT, ... */
    uint8_t state; /**< STATE_INITIAL, STATE_READY, ... */
    uint8_t setPlay; /**< SET_PLAY_NONE, SET_PLAY_GOAL_KICK, ... */
    uint8_t firstHalf; /**< 1 in the first half, 0 otherwise. */
    uint8_t kickingTeam; /**< The team number of the team that has the next kick-off or free kick. */
    int16_t secsRemaining; /**< Estimated seconds remaining in the half. */
    int16_t secondaryTime; /**< Seconds of the secondary clock (remaining ready time, free kick, ...). */
    std::array<TeamInfo, 2> teams; /**< Both teams. */
  };

  /** The packet a robot sends back to the GameController. */
  struct RoboCupGameControlReturnData
  {
    char header[4]; /**< GAMECONTROLLER_RETURN_STRUCT_HEADER. */
    uint8_t version = GAMECONTROLLER_RETURN_STRUCT_VERSION; /**< GAMECONTROLLER_RETURN_STRUCT_VERSION. */
    uint8_t team = 0; /**< The team number. */
    uint8_t player = 0; /**< The player number (starting at 1). */
    uint8_t message = GAMECONTROLLER_RETURN_MSG_ALIVE; /**< Always GAMECONTROLLER_RETURN_MSG_ALIVE. */

    RoboCupGameControlReturnData()
    {
      const char* init = GAMECONTROLLER_RETURN_STRUCT_HEADER;
      for(unsigned i = 0; i < sizeof(header); ++i)
        header[i] = init[i];
    }
  };
}
