/**
 * @file Simulation/Match/MatchLogWriter.h
 *
 * Writes a match log (Docs/MatchLog.md) as the match goes, through an OutputFile: a file (or the
 * file a link points to) as "FILE.part" while it is being written, renamed to FILE by close(), so
 * that a log under its final name is always complete; a device or a FIFO directly. A writer
 * destroyed without close() (an interrupted match) removes its .part file.
 */

#pragma once

#include "MatchLogData.h"
#include "MatchLogFormat.h"
#include "Platform/OutputFile.h"
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <zstd.h>

class MatchLogWriter
{
public:
  /**
   * Creates path + ".part" (or opens the device) and writes the file header and the header record.
   * Throws std::runtime_error (naming the file and the reason) if that fails, and
   * std::invalid_argument if the header is more than the format can hold (nothing is created then).
   */
  /** How the records between header and end are written. */
  enum class Packing
  {
    blocks, /**< In zstd-compressed blocks (MatchLogFormat::blockRecord) */
    records, /**< Each record as it is, uncompressed (still version 3: for reading a log byte by byte) */
  };

  MatchLogWriter(const std::string& path, const MatchLogHeader& header, Packing packing = Packing::blocks);

  /** Removes the .part file unless close() has succeeded. */
  ~MatchLogWriter();

  MatchLogWriter(const MatchLogWriter&) = delete;
  MatchLogWriter& operator=(const MatchLogWriter&) = delete;

  /**
   * Append a record. The records are gathered into a block, which is compressed into one block
   * record and handed to the system whenever MatchLogFormat::blockContentSize bytes have gathered
   * (and at close()). A frame must have as many robots as the header.
   * Throws std::runtime_error if writing fails (after which the writer refuses to go on),
   * std::invalid_argument for data the format cannot hold (nothing is written then).
   */
  void write(const MatchLogFrame& frame);
  void write(const MatchLogEvent& event);

  /** Appends its payload to the buffer it is given; throws std::invalid_argument for data it cannot encode. */
  using Encode = std::function<void(std::string& payload)>;

  /**
   * Append an addition, a record of a type other than the log's own (MatchLogFormat::isAddition),
   * e.g. an MCSDA search (Learning/SearchLog/SearchLog.h). If encode throws
   * std::invalid_argument, nothing is written and its message is thrown again after the path.
   */
  void write(std::uint8_t type, const Encode& encode);

  /**
   * Writes the end record (the counts of frames and events, the final time and score), flushes,
   * fsyncs and renames the .part file to the final name (OutputFile::commit). Throws std::runtime_error on failure.
   */
  void close(std::uint32_t time, const std::uint8_t score[2]);

  const std::string& path() const { return finalPath; }
  const std::string& partPath() const { return file->writtenPath(); } /**< FILE.part, or the device written directly */
  std::uint32_t frames() const { return frameCount; }
  std::uint32_t events() const { return eventCount; }
  std::uint32_t additions() const { return additionCount; }
  std::size_t robots() const { return robotCount; } /**< The number of robots the header names */
  bool closed() const { return isClosed; }

private:
  /** Append one record (type, length, payload, CRC) to target (the buffer or the block). */
  void append(std::string& target, std::uint8_t type, const Encode& encode);

  /** Compresses the block once it holds MatchLogFormat::blockContentSize bytes. */
  void packIfFull();

  /** Appends the block's records as one compressed block record to the buffer and hands it to the system. */
  void packBlock();

  /** Throws std::logic_error after close(), std::runtime_error after a failed write. */
  void checkWritable() const;

  /** Hands the buffer to the system. */
  void flush();

  std::string finalPath;
  std::unique_ptr<OutputFile> file;
  std::size_t robotCount; /**< The number of robots every frame has */
  std::string buffer;
  std::string block; /**< The records of the next block, uncompressed */
  std::string compressed; /**< The last block's zstd frame */
  struct Compressor
  {
    void operator()(ZSTD_CCtx* context) const { ZSTD_freeCCtx(context); }
  };
  std::unique_ptr<ZSTD_CCtx, Compressor> compressor; /**< nullptr: Packing::records */
  std::uint32_t frameCount = 0;
  std::uint32_t eventCount = 0;
  std::uint32_t additionCount = 0;
  bool isClosed = false;
  bool failed = false;
};
