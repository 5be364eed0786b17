/**
 * @file Simulation/Match/MatchLogCrc.h
 *
 * The CRC-32 of the match log records: IEEE 802.3 polynomial (reflected 0xEDB88320), initial
 * value and final XOR 0xFFFFFFFF, as zlib's crc32(), computed with a 256-entry table.
 */

#pragma once

#include <cstddef>
#include <cstdint>

namespace MatchLogCrc
{
  /** The CRC-32 of size bytes at data. */
  std::uint32_t compute(const void* data, std::size_t size);
}
