/**
 * @file Simulation/Match/MatchLogPayload.h
 *
 * The payloads of the match log's own records (Docs/MatchLog.md): encoding appends the
 * little-endian bytes of a header, frame, event or end summary to a buffer; decoding reads them
 * back and checks that the payload is exactly what its type and counts say and that every field
 * lies in its range (enumerations, finite numbers, robot indices; Docs/MatchLog.md). Decoding throws
 * BinaryReadError, its offset counting bytes from the start of the payload.
 */

#pragma once

#include "MatchLogData.h"
#include "Tools/Streams/BinaryRecord.h"
#include <cstddef>
#include <string>

namespace MatchLogPayload
{
  /**
   * Append the payload of a record to out. Data the format cannot hold (more than
   * MatchLogFormat::maxRobots robots, a longer string than MatchLogFormat::maxStringLength)
   * throws std::invalid_argument; out may then hold part of the payload.
   */
  void append(std::string& out, const MatchLogHeader& header);
  void append(std::string& out, const MatchLogFrame& frame);
  void append(std::string& out, const MatchLogEvent& event);
  void append(std::string& out, const MatchLogEnd& end);

  /** Decode a payload of size bytes; throws BinaryReadError if it is malformed. */
  void decode(const char* data, std::size_t size, std::uint32_t version, MatchLogHeader& header);
  /** robots: the number of robots the header names, which every frame must have. */
  void decode(const char* data, std::size_t size, std::size_t robots, MatchLogFrame& frame);
  void decode(const char* data, std::size_t size, std::size_t robots, MatchLogEvent& event);
  void decode(const char* data, std::size_t size, MatchLogEnd& end);

  /**
   * The reader of a payload of size bytes of the record named record ("frame", or an addition's
   * name such as "search"), reading part first: a payload cut short is "the frame payload
   * (40 bytes) ends inside robot 2 of 10", one with bytes left over "... has 3 bytes after PART".
   */
  BinaryReader reader(const char* data, std::size_t size, const std::string& record, const std::string& part);
}
