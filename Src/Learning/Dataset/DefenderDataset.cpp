/**
 * @file Learning/Dataset/DefenderDataset.cpp
 */

#include "DefenderDataset.h"
#include "Platform/File.h"
#include "Simulation/Match/MatchLogCrc.h"
#include <cmath>
#include <cstring>

namespace
{
  const char magic[8] = {'M', 'C', 'S', 'D', 'A', 'D', 'A', 'T'};

  template<typename T> void put(std::string& out, T value)
  {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T)); // the host is little-endian (x86-64, ARM)
    out.append(reinterpret_cast<const char*>(bytes), sizeof(T));
  }

  template<typename T> T get(const std::string& in, std::size_t offset)
  {
    T value;
    std::memcpy(&value, in.data() + offset, sizeof(T));
    return value;
  }

  [[noreturn]] void fail(const std::string& name, std::size_t offset, const std::string& message)
  {
    throw DatasetError(name + ": byte " + std::to_string(offset) + ": " + message);
  }
}

std::string DefenderDataset::encode(const std::vector<DefenderSample>& samples)
{
  std::string out(magic, sizeof(magic));
  put<std::uint32_t>(out, version);
  put<std::uint64_t>(out, samples.size());
  for(const DefenderSample& sample : samples)
  {
    for(const float value : sample.features.values())
      put<float>(out, value);
    put<std::uint8_t>(out, static_cast<std::uint8_t>(sample.action));
    put<std::uint8_t>(out, sample.source);
    put<std::uint16_t>(out, 0);
    put<std::uint32_t>(out, sample.iteration);
  }
  put<std::uint32_t>(out, MatchLogCrc::compute(out.data(), out.size()));
  return out;
}

std::vector<DefenderSample> DefenderDataset::decode(const std::string& bytes, const std::string& name)
{
  if(bytes.size() < headerSize + 4 || std::memcmp(bytes.data(), magic, sizeof(magic)) != 0)
    fail(name, 0, "not an MCSDA dataset (no MCSDADAT header)");
  const std::uint32_t fileVersion = get<std::uint32_t>(bytes, 8);
  if(fileVersion != version)
    fail(name, 8, "dataset format version " + std::to_string(fileVersion) + " is not supported (this is version " + std::to_string(version) + ")");
  const std::uint64_t count = get<std::uint64_t>(bytes, 12);
  const std::uint64_t expected = headerSize + count * sampleSize + 4;
  if(count > (bytes.size() - headerSize) / sampleSize || bytes.size() != expected)
    fail(name, bytes.size() < expected ? bytes.size() : expected, "the header announces " + std::to_string(count) + " samples (" + std::to_string(expected) + " bytes), the file has " + std::to_string(bytes.size()) + " bytes (truncated or appended to)");
  const std::uint32_t stored = get<std::uint32_t>(bytes, bytes.size() - 4);
  if(stored != MatchLogCrc::compute(bytes.data(), bytes.size() - 4))
    fail(name, bytes.size() - 4, "checksum mismatch (corrupted)");
  std::vector<DefenderSample> samples(static_cast<std::size_t>(count));
  for(std::size_t i = 0; i < samples.size(); ++i)
  {
    const std::size_t at = headerSize + i * sampleSize;
    float values[6];
    for(int f = 0; f < 6; ++f)
    {
      values[f] = get<float>(bytes, at + 4 * f);
      if(!std::isfinite(values[f]))
        fail(name, at + 4 * f, "sample " + std::to_string(i) + ": feature " + std::to_string(f) + " is not a finite number");
    }
    DefenderSample& sample = samples[i];
    sample.features.robot = Vector2f(values[0], values[1]);
    sample.features.ball = Vector2f(values[2], values[3]);
    sample.features.ballVelocity = Vector2f(values[4], values[5]);
    const std::uint8_t action = get<std::uint8_t>(bytes, at + 24);
    const std::uint8_t source = get<std::uint8_t>(bytes, at + 25);
    if(action >= DefenderAction::numOfActions)
      fail(name, at + 24, "sample " + std::to_string(i) + ": action " + std::to_string(action) + " does not exist");
    if(source > DefenderSample::mcsda)
      fail(name, at + 25, "sample " + std::to_string(i) + ": source " + std::to_string(source) + " does not exist");
    sample.action = static_cast<DefenderAction::Action>(action);
    sample.source = static_cast<DefenderSample::Source>(source);
    sample.iteration = get<std::uint32_t>(bytes, at + 28);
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
    throw DatasetError(path + ": byte 0: cannot read the file");
  return decode(bytes, path);
}
