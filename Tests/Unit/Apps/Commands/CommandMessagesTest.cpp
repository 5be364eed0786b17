/**
 * @file CommandMessagesTest.cpp
 *
 * What the commands say when something is wrong: every error line prefixed "mcsda COMMAND: ",
 * one wording for a file that cannot be read, offending tokens cut to a readable length; and where
 * their outputs go: --json - to stdout only, a device stays a device, a directory is refused.
 */

#include "Unit/Apps/Commands/ProgramSupport.h"
#include "Unit/CommandTestSupport.h"
#include "Unit/Platform/FileKinds.h"
#include "Unit/TemporaryFolder.h"
#include <gtest/gtest.h>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

namespace
{
  using FileKinds::isCharacterDevice;
  using FileKinds::namesIn;
  const std::string config = std::string(MCSDA_SOURCE_DIR) + "/Config";
  const std::string policy = config + "/Policies/mcsdaDefender.cfg";

  /** The error output of a command that must fail with the exit code. */
  std::string errorOf(const std::string& command, const std::vector<std::string>& arguments, int exitCode = CommandLine::badInput)
  {
    std::string out, err;
    EXPECT_EQ(runCommand(command, arguments, out, err), exitCode) << err;
    return err;
  }

  /** Every line of the text starts with the prefix. */
  void expectPrefixed(const std::string& text, const std::string& prefix)
  {
    EXPECT_FALSE(text.empty());
    std::istringstream lines(text);
    for(std::string line; std::getline(lines, line);)
      EXPECT_EQ(line.rfind(prefix, 0), 0u) << line;
  }

  /** Runs in the folder as the current one (a file named "-" would land there). */
  struct InFolder
  {
    explicit InFolder(const std::filesystem::path& folder) : previous(std::filesystem::current_path()) { std::filesystem::current_path(folder); }
    ~InFolder() { std::filesystem::current_path(previous); }
    std::filesystem::path previous;
  };
}

TEST(CommandMessagesTest, AMissingFileIsReportedInOneWording)
{
  const TemporaryFolder folder;
  const std::string missing = folder / "missing";
  const std::string reason = ": cannot read the file (No such file or directory)\n";
  EXPECT_EQ(errorOf("scene", {"check", missing}), "mcsda scene check: " + missing + reason);
  EXPECT_EQ(errorOf("collect", {"--scene", missing, "--config", config}), "mcsda collect: " + missing + reason);
  EXPECT_EQ(errorOf("policy", {"info", missing}), "mcsda policy info: " + missing + reason);
  EXPECT_EQ(errorOf("log", {"info", missing}), "mcsda log info: " + missing + reason);
  EXPECT_EQ(errorOf("learn", {missing}), "mcsda learn: " + missing + reason);
  EXPECT_EQ(errorOf("evaluate", {missing, "--config", config}), "mcsda evaluate: " + missing + reason);
  EXPECT_EQ(errorOf("train", {"--parameters", missing, "--config", config}), "mcsda train: " + missing + reason);
}

TEST(CommandMessagesTest, EveryErrorLineNamesTheCommand)
{
  const TemporaryFolder folder;
  std::ofstream(folder / "bad.cfg") << "name = \"x\";\nbogus = 1;\n";
  expectPrefixed(errorOf("policy", {"info", folder / "bad.cfg"}), "mcsda policy info: ");
  std::ofstream(folder / "bad.ros2") << "<Simulation>\n<Bodyy/>\n</Simulation>\n";
  expectPrefixed(errorOf("scene", {"check", folder / "bad.ros2"}), "mcsda scene check: ");
  expectPrefixed(errorOf("collect", {"--scene", folder / "bad.ros2", "--config", config}), "mcsda collect: ");
  std::ofstream(folder / "bad.dat") << "not a dataset";
  expectPrefixed(errorOf("learn", {folder / "bad.dat"}), "mcsda learn: ");
  std::ofstream(folder / "bad.log") << "not a log";
  expectPrefixed(errorOf("log", {"info", folder / "bad.log"}), "mcsda log info: ");
  expectPrefixed(errorOf("collect", {"--learner", "Nowhere", "--config", config}), "mcsda collect: ");
}

TEST(CommandMessagesTest, AHugeValueGivesAShortLine)
{
  const std::string huge(10'000'000, '7');
  for(const std::string& error : {errorOf("collect", {"--seed", huge + "x"}), errorOf("collect", {"--learner", huge, "--config", config}), errorOf("collect", {huge})})
  {
    EXPECT_LT(error.size(), 400u) << error.substr(0, 400);
    EXPECT_NE(error.find("… (1000000"), std::string::npos) << error.substr(0, 400);
  }
  testing::internal::CaptureStderr();
  EXPECT_EQ(CommandLine::execute({huge}), CommandLine::badInput);
  const std::string unknown = testing::internal::GetCapturedStderr();
  EXPECT_LT(unknown.size(), 400u) << unknown.substr(0, 400);
  const TemporaryFolder folder;
  std::ofstream(folder / "key.cfg") << "name = \"x\";\n"
                                    << std::string(10'000'000, 'k') << " = 1;\n";
  const std::string error = errorOf("policy", {"info", folder / "key.cfg"});
  EXPECT_LT(error.size(), 400u) << error.substr(0, 400);
  EXPECT_NE(error.find("mcsda policy info: " + folder / "key.cfg" + ":2: unknown attribute 'kkk"), std::string::npos) << error.substr(0, 400);
  expectPrefixed(error, "mcsda policy info: ");
}

TEST(CommandMessagesTest, JsonToStandardOutputWritesNoFile)
{
  const TemporaryFolder folder;
  const InFolder inside(folder.root());
  std::string out, err;
  ASSERT_EQ(runCommand("policy", {"info", policy, "--json", "-"}, out, err), CommandLine::done) << err;
  EXPECT_EQ(out.front(), '{');
  EXPECT_FALSE(std::filesystem::exists(folder / "-"));
  EXPECT_TRUE(std::filesystem::is_empty(folder.root()));
}

TEST(CommandMessagesTest, OutputsToDevicesAndFolders)
{
  const TemporaryFolder folder;
  const std::string null = folder / "null", full = folder / "full";
  if(mknod(null.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0 || mknod(full.c_str(), S_IFCHR | 0666, makedev(1, 7)) != 0) // as /dev/null and /dev/full
    GTEST_SKIP() << "mknod needs root";
  std::string out, err;
  ASSERT_EQ(runCommand("policy", {"info", policy, "--json", null}, out, err), CommandLine::done) << err;
  EXPECT_TRUE(isCharacterDevice(null));
  EXPECT_EQ(runCommand("policy", {"info", policy, "--json", full}, out, err), CommandLine::failed);
  EXPECT_EQ(err, "mcsda policy info: " + full + ": cannot write (No space left on device)\n");
  EXPECT_TRUE(isCharacterDevice(full));
  std::filesystem::create_directory(folder / "folder");
  EXPECT_EQ(runCommand("policy", {"info", policy, "--json", folder / "folder"}, out, err), CommandLine::failed);
  EXPECT_EQ(err, "mcsda policy info: " + folder / "folder" + ": cannot write there: it is a directory\n");
  EXPECT_TRUE(std::filesystem::is_empty(folder / "folder"));
  EXPECT_EQ(namesIn(folder.root()), (std::vector<std::string>{"folder", "full", "null"}));
}

TEST(CommandMessagesTest, MatchAndRenderSayItAlike)
{
  const TemporaryFolder folder;
  const std::string missing = folder / "missing";
  std::string out, err;
  EXPECT_EQ(ProgramSupport::run({"match", "--scene", missing, "--config", config}, folder.root().string(), out, err), CommandLine::badInput);
  EXPECT_EQ(err, "mcsda match: " + missing + ": cannot read the file (No such file or directory)\n");
  EXPECT_EQ(ProgramSupport::run({"render", missing}, folder.root().string(), out, err), CommandLine::badInput);
  EXPECT_EQ(err, "mcsda render: " + missing + ": cannot read the file (No such file or directory)\n");
  EXPECT_EQ(ProgramSupport::run({"match", "--seed", std::string(100'000, '7') + "x"}, folder.root().string(), out, err), CommandLine::badInput);
  EXPECT_LT(err.size(), 400u) << err.substr(0, 400);
}
