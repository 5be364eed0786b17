/**
 * @file Simulation/Match/MatchLogFormat.h
 *
 * The constants of the match log file format, version 2 (Docs/MatchLog.md): the file header,
 * the record types and the limits that writer and reader share.
 */

#pragma once

#include <cstddef>
#include <cstdint>

namespace MatchLogFormat
{
  /** The first 8 bytes of every match log. */
  constexpr char magic[8] = {'M', 'C', 'S', 'D', 'A', 'L', 'O', 'G'};
  constexpr std::size_t magicSize = sizeof(magic);

  /**
   * Raised only when the meaning of existing records changes; new record types keep it.
   * Version 3 packs the frames, events and additions into zstd-compressed block records; version 2
   * records the scene and the configuration folder relative to the project root and the scene's
   * CRC-32; versions 2 (no blocks) and 1 (paths as given, no CRC-32) are still read.
   */
  constexpr std::uint32_t version = 3;
  constexpr std::uint32_t oldestVersion = 1;

  /** The magic and the u32 version. */
  constexpr std::size_t fileHeaderSize = magicSize + 4;

  /**
   * The types of the log's own records. Every other value is an addition (MatchLogRecord): any
   * number, anywhere between header and end, its payload carried as it is; a reader returns the
   * additions its caller names and skips the others. Docs/MatchLog.md lists the additions' types.
   */
  enum RecordType : std::uint8_t
  {
    headerRecord = 1, /**< MatchLogHeader; exactly one, the first record */
    frameRecord = 2, /**< MatchLogFrame */
    eventRecord = 3, /**< MatchLogEvent */
    endRecord = 4, /**< MatchLogEnd; exactly one, the last record */
    blockRecord = 6, /**< From version 3: u32 content size, then a zstd frame of records (frames, events, additions) */
  };

  /** The first version with block records (before, type 6 was an addition's). */
  constexpr std::uint32_t firstBlockVersion = 3;

  /** Whether type is an addition's rather than one of the log's own (in a log of that version). */
  constexpr bool isAddition(std::uint8_t type, std::uint32_t logVersion = version)
  {
    return type < headerRecord || (type > endRecord && (type != blockRecord || logVersion < firstBlockVersion));
  }

  /** A block is compressed once its records hold this many bytes (and at the end). */
  constexpr std::size_t blockContentSize = 1 << 20;

  /** The zstd level of the blocks (1: the fastest of the standard levels). */
  constexpr int compressionLevel = 1;

  /** u8 type and u32 payload length before the payload. */
  constexpr std::size_t recordHeadSize = 5;

  /** Head and u32 CRC-32: the bytes of a record besides its payload. */
  constexpr std::size_t recordOverhead = recordHeadSize + 4;

  /** The largest payload of any record a writer writes and a reader accepts. */
  constexpr std::uint32_t maxPayloadLength = 64u << 20;

  /** The longest string (bytes). */
  constexpr std::uint32_t maxStringLength = 65535;

  /** The highest player number. */
  constexpr int maxPlayersPerTeam = 7;

  /** The most robots a match has (two teams). */
  constexpr std::size_t maxRobots = 2 * maxPlayersPerTeam;

  /** The fixed payload sizes. */
  constexpr std::size_t eventPayloadSize = 19;
  constexpr std::size_t endPayloadSize = 14;

  /** The most bytes a block's records may hold: the writer compresses a block before it reaches blockContentSize, and a record adds at most this much. */
  constexpr std::uint64_t maxBlockContentSize = blockContentSize + recordOverhead + maxPayloadLength;
}
