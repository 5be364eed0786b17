/**
 * @file Tools/Streams/BinaryRecord.h
 *
 * The little-endian records of mcsda's binary files (match log, dataset, training checkpoint):
 * BinaryWriter appends values to a byte string and can seal it with a CRC-32 (Crc32.h);
 * BinaryReader reads them back front to back, and a read past the end, or a value its caller
 * refuses, throws a BinaryReadError with the byte offset; a file's reader reports it as a
 * BinaryFileError, "FILE: byte OFFSET: message".
 */

#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

/** Bytes that cannot be read; offset counts from the first byte the reader reads. */
class BinaryReadError : public std::runtime_error
{
public:
  BinaryReadError(std::size_t offset, const std::string& message) : std::runtime_error(message), offset(offset) {}

  std::size_t offset;
};

/** A binary file that cannot be read; what() is "FILE: byte OFFSET: message". */
class BinaryFileError : public std::runtime_error
{
public:
  BinaryFileError(const std::string& file, std::uint64_t offset, const std::string& message);

  const std::string& file() const { return fileName; }
  std::uint64_t offset() const { return byteOffset; }
  const std::string& message() const { return text; }

private:
  std::string fileName;
  std::uint64_t byteOffset;
  std::string text;
};

/** Appends little-endian values to a byte string. */
class BinaryWriter
{
public:
  explicit BinaryWriter(std::string& out) : out(out) {}

  void u8(std::uint8_t value) { out.push_back(static_cast<char>(value)); }
  void i8(std::int8_t value) { u8(static_cast<std::uint8_t>(value)); }
  void u16(std::uint16_t value) { putUnsigned(value); }
  void u32(std::uint32_t value) { putUnsigned(value); }
  void i32(std::int32_t value) { putUnsigned(static_cast<std::uint32_t>(value)); }
  void u64(std::uint64_t value) { putUnsigned(value); }
  void f32(float value);
  void bytes(const void* data, std::size_t size) { out.append(static_cast<const char*>(data), size); }
  void bytes(const std::string& data) { out += data; }

  /** Appends the CRC-32 of the bytes from start to the end. */
  void crc32(std::size_t start = 0);

private:
  template<typename T> void putUnsigned(T value);

  std::string& out;
};

/** Reads little-endian values front to back; what it reads is named in its messages. */
class BinaryReader
{
public:
  /**
   * Reads the size bytes at data; name says what they are, e.g. "the frame payload (40 bytes)".
   * A read past them throws BinaryReadError at the reading position: "NAME ends inside PART".
   */
  BinaryReader(const void* data, std::size_t size, const std::string& name);

  /** What is being read, e.g. "robot 2 of 10", for the messages. */
  std::string part;

  /** Sets part; returns the reader, so that in.reading("the seed").u64() reads and names a field. */
  BinaryReader& reading(const std::string& what)
  {
    part = what;
    return *this;
  }

  std::uint8_t u8() { return getUnsigned<std::uint8_t>(); }
  std::int8_t i8() { return static_cast<std::int8_t>(getUnsigned<std::uint8_t>()); }
  std::uint16_t u16() { return getUnsigned<std::uint16_t>(); }
  std::uint32_t u32() { return getUnsigned<std::uint32_t>(); }
  std::int32_t i32() { return static_cast<std::int32_t>(getUnsigned<std::uint32_t>()); }
  std::uint64_t u64() { return getUnsigned<std::uint64_t>(); }
  float f32();
  std::string bytes(std::size_t size);

  /** Throws "NAME has N bytes after PART" unless every byte has been read. */
  void finish() const;

  /** Throws a BinaryReadError at offset. */
  [[noreturn]] void fail(std::size_t offset, const std::string& message) const { throw BinaryReadError(offset, message); }

  std::size_t position() const { return at; }
  std::size_t size() const { return length; }
  const std::string& name() const { return what; }

private:
  /** Throws unless size more bytes follow. */
  void need(std::size_t size) const;

  template<typename T> T getUnsigned();

  const unsigned char* data;
  std::size_t length;
  std::size_t at = 0;
  std::string what;
};

template<typename T> void BinaryWriter::putUnsigned(T value)
{
  for(std::size_t i = 0; i < sizeof(T); ++i)
    out.push_back(static_cast<char>(value >> (8 * i)));
}

template<typename T> T BinaryReader::getUnsigned()
{
  need(sizeof(T));
  T value = 0;
  for(std::size_t i = 0; i < sizeof(T); ++i)
    value = static_cast<T>(value | static_cast<T>(data[at + i]) << (8 * i));
  at += sizeof(T);
  return value;
}

/** Whether the size bytes at data end with the little-endian CRC-32 of the bytes before it. */
bool endsWithCrc32(const void* data, std::size_t size);
