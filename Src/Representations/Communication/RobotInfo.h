/**
 * @file RobotInfo.h
 *
 * This file declares the representation of the robot's own state in the game: its player
 * number, its mode and its penalty as sent by the GameController.
 */

#pragma once

#include "Tools/Communication/RoboCupGameControlData.h"
#include "Tools/Streams/AutoStreamable.h"
#include "Tools/Streams/Enum.h"
#include <string>

/**
 * @struct RobotInfo
 * The robot's own state in the game.
 */
struct RobotInfo : public RoboCup::RobotInfo, public Streamable
{
  ENUM(Mode,
  {,
    unstiff, /**< All joints are without stiffness (a physical robot after booting). */
    active, /**< The robot plays. */
    calibration, /**< The robot calibrates itself. */
  });

  int number; /**< The player number (1 .. MAX_NUM_PLAYERS). */
  Mode mode; /**< The current mode. */

  /** The number is taken from the settings; the robot is active (there is no physical robot). */
  RobotInfo();

  /**
   * A readable name of the penalty.
   * @return E.g. "Player Pushing"; "None" if not penalized.
   */
  std::string getPenaltyAsString() const;

  /**
   * Whether this robot is the goalkeeper.
   * @return Whether its number is 1.
   */
  bool isGoalkeeper() const;

  void serialize(In* in, Out* out) override;
};
