/**
 * @file RobotInfo.cpp
 *
 * This file implements the representation of the robot's own state in the game.
 */

#include "RobotInfo.h"
#include "Tools/Global.h"
#include "Tools/Settings.h"

RobotInfo::RobotInfo() : RoboCup::RobotInfo(),
                         number(Global::getSettings().playerNumber),
                         mode(active)
{}

std::string RobotInfo::getPenaltyAsString() const
{
  switch(penalty)
  {
    case PENALTY_SPL_ILLEGAL_BALL_CONTACT:
      return "Illegal Ball Contact";
    case PENALTY_SPL_PLAYER_PUSHING:
      return "Player Pushing";
    case PENALTY_SPL_ILLEGAL_MOTION_IN_SET:
      return "Illegal Motion in Set";
    case PENALTY_SPL_INACTIVE_PLAYER:
      return "Inactive Player";
    case PENALTY_SPL_ILLEGAL_POSITION:
      return "Illegal Position";
    case PENALTY_SPL_LEAVING_THE_FIELD:
      return "Leaving the Field";
    case PENALTY_SPL_REQUEST_FOR_PICKUP:
      return "Request for Pickup";
    case PENALTY_SPL_LOCAL_GAME_STUCK:
      return "Local Game Stuck";
    case PENALTY_SPL_ILLEGAL_POSITION_IN_SET:
      return "Illegal Position in Set";
    case PENALTY_SUBSTITUTE:
      return "Substitute";
    case PENALTY_MANUAL:
      return "Manual";
    default:
      return "None";
  }
}

bool RobotInfo::isGoalkeeper() const
{
  return number == 1;
}

void RobotInfo::serialize(In* in, Out* out)
{
  Streaming::streamIt(in, out, "number", number);
  Streaming::streamIt(in, out, "mode", mode);
  Streaming::streamIt(in, out, "penalty", penalty);
  Streaming::streamIt(in, out, "secsTillUnpenalised", secsTillUnpenalised);
}
