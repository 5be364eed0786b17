/**
 * @file TeamInfo.h
 *
 * This file declares the representations of the own and the opponent team as sent by the
 * GameController. They extend the GameController's team structure so that it can be streamed.
 */

#pragma once

#include "Tools/Communication/RoboCupGameControlData.h"
#include "Tools/Streams/AutoStreamable.h"

/**
 * @struct TeamInfo
 * A team: number, colour, score and the state of its players.
 */
struct TeamInfo : public RoboCup::TeamInfo, public Streamable
{
private:
  using RoboCup::TeamInfo::penaltyShot; // not streamed
  using RoboCup::TeamInfo::singleShots; // not streamed

public:
  /** All attributes are 0. */
  TeamInfo();

  /**
   * The number of the player that a robot substitutes.
   * @param number The number of the robot.
   * @return The number of the first player (1 .. 5) marked as substitute if number is at least 6,
   *         the robot's own number otherwise or if nobody is marked.
   */
  int getSubstitutedPlayerNumber(int number) const;

  void serialize(In* in, Out* out) override;
};

/** The own team; its colour is initialised from the settings. */
STREAMABLE_WITH_BASE(OwnTeamInfo, TeamInfo,
{
  OwnTeamInfo(),
});

/** The opponent team; its colour is initialised to differ from the own one. */
STREAMABLE_WITH_BASE(OpponentTeamInfo, TeamInfo,
{
  OpponentTeamInfo(),
});
