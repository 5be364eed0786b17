/**
 * @file Simulation/Match/MatchLogError.cpp
 */

#include "MatchLogError.h"

MatchLogError::MatchLogError(const std::string& file, std::uint64_t offset, const std::string& message) : std::runtime_error(file + ": byte " + std::to_string(offset) + ": " + message), fileName(file), byteOffset(offset), text(message)
{}
