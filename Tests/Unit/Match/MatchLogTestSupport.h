/**
 * @file MatchLogTestSupport.h
 *
 * What the match log tests share: a fresh folder per test, files as bytes, and records and
 * logs built byte by byte (correct lengths and checksums around any payload), and mcsda log run
 * with its output captured.
 */

#pragma once

#include "Unit/CommandTestSupport.h"
#include "Simulation/Match/MatchLogFormat.h"
#include "Simulation/Match/MatchLogPayload.h"
#include "Tools/Streams/Crc32.h"
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace MatchLogTestSupport
{
  using Bytes = std::string;

  /** A fresh folder per test, removed afterwards. */
  class MatchLogFiles
  {
  public:
    MatchLogFiles()
    {
      const testing::TestInfo* test = testing::UnitTest::GetInstance()->current_test_info();
      folder = std::filesystem::temp_directory_path() / ("mcsdaMatchLogTest_" + std::to_string(::getpid()) + "_" + test->test_suite_name() + "_" + test->name());
      std::filesystem::remove_all(folder);
      std::filesystem::create_directories(folder);
    }
    ~MatchLogFiles() { std::filesystem::remove_all(folder); }
    std::string path(const std::string& name) const { return (folder / name).string(); }
    std::filesystem::path folder;
  };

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
