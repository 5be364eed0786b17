/**
 * @file SceneCommandTest.cpp
 *
 * Tests of mcsda scene check|info on the test scenes.
 */

#include "Unit/CommandTestSupport.h"
#include "Platform/File.h"
#include "Unit/TemporaryFolder.h"
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>

namespace
{
  int runScene(const std::vector<std::string>& arguments, std::string& out, std::string& err) { return runCommand("scene", arguments, out, err); }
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
  EXPECT_NE(out.find("triangles: 504 in all instances"), std::string::npos) << out; // Two 12-triangle robots, a 16 x 16 sphere.
  EXPECT_NE(out.find("lights: 1, cameras: 0"), std::string::npos) << out;
}

TEST(SceneCommandTest, CheckReportsFileAndLineAndExitsWithTwo)
{
  const TemporaryFolder folder;
  const std::filesystem::path file = folder.path("mcsdaSceneCommandTest.ros2");
  std::ofstream(file) << "<Simulation>\n<Scene>\n<Compound>\n<Teapot/>\n</Compound>\n</Scene>\n</Simulation>\n";
  std::string out, err;
  EXPECT_EQ(runScene({"check", file.string()}, out, err), CommandLine::badInput);
  EXPECT_EQ(err, "mcsda scene check: " + file.string() + ":4: unknown element <Teapot>\n");
  std::filesystem::remove(file);
  EXPECT_EQ(runScene({"frobnicate", "x"}, out, err), CommandLine::badInput);
  EXPECT_EQ(err, "mcsda scene: needs a command: check, info or mesh (see mcsda scene --help)\n");
}

TEST(SceneCommandTest, MeshWritesAnIncludeThatLoads)
{
  const TemporaryFolder folder;
  const std::filesystem::path directory = folder.path("mcsdaSceneMeshCommandTest");
  std::filesystem::create_directories(directory);
  const std::string include = (directory / "Cube.rsi2").string();
  std::string out, err;
  ASSERT_EQ(runScene({"mesh", MCSDA_SOURCE_DIR "/Tests/Data/Scenes/Meshes/cube.stl", include, "--name", "Cube", "--unit", "mm", "--color", "#ff0000"}, out, err), 0) << err;
  EXPECT_EQ(out, include + ": <ComplexAppearance name=\"Cube\"> with 24 vertices, 12 triangles\n");
  std::ofstream(directory / "main.ros2") << "<Simulation>\n<Include href=\"Cube.rsi2\"/>\n<Scene name=\"S\">\n<Compound name=\"c\"><ComplexAppearance ref=\"Cube\" name=\"a\"/></Compound>\n</Scene>\n</Simulation>\n";
  ASSERT_EQ(runScene({"info", (directory / "main.ros2").string()}, out, err), 0) << err;
  EXPECT_NE(out.find("triangles: 12 in all instances"), std::string::npos) << out;

  // Bad options and bad meshes: exit 2, the message, and the existing output left as it was.
  std::string before;
  ASSERT_TRUE(File::readText(include, before));
  EXPECT_EQ(runScene({"mesh", MCSDA_SOURCE_DIR "/Tests/Data/Scenes/Meshes/cube.stl", include, "--unit", "parsec"}, out, err), CommandLine::badInput);
  EXPECT_EQ(err, "mcsda scene mesh: --unit: parsec is not a length unit (see mcsda scene mesh --help)\n");
  std::ofstream(directory / "bad.stl") << "solid x\n facet";
  EXPECT_EQ(runScene({"mesh", (directory / "bad.stl").string(), include}, out, err), CommandLine::badInput);
  EXPECT_EQ(err.rfind("mcsda scene mesh: cannot import the mesh file '" + (directory / "bad.stl").string() + "': ", 0), 0u) << err;
  std::string after;
  ASSERT_TRUE(File::readText(include, after));
  EXPECT_EQ(before, after);
  EXPECT_EQ(runScene({"mesh", MCSDA_SOURCE_DIR "/Tests/Data/Scenes/Meshes/cube.stl", (directory / "no" / "such" / "dir.rsi2").string()}, out, err), 1);
  EXPECT_NE(err.find("dir.rsi2"), std::string::npos) << err;
  std::filesystem::remove_all(directory);
}
