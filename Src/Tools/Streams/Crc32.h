/**
 * @file Tools/Streams/Crc32.h
 *
 * The CRC-32 of mcsda's binary files (match log records, dataset, training checkpoint): IEEE
 * 802.3 polynomial (reflected 0xEDB88320), initial value and final XOR 0xFFFFFFFF, as zlib's
 * crc32(), computed eight bytes at a time with eight 256-entry tables.
 */

#pragma once

#include <cstddef>
#include <cstdint>

namespace Crc32
{
  /** The CRC-32 of size bytes at data. */
  std::uint32_t compute(const void* data, std::size_t size);
}
