/**
 * @file SceneCommandTest.cpp
 *
 * Tests of mcsda scene check|info on the test scenes.
 */

#include "Apps/Commands/CommandLine.h"
#include <gtest/gtest.h>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace
{
  int runScene(const std::vector<std::string>& arguments, std::string& out, std::string& err)
  {
    for(const CommandLine::Command* command : CommandLine::commands())
      if(!std::strcmp(command->name, "scene"))
      {
        testing::internal::CaptureStdout();
        testing::internal::CaptureStderr();
        const int result = command->run(arguments);
        out = testing::internal::GetCapturedStdout();
        err = testing::internal::GetCapturedStderr();
        return result;
      }
    ADD_FAILURE() << "no scene command";
    return -1;
  }
}

TEST(SceneCommandTest, CheckAcceptsTheTestScene)
{
  std::string out, err;
  EXPECT_EQ(runScene({"check", MCSDA_SOURCE_DIR "/Tests/Data/Scenes/TwoRobots.ros2"}, out, err), 0);
  EXPECT_NE(out.find("TwoRobots.ros2: ok"), std::string::npos) << out;
  EXPECT_EQ(err, "");
}

TEST(SceneCommandTest, InfoSummarisesTheScene)
{
  std::string out, err;
  EXPECT_EQ(runScene({"info", MCSDA_SOURCE_DIR "/Tests/Data/Scenes/TwoRobots.ros2"}, out, err), 0);
  EXPECT_NE(out.find("robots: 1 + 1"), std::string::npos) << out;
  EXPECT_NE(out.find("robot1: team 1 player 1, colour red"), std::string::npos) << out;
  EXPECT_NE(out.find("robot21: team 2 player 1, colour blue"), std::string::npos) << out;
  EXPECT_NE(out.find("ball: radius 0.05 m, mass 0.045 kg, friction 0.3, rolling friction 0.3"), std::string::npos) << out;
  EXPECT_NE(out.find("triangles: 24 in all instances"), std::string::npos) << out;
  EXPECT_NE(out.find("lights: 1, cameras: 0"), std::string::npos) << out;
}

TEST(SceneCommandTest, CheckReportsFileAndLineAndExitsWithTwo)
{
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "mcsdaSceneCommandTest.ros2";
  std::ofstream(file) << "<Simulation>\n<Scene>\n<Compound>\n<Teapot/>\n</Compound>\n</Scene>\n</Simulation>\n";
  std::string out, err;
  EXPECT_EQ(runScene({"check", file.string()}, out, err), CommandLine::badInput);
  EXPECT_EQ(err, file.string() + ":4: unknown element <Teapot>\n");
  std::filesystem::remove(file);
  EXPECT_EQ(runScene({"frobnicate", "x"}, out, err), CommandLine::badInput);
}
