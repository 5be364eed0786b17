/**
 * @file OutputTargetCommandTest.cpp
 *
 * The outputs of match and render (the program in a process of its own: they live in the
 * rendering library) as Platform/OutputFile.h decides: a link followed and kept, a FIFO or a device
 * written as it is, a directory refused, --json - to stdout only.
 */

#include "Unit/Apps/Commands/ProgramSupport.h"
#include "Unit/Platform/FifoReader.h"
#include "Unit/Platform/FileKinds.h"
#include "Unit/TemporaryFolder.h"
#include <gtest/gtest.h>
#include <filesystem>
#include <sys/stat.h>
#include <sys/sysmacros.h>

using namespace ProgramSupport;

namespace
{
  using FileKinds::isCharacterDevice;
  const std::string config = std::string(MCSDA_SOURCE_DIR) + "/Config";

  /** A short match's arguments with the extra ones. */
  std::vector<std::string> match(const std::vector<std::string>& extra)
  {
    std::vector<std::string> arguments = {"match", "--duration", "4", "--config", config, "--quiet"};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    return arguments;
  }

  /** Whether any name in the folder or below contains the part. */
  bool anyNameContains(const std::filesystem::path& folder, const std::string& part)
  {
    for(const auto& entry : std::filesystem::recursive_directory_iterator(folder))
      if(entry.path().filename().string().find(part) != std::string::npos)
        return true;
    return false;
  }
}

TEST(OutputTargetCommandTest, MatchLogThroughALink)
{
  const TemporaryFolder folder;
  std::filesystem::create_directory(folder / "logs");
  std::filesystem::create_symlink("logs/real.log", folder / "match.log");
  std::string out, err;
  ASSERT_EQ(run(match({"--log", "match.log"}), folder.root().string(), out, err), 0) << err;
  EXPECT_TRUE(std::filesystem::is_symlink(folder / "match.log"));
  EXPECT_EQ(contentOf(folder / "logs/real.log").substr(0, 8), "MCSDALOG");
  EXPECT_FALSE(anyNameContains(folder.root(), ".part"));
}

TEST(OutputTargetCommandTest, MatchLogIntoAFullDeviceFailsAndLeavesTheDevice)
{
  const TemporaryFolder folder;
  const std::string full = folder / "full";
  if(mknod(full.c_str(), S_IFCHR | 0666, makedev(1, 7)) != 0) // the numbers of /dev/full
    GTEST_SKIP() << "mknod needs root";
  std::string out, err;
  EXPECT_EQ(run(match({"--log", full}), folder.root().string(), out, err), 1) << err;
  EXPECT_EQ(err, "mcsda match: " + full + ": cannot write (No space left on device)\n");
  EXPECT_TRUE(isCharacterDevice(full));
}

TEST(OutputTargetCommandTest, MatchLogIntoADirectoryIsRefused)
{
  const TemporaryFolder folder;
  std::filesystem::create_directory(folder / "match.log");
  std::string out, err;
  EXPECT_EQ(run(match({"--log", "match.log"}), folder.root().string(), out, err), 1) << err;
  EXPECT_EQ(err, "mcsda match: match.log: cannot write there: it is a directory\n");
  EXPECT_TRUE(std::filesystem::is_empty(folder / "match.log"));
}

TEST(OutputTargetCommandTest, MatchJsonToStandardOutputWritesNoFile)
{
  const TemporaryFolder folder;
  std::string out, err;
  ASSERT_EQ(run(match({"--json", "-"}), folder.root().string(), out, err), 0) << err;
  EXPECT_EQ(out.substr(0, 1), "{");
  EXPECT_TRUE(std::filesystem::is_empty(folder.root()));
}

TEST(OutputTargetCommandTest, RenderPngIntoAFifoAndThroughALink)
{
  const TemporaryFolder folder;
  std::string out, err;
  ASSERT_EQ(run(match({"--log", "match.log"}), folder.root().string(), out, err), 0) << err;
  const std::vector<std::string> render = {"render", "match.log", "--png", "1", "--size", "64x48", "--quiet"};
  {
    FifoReader reader(folder / "fifo");
    std::vector<std::string> arguments = render;
    arguments.insert(arguments.end(), {"--out", "fifo"});
    ASSERT_EQ(run(arguments, folder.root().string(), out, err), 0) << err;
    EXPECT_EQ(reader.finish().substr(0, 4), "\x89PNG");
  }
  struct stat info;
  ASSERT_EQ(lstat((folder / "fifo").c_str(), &info), 0);
  EXPECT_TRUE(S_ISFIFO(info.st_mode));

  std::filesystem::create_directory(folder / "pictures");
  std::filesystem::create_symlink("pictures/still.png", folder / "still.png");
  std::vector<std::string> arguments = render;
  arguments.insert(arguments.end(), {"--out", "still.png"});
  ASSERT_EQ(run(arguments, folder.root().string(), out, err), 0) << err;
  EXPECT_TRUE(std::filesystem::is_symlink(folder / "still.png"));
  EXPECT_EQ(contentOf(folder / "pictures/still.png").substr(0, 4), "\x89PNG");
  EXPECT_FALSE(anyNameContains(folder.root(), ".part"));
}

TEST(OutputTargetCommandTest, MatchVideoIntoAFifoAndThroughALink)
{
  const TemporaryFolder folder;
  std::string out, err;
  {
    FifoReader reader(folder / "fifo");
    ASSERT_EQ(run(match({"--video", "fifo", "--size", "64x48"}), folder.root().string(), out, err), 0) << err;
    EXPECT_EQ(reader.finish().substr(4, 4), "ftyp");
  }
  std::filesystem::create_directory(folder / "videos");
  std::filesystem::create_symlink("videos/replay.mp4", folder / "replay.mp4");
  ASSERT_EQ(run(match({"--video", "replay.mp4", "--size", "64x48"}), folder.root().string(), out, err), 0) << err;
  EXPECT_TRUE(std::filesystem::is_symlink(folder / "replay.mp4"));
  EXPECT_EQ(contentOf(folder / "videos/replay.mp4").substr(4, 4), "ftyp");
  EXPECT_FALSE(anyNameContains(folder.root(), "partial"));
}
