/**
 * @file Learning/SearchLog/SearchRecordPayload.h
 *
 * The search record, MCSDA's addition to the match log (Docs/MatchLog.md, type 5): the payload
 * of a MatchLogSearch, encoded little-endian, and decoded with a check that it is exactly what
 * the format describes.
 */

#pragma once

#include "Simulation/Match/MatchLogSearch.h"
#include <cstddef>
#include <cstdint>
#include <string>

namespace SearchRecordPayload
{
  /** The record type of a search in a match log. */
  constexpr std::uint8_t type = 5;

  /** The most actions a search evaluates (DefenderAction's five) and rollouts and points per rollout it holds. */
  constexpr std::size_t maxActions = 5;
  constexpr std::size_t maxRollouts = 255;
  constexpr std::size_t maxRolloutPoints = 255;

  /**
   * Append the payload of a search of one of robots robots to out. A search the format does not
   * describe (another robot, no actions, actions out of order, a best action not evaluated, ...)
   * throws std::invalid_argument; nothing is appended then.
   */
  void append(std::string& out, const MatchLogSearch& search, std::size_t robots);

  /** Decode a payload of size bytes of a log whose header names robots robots; throws BinaryReadError if it is malformed. */
  MatchLogSearch decode(const char* data, std::size_t size, std::size_t robots);
}
