/**
 * @file DefenderDatasetTest.cpp
 *
 * Tests of the dataset file: round trip of every field, atomic writing, and each kind of bad
 * file with its message (not a dataset, version, truncation, checksum, bad values).
 */

#include "Learning/Dataset/DefenderDataset.h"
#include "Tools/Messages.h"
#include "Tools/Streams/Crc32.h"
#include "Unit/TemporaryFolder.h"
#include <gtest/gtest.h>
#include <cstring>
#include <filesystem>

namespace
{
  std::vector<DefenderSample> someSamples()
  {
    std::vector<DefenderSample> samples;
    for(int i = 0; i < 7; ++i)
    {
      DefenderSample sample;
      sample.features.robot = Vector2f(-3000.f + 10.f * i, 0.25f * i);
      sample.features.ball = Vector2f(100.f * i, -50.f);
      sample.features.ballVelocity = Vector2f(-1.5f, 300.f + i);
      sample.action = static_cast<DefenderAction::Action>(i % DefenderAction::numOfActions);
      sample.source = i % 2 ? DefenderSample::mcsda : DefenderSample::demonstration;
      sample.iteration = static_cast<std::uint32_t>(i * 100);
      samples.push_back(sample);
    }
    return samples;
  }

  std::string errorOf(const std::string& bytes)
  {
    try
    {
      DefenderDataset::decode(bytes, "d.dat");
    }
    catch(const DatasetError& error)
    {
      return error.what();
    }
    return "no error";
  }

  /** The bytes with the CRC recomputed (to reach the checks behind it). */
  std::string resealed(std::string bytes)
  {
    const std::uint32_t crc = Crc32::compute(bytes.data(), bytes.size() - 4);
    std::memcpy(&bytes[bytes.size() - 4], &crc, 4);
    return bytes;
  }
}

TEST(DefenderDatasetTest, RoundTripKeepsEveryField)
{
  const std::vector<DefenderSample> samples = someSamples();
  const std::string bytes = DefenderDataset::encode(samples);
  EXPECT_EQ(bytes.size(), DefenderDataset::headerSize + samples.size() * DefenderDataset::sampleSize + 4);
  const std::vector<DefenderSample> read = DefenderDataset::decode(bytes, "d.dat");
  ASSERT_EQ(read.size(), samples.size());
  for(std::size_t i = 0; i < samples.size(); ++i)
  {
    EXPECT_EQ(read[i].features.values(), samples[i].features.values());
    EXPECT_EQ(read[i].action, samples[i].action);
    EXPECT_EQ(read[i].source, samples[i].source);
    EXPECT_EQ(read[i].iteration, samples[i].iteration);
  }
  EXPECT_TRUE(DefenderDataset::decode(DefenderDataset::encode({}), "empty").empty());
}

TEST(DefenderDatasetTest, WrittenAtomicallyAndReadBack)
{
  const TemporaryFolder folder;
  const std::string path = folder.path("mcsdaDatasetTest.dat");
  DefenderDataset::write(path, someSamples());
  EXPECT_EQ(DefenderDataset::read(path).size(), 7u);
  EXPECT_THROW(DefenderDataset::write(folder.path("no/such/d.dat"), someSamples()), std::runtime_error);
  EXPECT_EQ(DefenderDataset::read(path).size(), 7u) << "a failed write of another file changes nothing";
  std::filesystem::remove(path);
  try
  {
    DefenderDataset::read(path);
    FAIL();
  }
  catch(const UnreadableFileError& error)
  {
    EXPECT_EQ(std::string(error.what()), path + ": cannot read the file (No such file or directory)");
  }
}

TEST(DefenderDatasetTest, BadFilesAreNamed)
{
  const std::string good = DefenderDataset::encode(someSamples());
  EXPECT_EQ(errorOf("hello"), "d.dat: byte 0: not an MCSDA dataset (no MCSDADAT header)");
  std::string future = good;
  future[8] = 2;
  EXPECT_EQ(errorOf(future), "d.dat: byte 8: dataset format version 2 is not supported (this is version 1)");
  EXPECT_EQ(errorOf(good.substr(0, good.size() - 5)).rfind("d.dat: byte ", 0), 0u);
  EXPECT_NE(errorOf(good.substr(0, good.size() - 5)).find("truncated"), std::string::npos);
  for(std::size_t cut = 0; cut < good.size(); cut += 7)
    EXPECT_NE(errorOf(good.substr(0, cut)), "no error") << cut;
  std::string flipped = good;
  flipped[40] ^= 0x10;
  EXPECT_EQ(errorOf(flipped), "d.dat: byte " + std::to_string(good.size() - 4) + ": checksum mismatch (corrupted)");
  std::string badAction = good;
  badAction[DefenderDataset::headerSize + 24] = 9;
  EXPECT_EQ(errorOf(resealed(badAction)), "d.dat: byte " + std::to_string(DefenderDataset::headerSize + 24) + ": sample 0: action 9 does not exist");
  std::string notFinite = good;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&notFinite[DefenderDataset::headerSize + DefenderDataset::sampleSize + 8], &nan, 4);
  EXPECT_EQ(errorOf(resealed(notFinite)), "d.dat: byte " + std::to_string(DefenderDataset::headerSize + DefenderDataset::sampleSize + 8) + ": sample 1: feature 2 is not a finite number");
}

TEST(DefenderDatasetTest, PaddingMustBeZero)
{
  const std::string good = DefenderDataset::encode(someSamples());
  for(const std::size_t byte : {26, 27})
  {
    std::string padded = good;
    const std::size_t at = DefenderDataset::headerSize + DefenderDataset::sampleSize + byte; // sample 1's u16 after action and source
    padded[at] = 1;
    const std::string padding = byte == 26 ? "1" : "256";
    EXPECT_EQ(errorOf(resealed(padded)), "d.dat: byte " + std::to_string(DefenderDataset::headerSize + DefenderDataset::sampleSize + 26) + ": sample 1: padding " + padding + " must be 0");
  }
}
