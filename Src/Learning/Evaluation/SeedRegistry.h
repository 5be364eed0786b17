/**
 * @file Learning/Evaluation/SeedRegistry.h
 *
 * The seed registry, CONFIG/Learning/seeds.cfg: every match seed used for collecting, training or
 * choosing parameters, and the held-out range chosen once for the report's evaluations
 * (Docs/MCSDA.md, "Held-out seeds"). A training's seed counts as used, and so do its roll-in
 * matches' seeds, streamSeed(seed, RandomStream::rollInMatch, {i}) for the iterations i = 1 ..
 * training.iterations (RollIn). mcsda evaluate and mcsda match refuse used seeds with --held-out.
 */

#pragma once

#include "Tools/Streams/AutoStreamable.h"
#include <cstdint>
#include <string>
#include <vector>

/** The seeds first .. last (both included). */
STREAMABLE(SeedRange,
{,
  (std::string) use, /**< What they were used for. */
  (std::uint64_t)(0) first,
  (std::uint64_t)(0) last,
});

/** The seeds of mcsda train and the iterations whose roll-in match seeds count as used. */
STREAMABLE(TrainingSeeds,
{,
  (std::string) use,
  (std::vector<std::uint64_t>) seeds,
  (int)(0) iterations,
});

STREAMABLE(SeedRegistry,
{
  /**
   * Reads and checks the file (each range's last at least its first, the iterations within
   * [0, TrainerCheckpointFile::maxIterations]). Throws ConfigError "file:line: ...", or
   * UnreadableFileError.
   */
  static SeedRegistry read(const std::string& path);

  /** "" if none of the seeds is used, else what the first used one was used for ("seed 7 is ..."). */
  std::string firstUsed(const std::vector<std::uint64_t>& seeds) const;

  /** "" if no held-out seed is used, else what the first used one was used for. */
  std::string heldOutUsed() const;

  /** The held-out seeds "first-last". */
  std::string heldOutRange() const,

  (std::vector<SeedRange>) used,
  (TrainingSeeds) training,
  (SeedRange) heldOut,
});
