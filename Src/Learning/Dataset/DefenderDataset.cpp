/**
 * @file Learning/Dataset/DefenderDataset.cpp
 */

#include "DefenderDataset.h"
#include "Tools/Messages.h"
#include "Platform/File.h"
#include "Tools/Streams/BinaryRecord.h"
#include <cmath>

namespace
{
  const std::string magic = "MCSDADAT";
}

std::string DefenderDataset::encode(const std::vector<DefenderSample>& samples)
{
  std::string bytes;
  BinaryWriter out(bytes);
  out.bytes(magic);
  out.u32(version);
  out.u64(samples.size());
  for(const DefenderSample& sample : samples)
  {
    for(const float value : sample.features.values())
      out.f32(value);
    out.u8(static_cast<std::uint8_t>(sample.action));
    out.u8(sample.source);
    out.u16(0);
    out.u32(sample.iteration);
  }
  out.crc32();
  return bytes;
}

std::vector<DefenderSample> DefenderDataset::decode(const std::string& bytes, const std::string& name)
{
  if(bytes.size() < headerSize + 4 || bytes.compare(0, magic.size(), magic) != 0)
    throw DatasetError(name, 0, "not an MCSDA dataset (no MCSDADAT header)");
  BinaryReader in(bytes.data(), bytes.size() - 4, "the dataset");
  in.bytes(magic.size());
  const std::uint32_t fileVersion = in.u32();
  if(fileVersion != version)
    throw DatasetError(name, magic.size(), "dataset format version " + std::to_string(fileVersion) + " is not supported (this is version " + std::to_string(version) + ")");
  const std::uint64_t count = in.u64();
  const std::uint64_t expected = headerSize + count * sampleSize + 4;
  if(count > (bytes.size() - headerSize) / sampleSize || bytes.size() != expected)
    throw DatasetError(name, bytes.size() < expected ? bytes.size() : expected, "the header announces " + std::to_string(count) + " samples (" + std::to_string(expected) + " bytes), the file has " + std::to_string(bytes.size()) + " bytes (truncated or appended to)");
  if(!endsWithCrc32(bytes.data(), bytes.size()))
    throw DatasetError(name, bytes.size() - 4, "checksum mismatch (corrupted)");
  std::vector<DefenderSample> samples(static_cast<std::size_t>(count));
  for(std::size_t i = 0; i < samples.size(); ++i)
  {
    float values[6];
    for(int f = 0; f < 6; ++f)
    {
      const std::size_t at = in.position();
      values[f] = in.f32();
      if(!std::isfinite(values[f]))
        throw DatasetError(name, at, "sample " + std::to_string(i) + ": feature " + std::to_string(f) + " is not a finite number");
    }
    DefenderSample& sample = samples[i];
    sample.features.robot = Vector2f(values[0], values[1]);
    sample.features.ball = Vector2f(values[2], values[3]);
    sample.features.ballVelocity = Vector2f(values[4], values[5]);
    const std::size_t actionAt = in.position();
    const std::uint8_t action = in.u8();
    const std::uint8_t source = in.u8();
    const std::uint16_t padding = in.u16();
    if(action >= DefenderAction::numOfActions)
      throw DatasetError(name, actionAt, "sample " + std::to_string(i) + ": action " + std::to_string(action) + " does not exist");
    if(source > DefenderSample::mcsda)
      throw DatasetError(name, actionAt + 1, "sample " + std::to_string(i) + ": source " + std::to_string(source) + " does not exist");
    if(padding != 0)
      throw DatasetError(name, actionAt + 2, "sample " + std::to_string(i) + ": padding " + std::to_string(padding) + " must be 0");
    sample.action = static_cast<DefenderAction::Action>(action);
    sample.source = static_cast<DefenderSample::Source>(source);
    sample.iteration = in.u32();
  }
  return samples;
}

void DefenderDataset::write(const std::string& path, const std::vector<DefenderSample>& samples)
{
  File::writeAtomically(path, encode(samples));
}

std::vector<DefenderSample> DefenderDataset::read(const std::string& path)
{
  std::string bytes;
  if(!File::readText(path, bytes))
    throw UnreadableFileError(path);
  return decode(bytes, path);
}
