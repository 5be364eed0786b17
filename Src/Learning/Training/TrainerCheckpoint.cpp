/**
 * @file Learning/Training/TrainerCheckpoint.cpp
 */

#include "TrainerCheckpoint.h"
#include "Tools/Messages.h"
#include "Platform/File.h"
#include "Tools/Streams/BinaryRecord.h"
#include "Tools/Streams/InStreams.h"
#include "Tools/Streams/OutStreams.h"
#include <cmath>

namespace
{
  const std::string magic = "MCSDACKP";

  /** The fields after the version, which the CRC has been checked to cover. */
  void decodeFields(BinaryReader& in, const std::string& name, TrainerCheckpoint& checkpoint)
  {
    checkpoint.fingerprint = in.reading("the fingerprint").u64();
    checkpoint.seed = in.reading("the seed").u64();
    const std::uint32_t iteration = in.reading("the iteration").u32();
    if(iteration > static_cast<std::uint32_t>(TrainerCheckpointFile::maxIterations))
      throw DatasetError(name, in.position() - 4, "the iteration count " + std::to_string(iteration) + " must be at most " + std::to_string(TrainerCheckpointFile::maxIterations));
    checkpoint.iteration = static_cast<int>(iteration);
    checkpoint.description = in.bytes(in.reading("the description").u32());
    const std::uint32_t values = in.reading("the value count").u32();
    if(values != iteration)
      throw DatasetError(name, in.position() - 4, "the count of mean values " + std::to_string(values) + " must be the iteration count, " + std::to_string(iteration));
    in.part = "the mean values";
    for(std::uint32_t i = 0; i < values; ++i)
    {
      const float value = in.f32();
      if(!std::isfinite(value))
        throw DatasetError(name, in.position() - 4, "the mean value of iteration " + std::to_string(i + 1) + " (" + std::to_string(value) + ") must be finite");
      checkpoint.meanValues.push_back(value);
    }
    const std::size_t policyAt = in.position();
    const std::string policyText = in.bytes(in.reading("the policy").u32());
    try
    {
      InMapString policy(policyText, name + " (policy at byte " + std::to_string(policyAt) + ")");
      policy >> checkpoint.policy;
    }
    catch(const ConfigError& error)
    {
      throw DatasetError(name, policyAt, std::string("malformed policy: ") + error.what());
    }
    const std::string problem = checkpoint.policy.check();
    if(!problem.empty())
      throw DatasetError(name, policyAt, "invalid policy: " + problem);
    if(checkpoint.policy.iteration != checkpoint.iteration)
      throw DatasetError(name, policyAt, "the policy's iteration " + std::to_string(checkpoint.policy.iteration) + " must be the checkpoint's, " + std::to_string(iteration));
    const std::size_t datasetAt = in.position();
    const std::uint64_t datasetSize = in.reading("the dataset").u64();
    checkpoint.dataset = DefenderDataset::decode(in.bytes(static_cast<std::size_t>(datasetSize)), name + " (dataset at byte " + std::to_string(datasetAt + 8) + ")");
    for(std::size_t i = 0; i < checkpoint.dataset.size(); ++i)
      if(checkpoint.dataset[i].iteration > iteration)
        throw DatasetError(name, datasetAt + 8, "sample " + std::to_string(i) + "'s iteration " + std::to_string(checkpoint.dataset[i].iteration) + " must be at most the checkpoint's, " + std::to_string(iteration));
    in.finish();
  }
}

std::string TrainerCheckpointFile::encode(const TrainerCheckpoint& checkpoint)
{
  std::string bytes;
  BinaryWriter out(bytes);
  out.bytes(magic);
  out.u32(version);
  out.u64(checkpoint.fingerprint);
  out.u64(checkpoint.seed);
  out.u32(static_cast<std::uint32_t>(checkpoint.iteration));
  out.u32(static_cast<std::uint32_t>(checkpoint.description.size()));
  out.bytes(checkpoint.description);
  out.u32(static_cast<std::uint32_t>(checkpoint.meanValues.size()));
  for(const float value : checkpoint.meanValues)
    out.f32(value);
  OutMapString policy;
  policy << checkpoint.policy;
  const std::string policyText = policy.text();
  out.u32(static_cast<std::uint32_t>(policyText.size()));
  out.bytes(policyText);
  const std::string dataset = DefenderDataset::encode(checkpoint.dataset);
  out.u64(dataset.size());
  out.bytes(dataset);
  out.crc32();
  return bytes;
}

TrainerCheckpoint TrainerCheckpointFile::decode(const std::string& bytes, const std::string& name)
{
  if(bytes.size() < magic.size() + 4 + 4 || bytes.compare(0, magic.size(), magic) != 0)
    throw DatasetError(name, 0, "not an MCSDA training checkpoint (no MCSDACKP header)");
  BinaryReader in(bytes.data(), bytes.size() - 4, "the checkpoint (" + std::to_string(bytes.size()) + " bytes)");
  in.bytes(magic.size());
  const std::uint32_t fileVersion = in.u32();
  if(fileVersion != version)
    throw DatasetError(name, magic.size(), "checkpoint format version " + std::to_string(fileVersion) + " is not supported (this is version " + std::to_string(version) + ")");
  if(!endsWithCrc32(bytes.data(), bytes.size()))
    throw DatasetError(name, bytes.size() - 4, "checksum mismatch (corrupted or truncated)");
  TrainerCheckpoint checkpoint;
  try
  {
    decodeFields(in, name, checkpoint);
  }
  catch(const BinaryReadError& error)
  {
    throw DatasetError(name, error.offset, error.what());
  }
  return checkpoint;
}

void TrainerCheckpointFile::write(const std::string& path, const TrainerCheckpoint& checkpoint)
{
  File::writeAtomically(path, encode(checkpoint));
}

TrainerCheckpoint TrainerCheckpointFile::read(const std::string& path)
{
  std::string bytes;
  if(!File::readText(path, bytes))
    throw UnreadableFileError(path);
  return decode(bytes, path);
}
