/**
 * @file RenderingLibraryTest.cpp
 *
 * The rendering module is loaded only by the commands that render: a match without --video and
 * the overview of the commands (which lists render) leave it unloaded. This test binary links no
 * rendering, so a command that needed it would load it (or fail trying).
 */

#include "Apps/Commands/RenderingLibrary.h"
#include "Unit/CommandTestSupport.h"
#include <gtest/gtest.h>

TEST(RenderingLibraryTest, OnlyTheCommandsThatRenderLoadIt)
{
  const std::string config = std::string(MCSDA_SOURCE_DIR) + "/Config";
  std::string out, err;
  ASSERT_EQ(runCommand("match", {"--duration", "2", "--config", config, "--quiet"}, out, err), 0) << err;
  EXPECT_FALSE(RenderingLibrary::loaded()) << "mcsda match without --video loaded the rendering";
  testing::internal::CaptureStdout();
  EXPECT_EQ(CommandLine::execute({"--help"}), CommandLine::done);
  const std::string overview = testing::internal::GetCapturedStdout();
  EXPECT_NE(overview.find("render a match log into an H.264 MP4 replay"), std::string::npos) << overview;
  EXPECT_FALSE(RenderingLibrary::loaded()) << "the overview loaded the rendering";
}
