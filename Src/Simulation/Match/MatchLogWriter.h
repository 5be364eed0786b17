/**
 * @file Simulation/Match/MatchLogWriter.h
 *
 * Writes a match log (Docs/MatchLog.md) as the match goes: to "path.part" while it is being
 * written, renamed to path by close(). A log under its final name is therefore always complete;
 * a writer destroyed without close() (an interrupted match) removes its .part file.
 */

#pragma once

#include "MatchLogData.h"
#include "MatchLogFormat.h"
#include <cstdint>
#include <string>
#include <vector>

class MatchLogWriter
{
public:
  /**
   * Creates path + ".part" and writes the file header and the header record.
   * Throws std::runtime_error (naming the file and the reason) if that fails, and
   * std::invalid_argument if the header is more than the format can hold (nothing is created then).
   */
  MatchLogWriter(const std::string& path, const MatchLogHeader& header);

  /** Removes the .part file unless close() has succeeded. */
  ~MatchLogWriter();

  MatchLogWriter(const MatchLogWriter&) = delete;
  MatchLogWriter& operator=(const MatchLogWriter&) = delete;

  /**
   * Append a record. The data are buffered and handed to the system whenever
   * MatchLogFormat::flushSize bytes have gathered. A frame must have as many robots as the header.
   * Throws std::runtime_error if writing fails (after which the writer refuses to go on),
   * std::invalid_argument for data the format cannot hold (nothing is written then).
   */
  void write(const MatchLogFrame& frame);
  void write(const MatchLogEvent& event);
  /** A search's learner must be one of the header's robots. */
  void write(const MatchLogSearch& search);

  /**
   * Writes the end record (the counts of frames and events, the final time and score), flushes,
   * fsyncs and renames the .part file to the final name. Throws std::runtime_error on failure.
   */
  void close(std::uint32_t time, const std::uint8_t score[2]);

  const std::string& path() const { return finalPath; }
  const std::string& partPath() const { return temporaryPath; }
  std::uint32_t frames() const { return frameCount; }
  std::uint32_t events() const { return eventCount; }
  std::uint32_t searches() const { return searchCount; }
  bool closed() const { return isClosed; }

private:
  /** Append one record (type, length, payload, CRC) to the buffer. */
  template<typename T> void append(MatchLogFormat::RecordType type, const T& data);

  /** Throws std::logic_error after close(), std::runtime_error after a failed write. */
  void checkWritable() const;

  /** Hands the buffer to the system. */
  void flush();

  /** Marks the writer failed and throws "file: what (strerror(errno))". */
  [[noreturn]] void fail(const std::string& file, const std::string& what);

  std::string finalPath;
  std::string temporaryPath;
  int fd = -1;
  std::size_t robots; /**< The number of robots every frame has */
  std::vector<unsigned char> buffer;
  std::uint32_t frameCount = 0;
  std::uint32_t eventCount = 0;
  std::uint32_t searchCount = 0;
  bool isClosed = false;
  bool failed = false;
};
