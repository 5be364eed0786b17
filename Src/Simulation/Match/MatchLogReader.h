/**
 * @file Simulation/Match/MatchLogReader.h
 *
 * Reads a match log (Docs/MatchLog.md), whole or record by record. Every problem (not a match
 * log, an unsupported version, a record cut short, a checksum mismatch, a malformed payload,
 * records out of order) throws a MatchLogError naming the byte where it was found. Additions
 * (records of types other than the log's own) are checked and returned where the caller names
 * their types, skipped otherwise.
 */

#pragma once

#include "MatchLogData.h"
#include "MatchLogError.h"
#include "MatchLogFormat.h"
#include "Tools/Streams/BinaryRecord.h"
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>
#include <zstd.h>

/** A whole match log. */
struct MatchLog
{
  MatchLogHeader header;
  std::vector<MatchLogFrame> frames;
  std::vector<MatchLogEvent> events; /**< In the order written */
  std::vector<MatchLogRecord> additions; /**< Of the types the reader was given, in the order written */
  MatchLogEnd end;
};

class MatchLogReader
{
public:
  /**
   * Opens a log and reads its file header and header record; throws MatchLogError. additions:
   * the types of the additions next() returns (the others it skips).
   */
  explicit MatchLogReader(const std::string& path, const std::vector<std::uint8_t>& additions = {});

  /** Reads a whole log, keeping the additions of the given types; throws MatchLogError. */
  static MatchLog read(const std::string& path, const std::vector<std::uint8_t>& additions = {});

  /**
   * Decodes an addition of the log at path: decode(const char* payload, std::size_t size)
   * reads it (with a MatchLogPayload::reader); a BinaryReadError it throws is thrown again as
   * the MatchLogError naming the record and the byte.
   */
  template<typename Decode> static auto decode(const std::string& path, const MatchLogRecord& record, Decode&& decode);

  const MatchLogHeader& header() const { return theHeader; }

  /**
   * Reads up to the next frame, event, end record or addition of a type the reader was given
   * (skipping the other additions) and returns its type. After the end record, which is checked
   * to be the last thing in the file, it returns endRecord again. Throws MatchLogError.
   */
  MatchLogFormat::RecordType next();

  const MatchLogFrame& frame() const { return theFrame; } /**< The last frame read */
  const MatchLogEvent& event() const { return theEvent; } /**< The last event read */
  const MatchLogRecord& addition() const { return theAddition; } /**< The last addition read */
  const MatchLogEnd& end() const { return theEnd; } /**< Once next() has returned endRecord */
  std::uint64_t fileSize() const { return size; }
  std::size_t skippedRecords() const { return skipped; }
  const std::string& fileName() const { return path; }

private:
  /** Reads and checks the next record into record; false at the end of the file. */
  bool readRecord();

  /** Decodes the payload of the current record, one of the log's own, turning payload errors into MatchLogErrors. */
  template<typename... Arguments> void decodeOwn(Arguments&&... arguments);

  /** Fails (truncated) unless left bytes hold a record's head and CRC; endsAt and end name where the data end. */
  void checkHeadFits(std::uint64_t left, const char* endsAt, std::uint64_t end) const;

  /** Reads the record head at head (its type into recordType) and returns the record's size, failing for a length over the limit or beyond left. */
  std::uint64_t readHead(const char* head, std::uint64_t left, const char* endsAt, std::uint64_t end);

  /** Takes the next record of the current block into record; false once the block is used up. */
  bool readRecordFromBlock();

  /** Decompresses the block record just read into block. */
  void unpackBlock();

  /** The MatchLogError of a payload error in a record (its place: number, offset, block). */
  [[noreturn]] static void payloadFailure(const std::string& path, const MatchLogRecord& place, const BinaryReadError& error);

  /** "record N at byte X", or "record N (byte Y of the compressed block at byte X)". */
  static std::string where(const MatchLogRecord& place);
  std::string where() const { return where(place()); }

  /** The current record's place (a MatchLogRecord without type and payload). */
  MatchLogRecord place() const;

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
  std::vector<std::uint8_t> additionTypes; /**< The additions next() returns */
  std::uint32_t version = 0; /**< of the file */
  std::string record; /**< The current record: type, length, payload, CRC */
  std::string block; /**< The content of the current compressed block: records */
  std::size_t blockPosition = 0; /**< Where its next record starts */
  std::uint64_t blockRecordOffset = 0; /**< Where the current record starts in it */
  bool inBlock = false; /**< Whether the records come from block */
  struct Decompressor
  {
    void operator()(ZSTD_DCtx* context) const { ZSTD_freeDCtx(context); }
  };
  std::unique_ptr<ZSTD_DCtx, Decompressor> decompressor;
  MatchLogHeader theHeader;
  MatchLogFrame theFrame;
  MatchLogEvent theEvent;
  MatchLogRecord theAddition;
  MatchLogEnd theEnd;
  std::uint64_t frames = 0;
  std::uint64_t events = 0;
  std::size_t skipped = 0;
  bool ended = false;
};

template<typename Decode> auto MatchLogReader::decode(const std::string& path, const MatchLogRecord& record, Decode&& decode)
{
  try
  {
    return decode(record.payload.data(), record.payload.size());
  }
  catch(const BinaryReadError& error)
  {
    payloadFailure(path, record, error);
  }
}
