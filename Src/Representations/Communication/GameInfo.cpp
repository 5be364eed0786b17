/**
 * @file GameInfo.cpp
 *
 * This file implements the representation of the game state sent by the GameController.
 */

#include "GameInfo.h"

GameInfo::GameInfo() : RoboCup::RoboCupGameControlData()
{}

std::string GameInfo::getStateAsString() const
{
  switch(state)
  {
    case STATE_INITIAL:
      return "Initial";
    case STATE_READY:
      return setPlay == SET_PLAY_PENALTY_KICK ? "Ready (Penalty Kick)" : "Ready";
    case STATE_SET:
      return setPlay == SET_PLAY_PENALTY_KICK ? "Set (Penalty Kick)" : "Set";
    case STATE_PLAYING:
      switch(setPlay)
      {
        case SET_PLAY_NONE:
          return "Playing";
        case SET_PLAY_GOAL_KICK:
          return "Goal Kick";
        case SET_PLAY_PUSHING_FREE_KICK:
          return "Pushing Free Kick";
        case SET_PLAY_CORNER_KICK:
          return "Corner Kick";
        case SET_PLAY_KICK_IN:
          return "Kick In";
        case SET_PLAY_PENALTY_KICK:
          return "Penalty Kick";
        default:
          return "Unknown";
      }
    case STATE_FINISHED:
      return "Finished";
    default:
      return "Unknown";
  }
}

void GameInfo::serialize(In* in, Out* out)
{
  // The same attributes in the same order as B-Human streams them.
  Streaming::streamIt(in, out, "packetNumber", packetNumber);
  Streaming::streamIt(in, out, "competitionPhase", competitionPhase);
  Streaming::streamIt(in, out, "competitionType", competitionType);
  Streaming::streamIt(in, out, "gamePhase", gamePhase);
  Streaming::streamIt(in, out, "state", state);
  Streaming::streamIt(in, out, "setPlay", setPlay);
  Streaming::streamIt(in, out, "firstHalf", firstHalf);
  Streaming::streamIt(in, out, "kickingTeam", kickingTeam);
  Streaming::streamIt(in, out, "secsRemaining", secsRemaining);
  Streaming::streamIt(in, out, "secondaryTime", secondaryTime);
  Streaming::streamIt(in, out, "timeLastPacketReceived", timeLastPacketReceived);
}
