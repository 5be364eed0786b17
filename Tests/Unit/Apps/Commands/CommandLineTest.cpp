/**
 * @file CommandLineTest.cpp
 *
 * Tests of the command line as all commands share it: usage errors in one line naming the option
 * (exit code 2), --option=value, --help, --version, unknown scenarios and commands, and no
 * progress line into a file.
 */

#include "Unit/TemporaryFolder.h"
#include "Unit/CommandTestSupport.h"
#include <gtest/gtest.h>

namespace
{
  const std::string config = std::string(MCSDA_SOURCE_DIR) + "/Config";
}

TEST(CommandLineTest, AnUnknownOptionIsOneLineNamingItAndExitsWithTwo)
{
  std::string out, err;
  EXPECT_EQ(runCommand("collect", {"--bogus"}, out, err), CommandLine::badInput);
  EXPECT_EQ(err, "mcsda collect: unknown option --bogus (see mcsda collect --help)\n");
  EXPECT_EQ(out, "");
}

TEST(CommandLineTest, AValueOutOfRangeIsOneLineNamingTheOptionAndItsRange)
{
  std::string out, err;
  EXPECT_EQ(runCommand("collect", {"--threads", "100"}, out, err), CommandLine::badInput);
  EXPECT_EQ(err, "mcsda collect: --threads: 100 is not in [1, 64] (see mcsda collect --help)\n");
  EXPECT_EQ(runCommand("train", {"--seed=-1"}, out, err), CommandLine::badInput);
  EXPECT_EQ(err, "mcsda train: --seed: -1 is not >= 0 (see mcsda train --help)\n");
  EXPECT_EQ(runCommand("collect", {"--matches", "many"}, out, err), CommandLine::badInput);
  EXPECT_EQ(err.rfind("mcsda collect: --matches: ", 0), 0u) << err;
  EXPECT_EQ(runCommand("train", {"--log-every"}, out, err), CommandLine::badInput);
  EXPECT_EQ(err.rfind("mcsda train: --log-every: ", 0), 0u) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

TEST(CommandLineTest, ADurationBeyondADayIsRefusedNotCastAway)
{
  // 4294968 s would be 20 minutes after a cast of its milliseconds to 32 bits.
  std::string out, err;
  for(const char* command : {"collect", "evaluate"})
  {
    EXPECT_EQ(runCommand(command, {"--duration", "4294968"}, out, err), CommandLine::badInput) << command;
    EXPECT_EQ(err, std::string("mcsda ") + command + ": --duration: 4294968 is not in [1, 86400] (see mcsda " + command + " --help)\n");
  }
}

TEST(CommandLineTest, OptionEqualsValueIsAccepted)
{
  std::string out, err;
  ASSERT_EQ(runCommand("scenarios", {"--config=" + config}, out, err), 0) << err;
  EXPECT_NE(out.find("DirectAttack: "), std::string::npos) << out;
  EXPECT_EQ(runCommand("collect", {"--threads=0"}, out, err), CommandLine::badInput);
  EXPECT_EQ(err, "mcsda collect: --threads: 0 is not in [1, 64] (see mcsda collect --help)\n");
}

TEST(CommandLineTest, HelpListsTheOptionsWithRangesAndTheExitCodes)
{
  std::string out, err;
  ASSERT_EQ(runCommand("collect", {"--help"}, out, err), 0);
  EXPECT_EQ(err, "");
  for(const char* text : {"--threads T:in [1, 64]", "--learner SCENARIO", "--opponent SCENARIO", "--json FILE", "--duration S:in [1, 86400]",
        "Exit codes: 0 done, 1 failed, 2 bad usage or bad input"})
    EXPECT_NE(out.find(text), std::string::npos) << text << " in\n"
                                                 << out;
  ASSERT_EQ(CommandLine::execute({"--help"}), 0);
}

TEST(CommandLineTest, VersionIsPrinted)
{
  testing::internal::CaptureStdout();
  EXPECT_EQ(CommandLine::execute({"--version"}), 0);
  EXPECT_EQ(testing::internal::GetCapturedStdout(), CommandLine::version() + "\n");
  EXPECT_EQ(CommandLine::version().rfind("mcsda ", 0), 0u);
}

TEST(CommandLineTest, AnUnknownCommandOrNoneExitsWithTwo)
{
  testing::internal::CaptureStderr();
  EXPECT_EQ(CommandLine::execute({"frobnicate"}), CommandLine::badInput);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "mcsda: unknown command 'frobnicate' (mcsda --help lists the commands)\n");
  testing::internal::CaptureStderr();
  EXPECT_EQ(CommandLine::execute({}), CommandLine::badInput);
  EXPECT_NE(testing::internal::GetCapturedStderr().find("collect"), std::string::npos);
}

TEST(CommandLineTest, AnUnknownScenarioListsTheScenariosThereAre)
{
  std::string out, err;
  EXPECT_EQ(runCommand("collect", {"--opponent", "NoSuchStyle", "--config", config}, out, err), CommandLine::badInput);
  EXPECT_EQ(err, "mcsda collect: no scenario 'NoSuchStyle' in " + config + "/Scenarios (there are: DeepDefense, Default, DirectAttack, HighPress, MCSDA, PassingAttack)\n");
  EXPECT_EQ(runCommand("evaluate", {"some.cfg", "--learner=Nobody", "--config", config}, out, err), CommandLine::badInput);
  EXPECT_EQ(err, "mcsda evaluate: no scenario 'Nobody' in " + config + "/Scenarios (there are: DeepDefense, Default, DirectAttack, HighPress, MCSDA, PassingAttack)\n");
}

TEST(CommandLineTest, ScenariosListsOneLineEach)
{
  std::string out, err;
  ASSERT_EQ(runCommand("scenarios", {"--config", config}, out, err), 0) << err;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 6) << out;
  EXPECT_NE(out.find("\nDefault: "), std::string::npos) << out;
  EXPECT_NE(out.find("\nHighPress: 1 file instead of Default's (BehaviorControl/baselineDefenderCard.cfg)\n"), std::string::npos) << out;
  EXPECT_NE(out.find("\nMCSDA: 1 file instead of Default's (BehaviorControl/"), std::string::npos) << out;
}

TEST(CommandLineTest, NoProgressLineIntoAFile)
{
  // Captured, stderr is a file: the progress line must not be drawn there.
  const TemporaryFolder folder;
  std::string out, err;
  ASSERT_EQ(runCommand("collect", {"--matches", "2", "--duration", "4", "--out", folder.path("demos.dat"), "--config", config}, out, err), 0) << err;
  EXPECT_EQ(err, "");
  EXPECT_EQ(out.find('\r'), std::string::npos);
  EXPECT_NE(out.find(" from 2 matches of Default against DirectAttack"), std::string::npos) << out;
  EXPECT_NE(out.find(" wall on 2 threads\n"), std::string::npos) << out;
}
