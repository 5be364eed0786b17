/**
 * @file MatchLogTestSupport.h
 *
 * What the match log tests share: files as bytes, records and logs built byte by byte (correct
 * lengths and checksums around any payload), and mcsda log run with its output captured. Each
 * test writes its files into a TemporaryFolder (Unit/TemporaryFolder.h).
 */

#pragma once

#include "Unit/CommandTestSupport.h"
#include "Unit/TemporaryFolder.h"
#include "Simulation/Match/MatchLogFormat.h"
#include "Simulation/Match/MatchLogPayload.h"
#include "Tools/Streams/Crc32.h"
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace MatchLogTestSupport
{
  using Bytes = std::string;

  inline Bytes readBytes(const std::string& path)
  {
    std::ifstream file(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << file.rdbuf();
    return bytes.str();
  }

  inline void writeBytes(const std::string& path, const Bytes& bytes)
  {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  }

  inline Bytes u32(std::uint32_t value) { return Bytes(reinterpret_cast<const char*>(&value), 4); }

  /** A record with a correct length and checksum around any payload. */
  inline Bytes makeRecord(std::uint8_t type, const Bytes& payload)
  {
    Bytes record = Bytes(1, static_cast<char>(type)) + u32(static_cast<std::uint32_t>(payload.size())) + payload;
    return record + u32(Crc32::compute(record.data(), record.size()));
  }

  template<typename T> Bytes payloadOf(const T& data)
  {
    Bytes out;
    MatchLogPayload::append(out, data);
    return out;
  }

  inline Bytes fileHeader(std::uint32_t version = MatchLogFormat::version) { return Bytes(MatchLogFormat::magic, 8) + u32(version); }

  inline Bytes endRecord(std::uint32_t frames, std::uint32_t events)
  {
    MatchLogEnd end;
    end.frames = frames;
    end.events = events;
    return makeRecord(MatchLogFormat::endRecord, payloadOf(end));
  }

  /** mcsda log with the arguments, its output captured. */
  inline int runLog(const std::vector<std::string>& arguments, std::string& out, std::string& err) { return runCommand("log", arguments, out, err); }
}
