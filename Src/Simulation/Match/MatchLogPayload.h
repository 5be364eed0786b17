/**
 * @file Simulation/Match/MatchLogPayload.h
 *
 * The payloads of the match log records (Docs/MatchLog.md): encoding appends the little-endian
 * bytes of a header, frame, event or end summary to a buffer; decoding reads them back and
 * checks that the payload is exactly what its type and counts say.
 */

#pragma once

#include "MatchLogData.h"
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace MatchLogPayload
{
  /** A payload that does not decode; offset counts bytes from the start of the payload. */
  class Error : public std::runtime_error
  {
  public:
    Error(std::size_t offset, const std::string& message) : std::runtime_error(message), offset(offset) {}
    std::size_t offset;
  };

  /**
   * Append the payload of a record to out. Data the format cannot hold (more than
   * MatchLogFormat::maxRobots robots, a longer string than MatchLogFormat::maxStringLength)
   * throws std::invalid_argument; out may then hold part of the payload.
   */
  void append(std::vector<unsigned char>& out, const MatchLogHeader& header);
  void append(std::vector<unsigned char>& out, const MatchLogFrame& frame);
  void append(std::vector<unsigned char>& out, const MatchLogEvent& event);
  void append(std::vector<unsigned char>& out, const MatchLogEnd& end);
  /** Also throws std::invalid_argument for a search the format does not describe (no actions, actions out of order, a best action not evaluated, ...). */
  void append(std::vector<unsigned char>& out, const MatchLogSearch& search);

  /** Decode a payload of size bytes; throws Error if it is malformed. */
  void decode(const unsigned char* data, std::size_t size, MatchLogHeader& header);
  /** robots: the number of robots the header names, which every frame must have. */
  void decode(const unsigned char* data, std::size_t size, std::size_t robots, MatchLogFrame& frame);
  void decode(const unsigned char* data, std::size_t size, MatchLogEvent& event);
  void decode(const unsigned char* data, std::size_t size, MatchLogEnd& end);
  /** robots: the number of robots the header names (the learner must be one of them). */
  void decode(const unsigned char* data, std::size_t size, std::size_t robots, MatchLogSearch& search);
}
