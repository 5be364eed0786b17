/**
 * @file HeldOutSeedsTest.cpp
 *
 * --held-out of mcsda evaluate: a seed the registry lists as used is refused with what it was used
 * for (exit code 2), also a later seed of the series, as is a bad registry; held-out seeds pass
 * (mcsda match's: Tests/Unit/Rendering/MatchPolicyTest.cpp).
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
  EXPECT_EQ(runCommand("evaluate", {"policy.cfg", "--held-out", "--seed", "4999", "--matches", "3", "--config", config, "--quiet"}, out, err), CommandLine::badInput);
  EXPECT_NE(err.find("seed 5001 is one of the seeds 5001-5020"), std::string::npos) << "the series' later seeds are checked too: " << err;
  EXPECT_EQ(runCommand("evaluate", {"policy.cfg", "--held-out", "--seed", "100001", "--matches", "20", "--config", config, "--quiet"}, out, err), CommandLine::badInput);
  EXPECT_EQ(err.find("--held-out"), std::string::npos) << "held-out seeds pass (then the missing policy is refused): " << err;
}

TEST(HeldOutSeedsTest, ABadRegistryIsRefusedWithFileAndLine)
{
  ModifiedConfig modified;
  const int line = modified.set("Learning/seeds.cfg", "iterations", "-3");
  std::string out, err;
  EXPECT_EQ(runCommand("evaluate", {"policy.cfg", "--held-out", "--seed", "100001", "--config", modified.directory(), "--quiet"}, out, err), CommandLine::badInput);
  EXPECT_NE(err.find("mcsda evaluate: --held-out: " + modified.file("Learning/seeds.cfg") + ":" + std::to_string(line) + ": attribute 'training.iterations'"), std::string::npos) << err;
}
