/**
 * @file OutputFileTest.cpp
 *
 * How an output reaches its target (Platform/OutputFile.h), through File::writeAtomically as every
 * writer of a whole file uses it: a file is replaced, a link followed and kept, a device or FIFO
 * written as it is, a directory refused; a temporary is never left behind.
 */

#include "Unit/Platform/FifoReader.h"
#include "Unit/Platform/FileKinds.h"
#include "Unit/TemporaryFolder.h"
#include "Platform/File.h"
#include "Platform/OutputFile.h"
#include <gtest/gtest.h>
#include <algorithm>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

namespace
{
  using FileKinds::isLink;
  using FileKinds::isCharacterDevice;
  using FileKinds::namesIn;
  std::string contentOf(const std::string& path)
  {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  void put(const std::string& path, const std::string& content)
  {
    std::ofstream(path, std::ios::binary) << content;
  }

  std::string errorOf(const std::string& path, const std::string& content)
  {
    try
    {
      File::writeAtomically(path, content);
    }
    catch(const std::runtime_error& error)
    {
      return error.what();
    }
    return "";
  }
}

TEST(OutputFileTest, ANewFileAndAnOldOneAreWrittenWholeWithNoTemporaryLeft)
{
  const TemporaryFolder folder;
  File::writeAtomically(folder / "new.cfg", "new");
  put(folder / "old.cfg", "old");
  File::writeAtomically(folder / "old.cfg", "replaced");
  EXPECT_EQ(contentOf(folder / "new.cfg"), "new");
  EXPECT_EQ(contentOf(folder / "old.cfg"), "replaced");
  EXPECT_EQ(namesIn(folder.root()), (std::vector<std::string>{"new.cfg", "old.cfg"}));
}

TEST(OutputFileTest, ALinkIsFollowedAndKept)
{
  const TemporaryFolder folder;
  std::filesystem::create_directory(folder / "other");
  put(folder / "other/target.cfg", "old");
  std::filesystem::create_symlink("other/target.cfg", folder / "relative.cfg"); // relative to the link's folder
  File::writeAtomically(folder / "relative.cfg", "through the link");
  EXPECT_TRUE(isLink(folder / "relative.cfg"));
  EXPECT_EQ(contentOf(folder / "other/target.cfg"), "through the link");
  EXPECT_EQ(namesIn(folder / "other"), std::vector<std::string>{"target.cfg"});

  std::filesystem::create_symlink(folder / "relative.cfg", folder / "chain.cfg"); // a link to the link
  File::writeAtomically(folder / "chain.cfg", "through two links");
  EXPECT_TRUE(isLink(folder / "chain.cfg"));
  EXPECT_TRUE(isLink(folder / "relative.cfg"));
  EXPECT_EQ(contentOf(folder / "other/target.cfg"), "through two links");
}

TEST(OutputFileTest, ADanglingLinkGetsItsTargetCreated)
{
  const TemporaryFolder folder;
  std::filesystem::create_symlink("made.cfg", folder / "dangling.cfg");
  File::writeAtomically(folder / "dangling.cfg", "made");
  EXPECT_TRUE(isLink(folder / "dangling.cfg"));
  EXPECT_EQ(contentOf(folder / "made.cfg"), "made");
}

TEST(OutputFileTest, ADirectoryAndALoopOfLinksAreRefused)
{
  const TemporaryFolder folder;
  std::filesystem::create_directory(folder / "folder");
  EXPECT_EQ(errorOf(folder / "folder", "x"), folder / "folder" + ": cannot write there: it is a directory");
  std::filesystem::create_directory_symlink("folder", folder / "toFolder");
  EXPECT_EQ(errorOf(folder / "toFolder", "x"), folder / "toFolder" + ": cannot write there: it is a directory");
  std::filesystem::create_symlink("b", folder / "a");
  std::filesystem::create_symlink("a", folder / "b");
  EXPECT_NE(errorOf(folder / "a", "x").find("symbolic links in a row"), std::string::npos);
  EXPECT_TRUE(std::filesystem::is_directory(folder / "folder"));
  EXPECT_EQ(namesIn(folder.root()), (std::vector<std::string>{"a", "b", "folder", "toFolder"}));
}

TEST(OutputFileTest, AFifoIsWrittenAsItIs)
{
  const TemporaryFolder folder;
  const std::string fifo = folder / "fifo";
  FifoReader reader(fifo);
  File::writeAtomically(fifo, "through the FIFO");
  EXPECT_EQ(reader.finish(), "through the FIFO");
  struct stat info;
  ASSERT_EQ(lstat(fifo.c_str(), &info), 0);
  EXPECT_TRUE(S_ISFIFO(info.st_mode));
  EXPECT_EQ(namesIn(folder.root()), std::vector<std::string>{"fifo"});
}

// Device nodes of their own in the test folder, not /dev/null and /dev/full themselves: a writer that
// replaced them would break the machine.
TEST(OutputFileTest, DevicesAreWrittenAsTheyAreAndStayDevices)
{
  const TemporaryFolder folder;
  const std::string null = folder / "null", full = folder / "full";
  if(mknod(null.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0 || mknod(full.c_str(), S_IFCHR | 0666, makedev(1, 7)) != 0) // as /dev/null and /dev/full
    GTEST_SKIP() << "mknod needs root";
  File::writeAtomically(null, "gone");
  EXPECT_TRUE(isCharacterDevice(null));
  EXPECT_EQ(errorOf(full, "x"), full + ": cannot write (No space left on device)");
  EXPECT_TRUE(isCharacterDevice(full));
  std::filesystem::create_symlink("null", folder / "toNull");
  File::writeAtomically(folder / "toNull", "gone");
  EXPECT_TRUE(isCharacterDevice(null));
  EXPECT_EQ(namesIn(folder.root()), (std::vector<std::string>{"full", "null", "toNull"}));
}

TEST(OutputFileTest, AnOutputNotCommittedLeavesTheOldFile)
{
  const TemporaryFolder folder;
  put(folder / "kept.cfg", "old");
  {
    OutputFile file(folder / "kept.cfg", ".part");
    EXPECT_EQ(file.writtenPath(), folder / "kept.cfg.part");
    file.write("half");
  }
  EXPECT_EQ(contentOf(folder / "kept.cfg"), "old");
  EXPECT_EQ(namesIn(folder.root()), std::vector<std::string>{"kept.cfg"});
}

TEST(OutputFileTest, RegisteredTemporariesAreRemovedAsBySignal)
{
  const TemporaryFolder folder;
  OutputFile file(folder / "out.cfg", ".part");
  file.write("half");
  OutputTemporaries::remove();
  EXPECT_EQ(namesIn(folder.root()), std::vector<std::string>{});
}
