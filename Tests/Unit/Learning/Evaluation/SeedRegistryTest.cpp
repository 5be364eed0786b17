/**
 * @file SeedRegistryTest.cpp
 *
 * The seed registry (Config/Learning/seeds.cfg): a used seed is found and named with what it was
 * used for, a held-out one is not; a training's seed and its roll-in match seeds count as used;
 * the shipped held-out range is disjoint from everything used; a bad file gives file:line.
 */

#include "Learning/Evaluation/SeedRegistry.h"
#include "Learning/Training/RollIn.h"
#include "Simulation/World/RandomStreams.h"
#include "Tools/Messages.h"
#include "Tools/Streams/SimpleMap.h"
#include "Platform/File.h"
#include "Unit/TemporaryFolder.h"
#include <gtest/gtest.h>

namespace
{
  const std::string shipped = std::string(MCSDA_SOURCE_DIR) + "/Config/Learning/seeds.cfg";

  const std::string small = "used = [{use = \"collecting\"; first = 1; last = 100;}, {use = \"the opponent check\"; first = 5001; last = 5020;}];\n"
                            "training = {use = \"mcsda train\"; seeds = [1, 7]; iterations = 30;};\n"
                            "heldOut = {use = \"the report\"; first = 100001; last = 100040;};\n";

  SeedRegistry registry(const TemporaryFolder& folder, const std::string& text)
  {
    File::writeAtomically(folder.path("seeds.cfg"), text);
    return SeedRegistry::read(folder.path("seeds.cfg"));
  }

  /** What reading the text throws ("" if nothing). */
  std::string readError(const TemporaryFolder& folder, const std::string& text)
  {
    try
    {
      registry(folder, text);
    }
    catch(const ConfigError& error)
    {
      return error.what();
    }
    return "";
  }
}

TEST(SeedRegistryTest, AUsedSeedIsNamedWithItsUseAndHeldOutOnesAreNot)
{
  const TemporaryFolder folder;
  const SeedRegistry seeds = registry(folder, small);
  EXPECT_EQ(seeds.firstUsed({100001, 100020, 5003, 7}), "seed 5003 is one of the seeds 5001-5020 used for the opponent check");
  EXPECT_EQ(seeds.firstUsed({100}), "seed 100 is one of the seeds 1-100 used for collecting");
  EXPECT_EQ(seeds.firstUsed({100001, 100040, 101, 5000, 5021}), "");
  EXPECT_EQ(seeds.firstUsed({}), "");
  EXPECT_EQ(seeds.heldOutRange(), "100001-100040");
  EXPECT_EQ(seeds.heldOutUsed(), "");
}

TEST(SeedRegistryTest, TrainingSeedsAndTheirRollInMatchSeedsAreUsed)
{
  const TemporaryFolder folder;
  const SeedRegistry seeds = registry(folder, small);
  EXPECT_EQ(seeds.firstUsed({7}), "seed 7 is one of the seeds 1-100 used for collecting") << "the ranges first";
  const std::uint64_t rollIn = streamSeed(7, RandomStream::rollInMatch, {30});
  EXPECT_EQ(seeds.firstUsed({100002, rollIn}), "seed " + std::to_string(rollIn) + " is the roll-in match seed of iteration 30 of the training with seed 7 (mcsda train)");
  EXPECT_EQ(seeds.firstUsed({streamSeed(7, RandomStream::rollInMatch, {31})}), "") << "beyond the iterations stated";
  EXPECT_EQ(registry(folder, "used = [];\ntraining = {use = \"t\"; seeds = [200001]; iterations = 0;};\nheldOut = {use = \"h\"; first = 1; last = 2;};\n").firstUsed({200001}),
    "seed 200001 is a training seed (t)");
}

TEST(SeedRegistryTest, TheShippedHeldOutSeedsAreDisjointFromTheUsedOnes)
{
  const SeedRegistry seeds = SeedRegistry::read(shipped);
  EXPECT_EQ(seeds.heldOutUsed(), "");
  EXPECT_EQ(seeds.heldOutRange(), "100001-100040");
  EXPECT_NE(seeds.firstUsed({1}), "");
  EXPECT_NE(seeds.firstUsed({5001}), "");
  EXPECT_EQ(seeds.firstUsed({100001}), "");
  const TemporaryFolder folder;
  EXPECT_EQ(registry(folder, "used = [{use = \"x\"; first = 100040; last = 100050;}];\ntraining = {use = \"t\"; seeds = []; iterations = 0;};\nheldOut = {use = \"h\"; first = 100001; last = 100040;};\n")
              .heldOutUsed(),
    "the held-out seeds 100001-100040 overlap the seeds 100040-100050 used for x");
}

TEST(SeedRegistryTest, ABadFileGivesFileAndLine)
{
  const TemporaryFolder folder;
  const std::string file = folder.path("seeds.cfg");
  EXPECT_EQ(readError(folder, "used = [\n  {use = \"a\"; first = 1; last = 9;},\n  {use = \"b\"; first = 50;\n last = 40;},\n];\ntraining = {use = \"t\"; seeds = [1]; iterations = 3;};\n"
                              "heldOut = {use = \"h\"; first = 100001; last = 100040;};\n"),
    file + ":4: attribute 'used[1].last': 40 must be at least its first, 50");
  EXPECT_NE(readError(folder, "used = [];\ntraining = {use = \"t\"; seeds = [1]; iterations = -1;};\nheldOut = {use = \"h\"; first = 1; last = 2;};\n").find(file + ":2: attribute 'training.iterations'"),
    std::string::npos);
  EXPECT_NE(readError(folder, "used = [];\ntraining = {use = \"t\"; seeds = [1]; iterations = 3;};\nheldOut = {use = \"h\"; first = 1; last = 2;\n").find(file + ":"), std::string::npos);
  EXPECT_NE(readError(folder, "used = [];\ntraining = {use = \"t\"; seeds = [1]; iterations = 3;};\n").find("heldOut"), std::string::npos) << "a missing attribute is named";
  EXPECT_THROW(SeedRegistry::read(folder.path("none.cfg")), UnreadableFileError);
}
