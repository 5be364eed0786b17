/**
 * @file LargeFileCacheTest.cpp
 *
 * InMapFile parses a large file once while it stays as it is, and reads it anew when it changes:
 * a rewrite of the same size, a longer file, a file at another path.
 */

#include "Unit/TemporaryFolder.h"
#include "Tools/Streams/InStreams.h"
#include <gtest/gtest.h>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

namespace
{
  /** A .cfg file of more than 64 kB: value, then a long comment. */
  void writeLarge(const std::string& path, int value, std::size_t padding = 70000)
  {
    std::ofstream(path, std::ios::binary) << "value = " << value << ";\n// " << std::string(padding, 'x') << "\n";
  }

  int valueOf(const std::string& path)
  {
    InMapFile stream(path);
    EXPECT_TRUE(stream.exists()) << path;
    int value = 0;
    EXPECT_TRUE(stream.select("value"));
    stream >> value;
    return value;
  }
}

TEST(LargeFileCacheTest, AChangedFileIsReadAgain)
{
  const TemporaryFolder folder;
  const std::string file = folder.path("large.cfg");
  writeLarge(file, 1);
  EXPECT_EQ(valueOf(file), 1);
  EXPECT_EQ(valueOf(file), 1) << "the same file again";
  // The same size, a later modification time.
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  writeLarge(file, 2);
  EXPECT_EQ(valueOf(file), 2);
  writeLarge(file, 3, 80000);
  EXPECT_EQ(valueOf(file), 3) << "another size";
  const std::string other = folder.path("other.cfg");
  writeLarge(other, 4);
  EXPECT_EQ(valueOf(other), 4);
  EXPECT_EQ(valueOf(file), 3);
  std::filesystem::remove(file);
  InMapFile gone(file);
  EXPECT_FALSE(gone.exists());
}

TEST(LargeFileCacheTest, ErrorsNameTheFileThatWasRead)
{
  const TemporaryFolder folder;
  const std::string file = folder.path("bad.cfg");
  // A syntax error on line 2: it is found on every read (nothing was cached).
  std::ofstream(file, std::ios::binary) << "// " << std::string(70000, 'x') << "\nvalue = {;\n";
  for(int i = 0; i < 2; ++i)
    try
    {
      InMapFile stream(file);
      FAIL() << "no error";
    }
    catch(const ConfigError& error)
    {
      EXPECT_EQ(std::string(error.what()).rfind(file + ":2: ", 0), 0u) << error.what();
    }
}
