/**
 * @file Simulation/Match/MatchLogError.h
 *
 * The exception the match log reader throws: one precise "file: byte offset: message".
 */

#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

/** A match log that cannot be read; what() is "file: byte offset: message". */
class MatchLogError : public std::runtime_error
{
public:
  MatchLogError(const std::string& file, std::uint64_t offset, const std::string& message);

  const std::string& file() const { return fileName; }
  std::uint64_t offset() const { return byteOffset; }
  const std::string& message() const { return text; }

private:
  std::string fileName;
  std::uint64_t byteOffset;
  std::string text;
};
