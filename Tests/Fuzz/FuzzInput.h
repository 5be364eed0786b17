/**
 * @file FuzzInput.h
 *
 * What the fuzz targets do with libFuzzer's bytes: hand them as a file to readers that take a
 * path, and give binary formats a matching CRC-32, so that the fuzzer gets past the checksum to
 * the fields behind it.
 */

#pragma once

#include "Tools/Streams/Crc32.h"
#include "Unit/TemporaryFolder.h"
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace FuzzInput
{
  /** The bytes as a string. */
  inline std::string text(const std::uint8_t* data, std::size_t size)
  {
    return std::string(reinterpret_cast<const char*>(data), size);
  }

  /** With MCSDA_FUZZ_PRINT set in the environment, prints the outcome of an input (to check seeds: MCSDA_FUZZ_PRINT=1 FUZZER FILE...). */
  inline void report(const std::string& outcome)
  {
    static const bool print = std::getenv("MCSDA_FUZZ_PRINT") != nullptr;
    if(print)
      std::fprintf(stderr, "%s\n", outcome.c_str());
  }

  /** Writes bytes to the file name (a path relative to a temporary folder of this process) and returns its path; aborts if it cannot. */
  inline std::string file(const std::string& bytes, const std::string& name)
  {
    static const TemporaryFolder folder;
    const std::string path = folder / name;
    std::error_code ignored;
    std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ignored);
    std::ofstream stream(path, std::ios::binary | std::ios::trunc);
    stream.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    stream.close();
    if(!stream)
    {
      std::fprintf(stderr, "FuzzInput: cannot write %s\n", path.c_str());
      std::abort();
    }
    return path;
  }

  /** Replaces the 4 bytes at end - 4 by the little-endian CRC-32 of the bytes from start to there (if there are 4). */
  inline void sealCrc32(std::string& bytes, std::size_t start, std::size_t end)
  {
    if(end < start + 4 || end > bytes.size())
      return;
    const std::uint32_t crc = Crc32::compute(bytes.data() + start, end - 4 - start);
    for(std::size_t i = 0; i < 4; ++i)
      bytes[end - 4 + i] = static_cast<char>(crc >> (8 * i));
  }

  /** The file's trailing CRC-32 made to match its bytes. */
  inline std::string withFileCrc32(std::string bytes)
  {
    sealCrc32(bytes, 0, bytes.size());
    return bytes;
  }

  /**
   * Reads the input as it is, then, if that changes it, with its checksums made to match
   * (seal: the bytes with their checksums recomputed), so that the fuzzer gets past them.
   */
  template<typename Read, typename Seal> void asItIsAndSealed(const std::uint8_t* data, std::size_t size, Read read, Seal seal)
  {
    const std::string bytes = text(data, size);
    read(bytes);
    const std::string sealed = seal(bytes);
    if(sealed != bytes)
      read(sealed);
  }
}
