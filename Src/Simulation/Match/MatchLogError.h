/**
 * @file Simulation/Match/MatchLogError.h
 *
 * The exception the match log reader throws: one precise "file: byte offset: message".
 */

#pragma once

#include "Tools/Streams/BinaryRecord.h"

/** A match log that cannot be read; what() is "file: byte offset: message". */
class MatchLogError : public BinaryFileError
{
public:
  using BinaryFileError::BinaryFileError;
};
