/**
 * @file TeamInfo.cpp
 *
 * This file implements the representations of the teams as sent by the GameController.
 */

#include "TeamInfo.h"
#include "Tools/Global.h"
#include "Tools/Settings.h"

namespace
{
  /** The streamed part of a player's state (the RobotInfo representation has more). */
  STREAMABLE(PlayerInfo,
  {,
    (uint8_t)(PENALTY_NONE) penalty,
    (uint8_t)(0) secsTillUnpenalised,
  });
}

TeamInfo::TeamInfo() : RoboCup::TeamInfo()
{}

int TeamInfo::getSubstitutedPlayerNumber(int number) const
{
  if(number < MAX_NUM_PLAYERS)
    return number;
  for(int i = 0; i < MAX_NUM_PLAYERS - 1; ++i)
    if(players[i].penalty == PENALTY_SUBSTITUTE)
      return i + 1;
  return number;
}

void TeamInfo::serialize(In* in, Out* out)
{
  std::array<PlayerInfo, MAX_NUM_PLAYERS> playerInfos;
  if(out)
    for(std::size_t i = 0; i < playerInfos.size(); ++i)
    {
      playerInfos[i].penalty = players[i].penalty;
      playerInfos[i].secsTillUnpenalised = players[i].secsTillUnpenalised;
    }

  Streaming::streamIt(in, out, "teamNumber", teamNumber);
  Streaming::streamIt(in, out, "teamColor", teamColor);
  Streaming::streamIt(in, out, "score", score);
  Streaming::streamIt(in, out, "players", playerInfos);

  if(in)
    for(std::size_t i = 0; i < playerInfos.size(); ++i)
    {
      players[i].penalty = playerInfos[i].penalty;
      players[i].secsTillUnpenalised = playerInfos[i].secsTillUnpenalised;
    }
}

OwnTeamInfo::OwnTeamInfo()
{
  teamColor = static_cast<uint8_t>(Global::getSettings().teamColor);
}

OpponentTeamInfo::OpponentTeamInfo()
{
  // The colour B-Human assumes for the opponent: red for blue, blue for red, and so on.
  teamColor = static_cast<uint8_t>(1 ^ Global::getSettings().teamColor);
}
