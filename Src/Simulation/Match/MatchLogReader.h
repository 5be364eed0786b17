/**
 * @file Simulation/Match/MatchLogReader.h
 *
 * Reads a match log (Docs/MatchLog.md), whole or record by record. Every problem (not a match
 * log, an unsupported version, a record cut short, a checksum mismatch, a malformed payload,
 * records out of order) throws a MatchLogError naming the byte where it was found. Records of
 * types this version does not know are checked and skipped.
 */

#pragma once

#include "MatchLogData.h"
#include "MatchLogFormat.h"
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

/** A whole match log. */
struct MatchLog
{
  MatchLogHeader header;
  std::vector<MatchLogFrame> frames;
  std::vector<MatchLogEvent> events; /**< In the order written */
  std::vector<MatchLogSearch> searches; /**< In the order written */
  MatchLogEnd end;
};

class MatchLogReader
{
public:
  /** Opens a log and reads its file header and header record; throws MatchLogError. */
  explicit MatchLogReader(const std::string& path);

  /** Reads a whole log; throws MatchLogError. */
  static MatchLog read(const std::string& path);

  const MatchLogHeader& header() const { return theHeader; }

  /**
   * Reads up to the next frame, event, search or end record (skipping records of unknown types) and
   * returns its type. After the end record, which is checked to be the last thing in the file,
   * it returns endRecord again. Throws MatchLogError.
   */
  MatchLogFormat::RecordType next();

  const MatchLogFrame& frame() const { return theFrame; } /**< The last frame read */
  const MatchLogEvent& event() const { return theEvent; } /**< The last event read */
  const MatchLogSearch& search() const { return theSearch; } /**< The last search read */
  const MatchLogEnd& end() const { return theEnd; } /**< Once next() has returned endRecord */
  std::uint64_t fileSize() const { return size; }
  std::size_t skippedRecords() const { return skipped; }

private:
  /** Reads and checks the next record into record; false at the end of the file. */
  bool readRecord();

  /** Decodes the payload of the current record, turning payload errors into MatchLogErrors. */
  template<typename... Arguments> void decode(Arguments&&... arguments);

  /** "record N at byte X" of the current record. */
  std::string where() const;

  [[noreturn]] void fail(std::uint64_t at, const std::string& message) const;

  struct Closer
  {
    void operator()(std::FILE* file) const { std::fclose(file); }
  };

  std::string path;
  std::unique_ptr<std::FILE, Closer> file;
  std::uint64_t size = 0; /**< of the file */
  std::uint64_t offset = 0; /**< Where the next record starts */
  std::uint64_t recordOffset = 0; /**< Where the current record starts */
  std::uint64_t recordNumber = 0; /**< of the current record, the header record is 1 */
  std::uint8_t recordType = 0;
  std::vector<unsigned char> record; /**< The current record: type, length, payload, CRC */
  MatchLogHeader theHeader;
  MatchLogFrame theFrame;
  MatchLogEvent theEvent;
  MatchLogSearch theSearch;
  MatchLogEnd theEnd;
  std::uint64_t frames = 0;
  std::uint64_t events = 0;
  std::size_t skipped = 0;
  bool ended = false;
};
