/**
 * @file HeldOutSeedsTest.cpp
 *
 * --held-out of mcsda evaluate and mcsda match: a seed the registry lists as used is refused with
 * what it was used for (exit code 2), as is a bad registry; without --held-out the seed is played.
 */

#include "Unit/CommandTestSupport.h"
#include "Unit/ModifiedConfig.h"
#include <gtest/gtest.h>

namespace
{
  const std::string config = std::string(MCSDA_SOURCE_DIR) + "/Config";
}

TEST(HeldOutSeedsTest, EvaluateRefusesAUsedSeedNamingItsUse)
{
  std::string out, err;
  EXPECT_EQ(runCommand("evaluate", {"policy.cfg", "--held-out", "--seed", "1", "--matches", "2", "--config", config, "--quiet"}, out, err), CommandLine::badInput);
  EXPECT_NE(err.find("mcsda evaluate: --held-out: seed 1 is one of the seeds 1-100 used for collecting the demonstrations"), std::string::npos) << err;
  EXPECT_NE(err.find("the held-out seeds are 100001-100040"), std::string::npos) << err;
  EXPECT_EQ(runCommand("evaluate", {"policy.cfg", "--held-out", "--seed", "99999", "--matches", "2", "--config", config, "--quiet"}, out, err), CommandLine::badInput);
  EXPECT_NE(err.find("seed 100000"), std::string::npos) << "the series' later seeds are checked too: " << err;
}

TEST(HeldOutSeedsTest, MatchRefusesAUsedSeedOfASeries)
{
  std::string out, err;
  EXPECT_EQ(runCommand("match", {"--held-out", "--seed", "5019", "--matches", "3", "--config", config, "--quiet"}, out, err), CommandLine::badInput);
  EXPECT_NE(err.find("mcsda match: --held-out: seed 5019 is one of the seeds 5001-5020 used for the check against the other opponent style"), std::string::npos) << err;
}

TEST(HeldOutSeedsTest, ABadRegistryIsRefusedWithFileAndLine)
{
  ModifiedConfig modified;
  const int line = modified.set("Learning/seeds.cfg", "iterations", "-3");
  std::string out, err;
  EXPECT_EQ(runCommand("match", {"--held-out", "--seed", "100001", "--config", modified.directory(), "--quiet"}, out, err), CommandLine::badInput);
  EXPECT_NE(err.find("mcsda match: --held-out: " + modified.file("Learning/seeds.cfg") + ":" + std::to_string(line) + ": attribute 'training.iterations'"), std::string::npos) << err;
}
