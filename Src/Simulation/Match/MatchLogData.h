/**
 * @file Simulation/Match/MatchLogData.h
 *
 * The content of a match log (see Docs/MatchLog.md for the file format): a header naming the
 * match, one frame per behaviour frame with the game, the ball and every robot, the events, and
 * records of other types (additions) that the log carries without interpreting them.
 * Positions are world coordinates (the first team defends negative x), mm, mm/s, rad, ms.
 */

#pragma once

#include "MatchLogFormat.h"
#include <cstdint>
#include <string>
#include <vector>

struct MatchLogRobot
{
  std::string name; /**< The scene's body, e.g. "robot21". */
  std::uint8_t team = 0; /**< 0 or 1 */
  std::uint8_t number = 0; /**< Player number */
  std::string teamColor;
  std::string scenario; /**< The scenario its behaviour ran with. */
};

struct MatchLogHeader
{
  std::uint64_t seed = 0;
  std::string scene; /**< The scene file, relative to the project root (MatchLogPaths) or absolute. */
  std::string configDirectory; /**< The configuration folder, as scene. */
  std::uint32_t sceneCrc = 0; /**< The CRC-32 of the scene file's bytes; 0: unknown (version 1). */
  std::uint32_t version = MatchLogFormat::version; /**< The format version of the file read (MatchLogFormat::version); not a field of the header record. */
  std::uint32_t stepDuration = 10; /**< ms */
  std::uint32_t behaviorRate = 30; /**< frames per second */
  std::uint32_t halfDuration = 600000; /**< ms */
  std::uint16_t teamNumbers[2] = {1, 2};
  std::vector<MatchLogRobot> robots;
  std::string created; /**< Free text, e.g. the command line. */
};

struct MatchLogRobotFrame
{
  float x = 0.f, y = 0.f, rotation = 0.f; /**< True pose. */
  std::uint8_t phase = 0; /**< SimRobotState::Phase */
  std::uint8_t penalty = 0; /**< PENALTY_* */
  std::uint8_t motion = 0; /**< MotionRequest::Motion requested */
  std::uint8_t activity = 0; /**< BehaviorStatus::Activity */
  std::int8_t action = -1; /**< DefenderAction::Action of an MCSDA defender, -1 none */
  float headPan = 0.f;
  std::string skill; /**< The deepest node of the activation graph (the skill or card being executed). */
};

struct MatchLogFrame
{
  std::uint32_t time = 0; /**< ms since the start */
  std::uint8_t state = 0; /**< STATE_* */
  std::uint8_t setPlay = 0; /**< SET_PLAY_* */
  std::uint8_t kickingTeam = 0; /**< team index */
  std::uint8_t firstHalf = 1;
  std::uint8_t score[2] = {0, 0};
  std::int32_t timeRemaining = 0; /**< ms of the half */
  float ballX = 0.f, ballY = 0.f, ballVx = 0.f, ballVy = 0.f;
  std::vector<MatchLogRobotFrame> robots; /**< As MatchLogHeader::robots */
};

struct MatchLogEvent
{
  std::uint32_t time = 0;
  std::uint8_t type = 0; /**< SimEvent::Type */
  std::int8_t robot = -1;
  std::int8_t team = -1;
  std::int32_t detail = 0;
  float x = 0.f, y = 0.f;
};

/**
 * A record of a type the log does not interpret itself, an addition (MatchLogFormat::isAddition),
 * e.g. MCSDA's search records (Learning/SearchLog/SearchLog.h).
 */
struct MatchLogRecord
{
  std::uint8_t type = 0;
  std::uint64_t number = 0; /**< Its place in the file; the header record is 1 */
  std::uint64_t offset = 0; /**< The byte of the file where it starts (in a compressed block: where the block starts) */
  bool inBlock = false; /**< Whether it was read from a compressed block (format version 3) */
  std::uint64_t blockOffset = 0; /**< In a block: the byte of the block's content where it starts */
  std::string payload;
};

/** The summary the end record of a log holds. */
struct MatchLogEnd
{
  std::uint32_t frames = 0; /**< Number of frame records */
  std::uint32_t events = 0; /**< Number of event records */
  std::uint32_t time = 0; /**< ms since the start when the match ended */
  std::uint8_t score[2] = {0, 0}; /**< The final score */
};
