/**
 * @file Learning/Training/TrainingDescription.h
 *
 * What an MCSDA training depends on, as named values one a line ("horizon = 3"): mcsda.cfg's
 * values except the iteration count, the defender's decision period and motion, the rollout
 * back-end's parameters and the CRC-32 of the demonstrations; a non-initialised training (--init
 * none) has no demonstrations and the line "init = none" instead (an imitation training's lines
 * are those from before there was a choice, so older checkpoints still resume). A checkpoint
 * stores it (and its fingerprint with the seed), so that a resume with other values names each
 * one that differs, and a finished training can be continued to more iterations.
 */

#pragma once

#include "MCSDAParameters.h"
#include "TrainingInit.h"
#include <cstdint>
#include <string>
#include <vector>

namespace TrainingDescription
{
  /** The name of the demonstrations' CRC-32 among the values. */
  extern const char* const demonstrationsChecksum;

  /**
   * The lines "name = value" of the training.
   * @param backendParameters The text of the back-end's parameter file (its values are named backend.name).
   */
  std::string describe(const MCSDAParameters& parameters, const std::string& backendParameters, std::uint32_t demonstrationsChecksum);

  /** The lines of a non-initialised training (no demonstrations). */
  std::string describeUninitialised(const MCSDAParameters& parameters, const std::string& backendParameters);

  /** The initialisation of a described training. */
  TrainingInit init(const std::string& description);

  /** The fingerprint that checkpoints carry: of the description and the seed. */
  std::uint64_t fingerprint(const std::string& description, std::uint64_t seed);

  /** Names of the values that differ between two descriptions. */
  std::vector<std::string> differing(const std::string& before, const std::string& now);

  /** The value of name in a description ("none" if it has none). */
  std::string value(const std::string& description, const std::string& name);
}
