/**
 * @file Learning/Training/TrainerCheckpoint.cpp
 */

#include "TrainerCheckpoint.h"
#include "Platform/File.h"
#include "Simulation/Match/MatchLogCrc.h"
#include "Tools/Streams/InStreams.h"
#include "Tools/Streams/OutStreams.h"
#include <cmath>
#include <cstring>

namespace
{
  const char magic[8] = {'M', 'C', 'S', 'D', 'A', 'C', 'K', 'P'};

  template<typename T> void put(std::string& out, T value)
  {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T)); // the host is little-endian (x86-64, ARM)
    out.append(bytes, sizeof(T));
  }

  [[noreturn]] void fail(const std::string& name, std::size_t offset, const std::string& message)
  {
    throw DatasetError(name + ": byte " + std::to_string(offset) + ": " + message);
  }

  /** Reads the file front to back; every read past the end is a "truncated" error. */
  class Reader
  {
  public:
    Reader(const std::string& bytes, const std::string& name) : bytes(bytes), name(name) {}

    template<typename T> T get(const char* what)
    {
      T value;
      std::memcpy(&value, take(sizeof(T), what), sizeof(T));
      return value;
    }

    std::string text(std::size_t size, const char* what) { return std::string(take(size, what), size); }

    std::size_t offset = 0;

  private:
    const char* take(std::size_t size, const char* what)
    {
      if(size > bytes.size() - 4 - offset)
        fail(name, offset, std::string("truncated in the ") + what);
      const char* at = bytes.data() + offset;
      offset += size;
      return at;
    }

    const std::string& bytes;
    const std::string& name;
  };
}

std::string TrainerCheckpointFile::encode(const TrainerCheckpoint& checkpoint)
{
  std::string out(magic, sizeof(magic));
  put<std::uint32_t>(out, version);
  put<std::uint64_t>(out, checkpoint.fingerprint);
  put<std::uint64_t>(out, checkpoint.seed);
  put<std::uint32_t>(out, static_cast<std::uint32_t>(checkpoint.iteration));
  put<std::uint32_t>(out, static_cast<std::uint32_t>(checkpoint.meanValues.size()));
  for(const float value : checkpoint.meanValues)
    put<float>(out, value);
  OutMapString policy;
  policy << checkpoint.policy;
  const std::string policyText = policy.text();
  put<std::uint32_t>(out, static_cast<std::uint32_t>(policyText.size()));
  out += policyText;
  const std::string dataset = DefenderDataset::encode(checkpoint.dataset);
  put<std::uint64_t>(out, dataset.size());
  out += dataset;
  put<std::uint32_t>(out, MatchLogCrc::compute(out.data(), out.size()));
  return out;
}

TrainerCheckpoint TrainerCheckpointFile::decode(const std::string& bytes, const std::string& name)
{
  if(bytes.size() < sizeof(magic) + 4 + 4 || std::memcmp(bytes.data(), magic, sizeof(magic)) != 0)
    fail(name, 0, "not an MCSDA training checkpoint (no MCSDACKP header)");
  std::uint32_t stored;
  std::memcpy(&stored, bytes.data() + bytes.size() - 4, 4);
  Reader in(bytes, name);
  in.offset = sizeof(magic);
  const std::uint32_t fileVersion = in.get<std::uint32_t>("version");
  if(fileVersion != version)
    fail(name, 8, "checkpoint format version " + std::to_string(fileVersion) + " is not supported (this is version " + std::to_string(version) + ")");
  if(stored != MatchLogCrc::compute(bytes.data(), bytes.size() - 4))
    fail(name, bytes.size() - 4, "checksum mismatch (corrupted or truncated)");

  TrainerCheckpoint checkpoint;
  checkpoint.fingerprint = in.get<std::uint64_t>("fingerprint");
  checkpoint.seed = in.get<std::uint64_t>("seed");
  checkpoint.iteration = static_cast<int>(in.get<std::uint32_t>("iteration"));
  const std::uint32_t values = in.get<std::uint32_t>("value count");
  if(values != static_cast<std::uint32_t>(checkpoint.iteration))
    fail(name, in.offset - 4, std::to_string(values) + " mean values for " + std::to_string(checkpoint.iteration) + " iterations");
  for(std::uint32_t i = 0; i < values; ++i)
    checkpoint.meanValues.push_back(in.get<float>("mean values"));
  const std::size_t policyAt = in.offset;
  const std::string policyText = in.text(in.get<std::uint32_t>("policy length"), "policy");
  try
  {
    InMapString policy(policyText, name + " (policy at byte " + std::to_string(policyAt) + ")");
    policy >> checkpoint.policy;
  }
  catch(const ConfigError& error)
  {
    fail(name, policyAt, std::string("malformed policy: ") + error.what());
  }
  const std::string problem = checkpoint.policy.check();
  if(!problem.empty())
    fail(name, policyAt, "invalid policy: " + problem);
  const std::size_t datasetAt = in.offset;
  const std::uint64_t datasetSize = in.get<std::uint64_t>("dataset length");
  if(datasetSize > bytes.size())
    fail(name, datasetAt, "truncated in the dataset");
  checkpoint.dataset = DefenderDataset::decode(in.text(static_cast<std::size_t>(datasetSize), "dataset"), name + " (dataset at byte " + std::to_string(datasetAt + 8) + ")");
  if(in.offset != bytes.size() - 4)
    fail(name, in.offset, "unexpected bytes after the dataset");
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
    throw DatasetError(path + ": byte 0: cannot read the file");
  return decode(bytes, path);
}
