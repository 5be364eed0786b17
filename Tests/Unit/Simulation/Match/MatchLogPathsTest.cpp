/**
 * @file MatchLogPathsTest.cpp
 *
 * Tests that a match log finds its scene and configuration folder when the project has moved
 * (another checkout, another machine): recorded relative to the project root with the scene's
 * CRC-32, found below the log's folders, a different scene told apart, and messages naming
 * --scene and --config when nothing is found.
 */

#include "Unit/Simulation/Match/MatchLogTestSupport.h"
#include "Unit/TemporaryFolder.h"
#include "Simulation/Match/MatchLogWriter.h"
#include "Simulation/Match/MatchLogPaths.h"
#include "Tools/Streams/Crc32.h"
#include "Tools/Streams/SimpleMap.h"
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <functional>

namespace
{
  namespace fs = std::filesystem;

  const std::string sceneText = "<Simulation><Scene name=\"RoboCup\"/></Simulation>\n";

  /** A project in folder: Config/ with settings.cfg and Scenes/Game.ros2 holding text. */
  void makeProject(const fs::path& folder, const std::string& text = sceneText)
  {
    fs::create_directories(folder / "Config" / "Scenes");
    std::ofstream(folder / "Config" / "settings.cfg") << "scenario = Default;\n";
    std::ofstream(folder / "Config" / "Scenes" / "Game.ros2") << text;
  }

  /** The header recorded in a project at folder (which is then removed). */
  MatchLogHeader recordedIn(const fs::path& folder)
  {
    makeProject(folder);
    MatchLogHeader header;
    MatchLogPaths::record(header, (folder / "Config" / "Scenes" / "Game.ros2").string(), (folder / "Config").string());
    fs::remove_all(folder);
    return header;
  }

  std::string errorOf(const std::function<void()>& locate)
  {
    try
    {
      locate();
    }
    catch(const ConfigError& error)
    {
      return error.what();
    }
    return "no error";
  }
}

TEST(MatchLogPathsTest, PathsAreRecordedRelativeToTheProjectWithTheScenesChecksum)
{
  const TemporaryFolder original;
  const MatchLogHeader header = recordedIn(original.root() / "project");
  EXPECT_EQ(header.scene, "Config/Scenes/Game.ros2");
  EXPECT_EQ(header.configDirectory, "Config");
  EXPECT_EQ(header.sceneCrc, Crc32::compute(sceneText.data(), sceneText.size()));

  // A scene outside the project stays absolute.
  makeProject(original.root() / "project");
  std::ofstream(original.path("elsewhere.ros2")) << sceneText;
  MatchLogHeader outside;
  MatchLogPaths::record(outside, original.path("elsewhere.ros2"), (original.root() / "project" / "Config").string());
  EXPECT_EQ(outside.scene, fs::weakly_canonical(original.path("elsewhere.ros2")).generic_string());
  EXPECT_EQ(outside.configDirectory, "Config");
}

TEST(MatchLogPathsTest, AMovedProjectIsFoundBelowTheLogsFolders)
{
  const TemporaryFolder original, moved;
  const MatchLogHeader header = recordedIn(original.root() / "project");
  ASSERT_FALSE(fs::exists(original.root() / "project")) << "the original paths are gone";
  makeProject(moved.root());
  fs::create_directories(moved.root() / "logs" / "today");
  const std::string log = moved.path("logs/today/match.log");
  const std::vector<std::string> roots = MatchLogPaths::roots(log, {});
  std::string warning = "not set";
  EXPECT_EQ(fs::weakly_canonical(MatchLogPaths::scene(log, header, roots, "", warning)).string(), fs::weakly_canonical(moved.path("Config/Scenes/Game.ros2")).string());
  EXPECT_EQ(warning, "");
  EXPECT_EQ(fs::weakly_canonical(MatchLogPaths::configDirectory(log, header, roots, "")).string(), fs::weakly_canonical(moved.path("Config")).string());
  // Given options are taken as they are.
  EXPECT_EQ(MatchLogPaths::scene(log, header, roots, "other.ros2", warning), "other.ros2");
  EXPECT_EQ(MatchLogPaths::configDirectory(log, header, roots, "OtherConfig"), "OtherConfig");
}

TEST(MatchLogPathsTest, ADifferentSceneIsToldByItsChecksum)
{
  const TemporaryFolder original, moved, other;
  const MatchLogHeader header = recordedIn(original.root() / "project");
  makeProject(moved.root(), "<Simulation><!-- edited --></Simulation>\n");
  const std::string log = moved.path("match.log");
  std::string warning;
  const std::string scene = MatchLogPaths::scene(log, header, MatchLogPaths::roots(log, {}), "", warning);
  EXPECT_EQ(fs::weakly_canonical(scene).string(), fs::weakly_canonical(moved.path("Config/Scenes/Game.ros2")).string());
  EXPECT_NE(warning.find("differs from the scene the log was recorded with"), std::string::npos) << warning;
  EXPECT_NE(warning.find("pass --scene FILE"), std::string::npos) << warning;

  // The recorded scene is preferred where another root has it.
  makeProject(other.root());
  const std::string same = MatchLogPaths::scene(log, header, MatchLogPaths::roots(log, {other.root().string()}), "", warning);
  EXPECT_EQ(fs::weakly_canonical(same).string(), fs::weakly_canonical(other.path("Config/Scenes/Game.ros2")).string());
  EXPECT_EQ(warning, "");
}

TEST(MatchLogPathsTest, WhatIsNotFoundNamesTheOptionToPass)
{
  const TemporaryFolder original, moved;
  const MatchLogHeader header = recordedIn(original.root() / "project");
  const std::string log = moved.path("match.log");
  const std::vector<std::string> roots = MatchLogPaths::roots(log, {});
  std::string warning;
  std::string message = errorOf([&] { MatchLogPaths::scene(log, header, roots, "", warning); });
  EXPECT_EQ(message.rfind(log + ": the log's scene Config/Scenes/Game.ros2 is not found in " + roots.front() + ", ", 0), 0u) << message;
  EXPECT_NE(message.find("; pass --scene FILE"), std::string::npos) << message;
  message = errorOf([&] { MatchLogPaths::configDirectory(log, header, roots, ""); });
  EXPECT_EQ(message.rfind(log + ": the log's configuration folder Config is not found in ", 0), 0u) << message;
  EXPECT_NE(message.find("; pass --config DIR"), std::string::npos) << message;
}

TEST(MatchLogPathsTest, OlderLogsWithAbsolutePathsAreStillFound)
{
  const TemporaryFolder folder;
  makeProject(folder.root());
  MatchLogHeader header; // version 1: the paths as given, no CRC-32
  header.scene = folder.path("Config/Scenes/Game.ros2");
  header.configDirectory = folder.path("Config");
  const std::string log = folder.path("match.log");
  std::string warning;
  EXPECT_EQ(MatchLogPaths::scene(log, header, {}, "", warning), header.scene);
  EXPECT_EQ(MatchLogPaths::configDirectory(log, header, {}, ""), header.configDirectory);
  fs::remove_all(folder.path("Config"));
  EXPECT_EQ(errorOf([&] { MatchLogPaths::scene(log, header, {}, "", warning); }), log + ": the log's scene " + header.scene + " is not found; pass --scene FILE");
  EXPECT_EQ(errorOf([&] { MatchLogPaths::configDirectory(log, header, {}, ""); }), log + ": the log's configuration folder " + header.configDirectory + " is not found; pass --config DIR");
}

TEST(MatchLogPathsTest, LogInfoShowsWhereAMovedProjectsFilesAre)
{
  const TemporaryFolder original, moved;
  const MatchLogHeader header = recordedIn(original.root() / "project");
  makeProject(moved.root());
  const std::string log = moved.path("match.log");
  {
    MatchLogWriter writer(log, header);
    const std::uint8_t score[2] = {0, 0};
    writer.close(0, score);
  }
  std::string out, err;
  ASSERT_EQ(MatchLogTestSupport::runLog({"info", log}, out, err), 0) << err;
  const std::string here = fs::weakly_canonical(moved.root()).string();
  EXPECT_NE(out.find("scene: Config/Scenes/Game.ros2 (CRC-32 0x"), std::string::npos) << out;
  EXPECT_NE(out.find("  here: " + here + "/Config/Scenes/Game.ros2\n"), std::string::npos) << out;
  EXPECT_NE(out.find("config: Config\n  here: " + here + "/Config\n"), std::string::npos) << out;

  fs::remove(moved.path("Config/Scenes/Game.ros2"));
  ASSERT_EQ(MatchLogTestSupport::runLog({"info", log}, out, err), 0) << err;
  EXPECT_NE(out.find("  here: not found (" + log + ": the log's scene Config/Scenes/Game.ros2 is not found in "), std::string::npos) << out;
  EXPECT_NE(out.find("; pass --scene FILE)\n"), std::string::npos) << out;
}
