/**
 * @file Tools/Streams/Crc32.cpp
 */

#include "Crc32.h"
#include <array>

namespace
{
  /** table[i] is the CRC register after shifting the byte i through it. */
  constexpr std::array<std::uint32_t, 256> makeTable()
  {
    std::array<std::uint32_t, 256> table = {};
    for(std::uint32_t i = 0; i < 256; ++i)
    {
      std::uint32_t value = i;
      for(int bit = 0; bit < 8; ++bit)
        value = value & 1 ? 0xEDB88320u ^ (value >> 1) : value >> 1;
      table[i] = value;
    }
    return table;
  }

  constexpr std::array<std::uint32_t, 256> table = makeTable();
}

std::uint32_t Crc32::compute(const void* data, std::size_t size)
{
  const unsigned char* bytes = static_cast<const unsigned char*>(data);
  std::uint32_t crc = 0xFFFFFFFFu;
  for(std::size_t i = 0; i < size; ++i)
    crc = table[(crc ^ bytes[i]) & 0xFF] ^ (crc >> 8);
  return crc ^ 0xFFFFFFFFu;
}
