/**
 * @file Tools/Streams/Crc32.cpp
 *
 * Slicing by 8: eight tables let the loop take eight bytes per step instead of one (about four
 * times faster than the byte-wise table; the same CRC).
 */

#include "Crc32.h"
#include <array>

namespace
{
  using Tables = std::array<std::array<std::uint32_t, 256>, 8>;

  /** tables[0][i] is the CRC register after shifting the byte i through it; tables[k][i] after shifting i and k zero bytes. */
  constexpr Tables makeTables()
  {
    Tables tables = {};
    for(std::uint32_t i = 0; i < 256; ++i)
    {
      std::uint32_t value = i;
      for(int bit = 0; bit < 8; ++bit)
        value = value & 1 ? 0xEDB88320u ^ (value >> 1) : value >> 1;
      tables[0][i] = value;
    }
    for(std::size_t k = 1; k < 8; ++k)
      for(std::size_t i = 0; i < 256; ++i)
        tables[k][i] = (tables[k - 1][i] >> 8) ^ tables[0][tables[k - 1][i] & 0xFF];
    return tables;
  }

  constexpr Tables tables = makeTables();

  /** Four bytes as a little-endian u32. */
  std::uint32_t littleEndian(const unsigned char* bytes)
  {
    return static_cast<std::uint32_t>(bytes[0]) | static_cast<std::uint32_t>(bytes[1]) << 8 | static_cast<std::uint32_t>(bytes[2]) << 16 | static_cast<std::uint32_t>(bytes[3]) << 24;
  }
}

std::uint32_t Crc32::compute(const void* data, std::size_t size)
{
  const unsigned char* bytes = static_cast<const unsigned char*>(data);
  std::uint32_t crc = 0xFFFFFFFFu;
  for(; size >= 8; bytes += 8, size -= 8)
  {
    const std::uint32_t low = crc ^ littleEndian(bytes), high = littleEndian(bytes + 4);
    crc = tables[7][low & 0xFF] ^ tables[6][(low >> 8) & 0xFF] ^ tables[5][(low >> 16) & 0xFF] ^ tables[4][low >> 24] ^ tables[3][high & 0xFF] ^
      tables[2][(high >> 8) & 0xFF] ^ tables[1][(high >> 16) & 0xFF] ^ tables[0][high >> 24];
  }
  for(; size > 0; ++bytes, --size)
    crc = tables[0][(crc ^ *bytes) & 0xFF] ^ (crc >> 8);
  return crc ^ 0xFFFFFFFFu;
}
