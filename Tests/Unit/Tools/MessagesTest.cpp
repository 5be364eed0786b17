/**
 * @file MessagesTest.cpp
 *
 * The shared wordings (Tools/Messages.h): a file that cannot be read, tokens cut to a readable length.
 */

#include "Unit/TemporaryFolder.h"
#include "Tools/Messages.h"
#include <gtest/gtest.h>

TEST(MessagesTest, ShortTokensStayWhole)
{
  EXPECT_EQ(Messages::cut("seed"), "seed");
  EXPECT_EQ(Messages::cut(std::string(Messages::tokenLimit, 'x')), std::string(Messages::tokenLimit, 'x'));
}

TEST(MessagesTest, LongTokensAreCutWithTheirSize)
{
  EXPECT_EQ(Messages::cut(std::string(10'000'000, 'k')), std::string(80, 'k') + "… (10000000 bytes)");
  // Never inside a UTF-8 character: "ä" is two bytes, the 80th byte would split one.
  std::string umlauts = "x";
  for(int i = 0; i < 60; ++i)
    umlauts += "ä";
  EXPECT_EQ(Messages::cut(umlauts), umlauts.substr(0, 79) + "… (121 bytes)");
}

TEST(MessagesTest, EveryLongWordOfALineIsCut)
{
  const std::string key(1'000'000, 'k');
  EXPECT_EQ(Messages::cutWords("a.cfg:1: unknown attribute '" + key + "' (expected one of x, y)"),
    "a.cfg:1: unknown attribute '" + std::string(80, 'k') + "… (1000000 bytes)' (expected one of x, y)");
  EXPECT_EQ(Messages::cutWords("  two  spaces stay "), "  two  spaces stay ");
  const std::string path = "/a/long/path/" + std::string(200, 'p') + ".cfg:3:";
  EXPECT_EQ(Messages::cutWords(path + " bad"), path + " bad"); // up to wordLimit: whole
}

TEST(MessagesTest, AnUnreadableFileSaysWhy)
{
  const TemporaryFolder folder;
  EXPECT_EQ(Messages::unreadable(folder / "missing.cfg"), folder / "missing.cfg" + ": cannot read the file (No such file or directory)");
  EXPECT_EQ(Messages::unreadable(folder.root().string()), folder.root().string() + ": cannot read the file (Is a directory)");
  EXPECT_EQ(std::string(UnreadableFileError(folder / "missing.cfg").what()), Messages::unreadable(folder / "missing.cfg"));
}
