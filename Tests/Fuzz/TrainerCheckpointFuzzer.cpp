/**
 * @file TrainerCheckpointFuzzer.cpp
 *
 * libFuzzer target for the trainer's checkpoint file (TrainerCheckpointFile::decode): the input
 * is the file's bytes, decoded as they are and again with the CRC-32 at their end made to
 * match; a checkpoint that decodes has its policy checked and followed. A DatasetError or a
 * ConfigError (the policy inside) is the expected answer to bad input; anything else that
 * escapes, a crash, a sanitizer report, a hang or a blow-up of memory is a finding. Built and
 * run by Make/fuzz.
 */

#include "FuzzInput.h"
#include "Learning/Training/TrainerCheckpoint.h"
#include "Tools/Streams/SimpleMap.h"

namespace
{
  void decode(const std::string& bytes)
  {
    try
    {
      const TrainerCheckpoint checkpoint = TrainerCheckpointFile::decode(bytes, "fuzz.ckp");
      const std::string problem = checkpoint.policy.check();
      if(problem.empty() && !checkpoint.dataset.empty())
        checkpoint.policy.decide(checkpoint.dataset.front().features, Vector2f(-4500.f, 0.f) /* any goal exercises the goal-line features */);
      FuzzInput::report("checkpoint: iteration " + std::to_string(checkpoint.iteration) + ", " + std::to_string(checkpoint.dataset.size()) + " samples, policy " + (problem.empty() ? "valid" : problem));
    }
    catch(const DatasetError& error)
    {
      FuzzInput::report(std::string("DatasetError: ") + error.what());
    }
    catch(const ConfigError& error)
    {
      FuzzInput::report(std::string("ConfigError: ") + error.what());
    }
  }
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  FuzzInput::asItIsAndSealed(data, size, decode, FuzzInput::withFileCrc32);
  return 0;
}
