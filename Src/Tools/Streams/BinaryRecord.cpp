/**
 * @file Tools/Streams/BinaryRecord.cpp
 */

#include "BinaryRecord.h"
#include "Crc32.h"
#include <cstring>

BinaryFileError::BinaryFileError(const std::string& file, std::uint64_t offset, const std::string& message) : std::runtime_error(file + ": byte " + std::to_string(offset) + ": " + message), fileName(file), byteOffset(offset), text(message) {}

void BinaryWriter::f32(float value)
{
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof(bits));
  putUnsigned(bits);
}

void BinaryWriter::crc32(std::size_t start)
{
  putUnsigned(Crc32::compute(out.data() + start, out.size() - start));
}

BinaryReader::BinaryReader(const void* data, std::size_t size, const std::string& name) : data(static_cast<const unsigned char*>(data)), length(size), what(name) {}

float BinaryReader::f32()
{
  const std::uint32_t bits = getUnsigned<std::uint32_t>();
  float value;
  std::memcpy(&value, &bits, sizeof(value));
  return value;
}

std::string BinaryReader::bytes(std::size_t size)
{
  need(size);
  const std::string value(reinterpret_cast<const char*>(data + at), size);
  at += size;
  return value;
}

void BinaryReader::finish() const
{
  if(at != length)
    fail(at, what + " has " + std::to_string(length - at) + " bytes after " + part);
}

void BinaryReader::need(std::size_t size) const
{
  if(length - at < size)
    fail(at, what + " ends inside " + part);
}

bool endsWithCrc32(const void* data, std::size_t size)
{
  if(size < 4)
    return false;
  BinaryReader stored(static_cast<const unsigned char*>(data) + size - 4, 4, "a CRC-32");
  return stored.u32() == Crc32::compute(data, size - 4);
}
