/**
 * @file GameInfo.h
 *
 * This file declares the representation of the game state sent by the GameController. It
 * extends the GameController's packet structure so that it can be streamed.
 */

#pragma once

#include "Tools/Communication/RoboCupGameControlData.h"
#include "Tools/Streams/AutoStreamable.h"
#include <string>

/**
 * @struct GameInfo
 * The game state. The teams are not accessible here: OwnTeamInfo and OpponentTeamInfo
 * provide them.
 */
struct GameInfo : public RoboCup::RoboCupGameControlData, public Streamable
{
private:
  using RoboCup::RoboCupGameControlData::header; // not streamed
  using RoboCup::RoboCupGameControlData::version; // not streamed
  using RoboCup::RoboCupGameControlData::teams; // see OwnTeamInfo and OpponentTeamInfo

public:
  unsigned timeLastPacketReceived = 0; /**< When the last GameController packet was received (in ms). */

  /** All attributes are 0. */
  GameInfo();

  /**
   * A readable name of the game state, including the set play.
   * @return E.g. "Playing", "Corner Kick", "Ready (Penalty Kick)".
   */
  std::string getStateAsString() const;

  void serialize(In* in, Out* out) override;
};

/** The game state exactly as sent by the GameController. */
STREAMABLE_WITH_BASE(RawGameInfo, GameInfo,
{,
});
