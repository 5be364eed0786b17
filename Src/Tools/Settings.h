/**
 * @file Tools/Settings.h
 *
 * The settings of one robot (Config/settings.cfg plus the robot's head and body names). In the
 * simulator every robot has its own instance; Global::getSettings() returns the current one.
 */

#pragma once

#include "Tools/Streams/AutoStreamable.h"
#include <string>

STREAMABLE(Settings,
{
  /** Team colours; their values match the GameController's TEAM_* constants. */
  ENUM(TeamColor,
  {,
    blue,
    red,
    yellow,
    black,
    white,
    green,
    orange,
    purple,
    brown,
    gray,
  });

  /** Reads Config/settings.cfg from the given configuration folder (ConfigError if malformed). */
  static Settings load(const std::string& configDirectory);

  std::string headName = "Default"; /**< The robot's head name (Config/Robots/<head>/). */
  std::string bodyName = "Default", /**< The robot's body name (Config/Robots/<body>/). */

  (int)(89) teamNumber, /**< The team number in the GameController. */
  (int)(10089) teamPort, /**< The UDP port of the team communication. */
  (TeamColor)(blue) teamColor, /**< The jersey colour. */
  (int)(3) playerNumber, /**< The player number, 1 .. MAX_NUM_PLAYERS. */
  (std::string)("Default") location, /**< The location (Config/Locations/<location>/). */
  (std::string)("Default") scenario, /**< The scenario (Config/Scenarios/<scenario>/). */
  (int)(89) magicNumber, /**< The team communication's magic number. */
});
