/**
 * @file Learning/Training/TrainerCheckpoint.h
 *
 * What the MCSDA trainer needs to go on after a kill: the iterations done, the aggregated
 * dataset, the current policy, the mean value of the chosen actions per iteration, and what it
 * was trained with (TrainingDescription: the values and their fingerprint with the seed; a resume
 * with others is refused, naming them). The random numbers of every iteration are derived from
 * (seed, iteration), so the generator's state is the seed and the iteration number. Versioned
 * binary file with a CRC-32, written atomically (Docs/MCSDA.md):
 *   "MCSDACKP", u32 version (2), u64 fingerprint, u64 seed, u32 iteration, u32 description length,
 *   the description's text, u32 n, n x f32 mean values, u32 policy text length, the policy's .cfg
 *   text, u64 dataset length, the dataset file's bytes (DefenderDataset), u32 CRC-32 of everything
 *   before it; little-endian. Decoding checks the iteration count (at most maxIterations, as many
 *   mean values, the policy's and the samples' iterations agreeing) and that the means are finite.
 */

#pragma once

#include "Learning/Dataset/DefenderDataset.h"
#include "Representations/BehaviorControl/DefenderPolicy.h"
#include <cstdint>
#include <string>
#include <vector>

struct TrainerCheckpoint
{
  std::uint64_t fingerprint = 0; /**< TrainingDescription::fingerprint(description, seed). */
  std::uint64_t seed = 0;
  std::string description; /**< TrainingDescription::describe's lines. */
  int iteration = 0; /**< Iterations done (0: the imitation policy). */
  std::vector<float> meanValues; /**< Per iteration done: the mean V(s, a*) of its labels. */
  DefenderPolicy policy;
  std::vector<DefenderSample> dataset;
};

namespace TrainerCheckpointFile
{
  constexpr std::uint32_t version = 2;

  /** The most iterations a training may have (mcsda train --iterations too). */
  constexpr int maxIterations = 1000000;

  std::string encode(const TrainerCheckpoint& checkpoint);

  /** Throws DatasetError "NAME: byte OFFSET: message". */
  TrainerCheckpoint decode(const std::string& bytes, const std::string& name);

  /** Writes atomically (temporary file renamed over the target). Throws std::runtime_error. */
  void write(const std::string& path, const TrainerCheckpoint& checkpoint);

  /** Throws DatasetError. */
  TrainerCheckpoint read(const std::string& path);
}
