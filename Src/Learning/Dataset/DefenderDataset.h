/**
 * @file Learning/Dataset/DefenderDataset.h
 *
 * The learner's dataset: (features, action, source, iteration) samples, as demonstrations and
 * MCSDA's labelled states are aggregated. Stored in a versioned binary file with a CRC-32,
 * written atomically (see Docs/MCSDA.md for the layout):
 *   "MCSDADAT", u32 version (1), u64 count, count x {6 x f32 features, u8 action, u8 source,
 *   u16 zero, u32 iteration}, u32 CRC-32 of everything before it; little-endian.
 */

#pragma once

#include "Representations/BehaviorControl/DefenderAction.h"
#include "Representations/BehaviorControl/DefenderFeatures.h"
#include "Tools/Streams/BinaryRecord.h"
#include <cstdint>
#include <string>
#include <vector>

struct DefenderSample
{
  enum Source : std::uint8_t
  {
    demonstration, /**< Observed from the opponent defender. */
    mcsda, /**< Labelled by Monte Carlo search. */
  };
  DefenderFeatures features;
  DefenderAction::Action action = DefenderAction::stand;
  Source source = demonstration;
  std::uint32_t iteration = 0; /**< The MCSDA iteration that labelled it (0: demonstrations). */
};

/** A malformed dataset or checkpoint file; what() is "FILE: byte OFFSET: message". */
struct DatasetError : BinaryFileError
{
  using BinaryFileError::BinaryFileError;
};

namespace DefenderDataset
{
  constexpr std::uint32_t version = 1;
  constexpr std::size_t headerSize = 8 + 4 + 8;
  constexpr std::size_t sampleSize = 6 * 4 + 1 + 1 + 2 + 4;

  /** The file's bytes for the samples. */
  std::string encode(const std::vector<DefenderSample>& samples);

  /** The samples of a file's bytes; name is used in the errors. Throws DatasetError. */
  std::vector<DefenderSample> decode(const std::string& bytes, const std::string& name);

  /** Writes a dataset atomically (a temporary file renamed over the target). Throws std::runtime_error. */
  void write(const std::string& path, const std::vector<DefenderSample>& samples);

  /** Reads a dataset. Throws DatasetError. */
  std::vector<DefenderSample> read(const std::string& path);
}
