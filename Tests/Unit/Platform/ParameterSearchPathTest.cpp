/**
 * @file ParameterSearchPathTest.cpp
 *
 * B-Human's configuration search path (Robots/<head>/Head, Robots/<body>/Body,
 * Robots/<head>/<body>, Locations/<location>, Scenarios/<scenario>, Robots/Default,
 * Locations/Default, Scenarios/Default, Config), checked file by file in a temporary Config
 * tree; the robot context (Settings, Global::Scope); settings.cfg; threads.cfg on the path.
 */

#include "Unit/Tools/FrameworkTestSupport.h"
#include "Platform/File.h"
#include "Tools/Global.h"
#include "Tools/Module/Module.h"
#include "Tools/Module/ModuleManager.h"
#include "Tools/Settings.h"
#include <gtest/gtest.h>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

using FrameworkTest::contains;
using FrameworkTest::errorOf;
using FrameworkTest::startsWith;
using FrameworkTest::writeFile;

STREAMABLE(TestFwPsParameters,
{,
  (std::string) origin,
});

namespace
{
  Settings robotSettings(const std::string& location = "Lab", const std::string& scenario = "Match")
  {
    Settings settings;
    settings.headName = "Keller";
    settings.bodyName = "Bodo";
    settings.location = location;
    settings.scenario = scenario;
    return settings;
  }

  /** Every folder of the search path with location Lab and scenario Match, most specific first. */
  const std::vector<std::string> allFolders = {"Robots/Keller/Head/", "Robots/Bodo/Body/", "Robots/Keller/Bodo/", "Locations/Lab/", "Scenarios/Match/",
    "Robots/Default/", "Locations/Default/", "Scenarios/Default/", ""};

  /** Writes "<folder>name" with origin = the folder into every folder. */
  void writeEverywhere(const TemporaryFolder& dir, const std::string& name, const std::vector<std::string>& folders = allFolders)
  {
    for(const std::string& folder : folders)
      writeFile(dir / ("Config/" + folder + name), "origin = \"" + (folder.empty() ? std::string("Config") : folder) + "\";\n");
  }

  std::string loadOrigin(const char* moduleName, const char* fileName = nullptr, const char* prefix = nullptr)
  {
    TestFwPsParameters parameters;
    loadModuleParameters(parameters, moduleName, fileName, prefix);
    return parameters.origin;
  }
}

TEST(ParameterSearchPathTest, SearchPathOfARobot)
{
  TemporaryFolder dir;
  const Settings settings = robotSettings();
  Global::Scope global(settings, dir / "Config");
  const std::string config = dir / "Config";
  std::vector<std::string> expected;
  for(const std::string& folder : allFolders)
    expected.push_back(config + "/" + folder);
  EXPECT_EQ(File::getConfigSearchPath(), expected);
}

TEST(ParameterSearchPathTest, DefaultLocationAndScenarioAreNotSearchedTwice)
{
  const Settings settings = robotSettings("Default", "Default");
  Global::Scope global(settings, "/cfg");
  EXPECT_EQ(File::getConfigSearchPath(),
    (std::vector<std::string>{"/cfg/Robots/Keller/Head/", "/cfg/Robots/Bodo/Body/", "/cfg/Robots/Keller/Bodo/", "/cfg/Robots/Default/",
      "/cfg/Locations/Default/", "/cfg/Scenarios/Default/", "/cfg/"}));
}

TEST(ParameterSearchPathTest, FirstHitWinsFileByFile)
{
  TemporaryFolder dir;
  writeEverywhere(dir, "testFwPsModule.cfg");
  const Settings settings = robotSettings();
  Global::Scope global(settings, dir / "Config");
  for(const std::string& folder : allFolders)
  {
    const std::string path = dir / ("Config/" + folder + "testFwPsModule.cfg");
    EXPECT_EQ(File::findConfigFile("testFwPsModule.cfg"), path);
    EXPECT_EQ(loadOrigin("TestFwPsModule"), folder.empty() ? std::string("Config") : folder);
    std::filesystem::remove(path);
  }
  EXPECT_EQ(File::findConfigFile("testFwPsModule.cfg"), "");
}

TEST(ParameterSearchPathTest, EachFileIsSearchedOnItsOwn)
{
  TemporaryFolder dir;
  writeFile(dir / "Config/Scenarios/Match/first.cfg", "origin = Match;\n");
  writeFile(dir / "Config/Scenarios/Default/first.cfg", "origin = Default;\n");
  writeFile(dir / "Config/Scenarios/Default/second.cfg", "origin = Default;\n");
  writeFile(dir / "Config/Robots/Bodo/Body/third.cfg", "origin = Body;\n");
  writeFile(dir / "Config/Robots/Keller/Head/third.cfg", "origin = Head;\n");
  const Settings settings = robotSettings();
  Global::Scope global(settings, dir / "Config");
  EXPECT_EQ(loadOrigin("First"), "Match");
  EXPECT_EQ(loadOrigin("Second"), "Default");
  EXPECT_EQ(loadOrigin("Third"), "Head");
}

TEST(ParameterSearchPathTest, LocationsDefaultIsUsedWhenLocationIsDefault)
{
  TemporaryFolder dir;
  writeEverywhere(dir, "field.cfg", {"Locations/Lab/", "Locations/Default/", "Scenarios/Default/", ""});
  {
    const Settings settings = robotSettings("Default", "Default");
    Global::Scope global(settings, dir / "Config");
    EXPECT_EQ(loadOrigin("Field"), "Locations/Default/");
  }
  {
    const Settings settings = robotSettings("Lab", "Default");
    Global::Scope global(settings, dir / "Config");
    EXPECT_EQ(loadOrigin("Field"), "Locations/Lab/");
  }
  {
    // An unknown location falls back to Locations/Default.
    const Settings settings = robotSettings("Elsewhere", "Default");
    Global::Scope global(settings, dir / "Config");
    EXPECT_EQ(loadOrigin("Field"), "Locations/Default/");
  }
}

TEST(ParameterSearchPathTest, ScenarioOverridesDefaultScenario)
{
  TemporaryFolder dir;
  writeEverywhere(dir, "behaviorControl.cfg", {"Scenarios/Match/", "Scenarios/Default/"});
  {
    const Settings settings = robotSettings("Default", "Match");
    Global::Scope global(settings, dir / "Config");
    EXPECT_EQ(loadOrigin("BehaviorControl"), "Scenarios/Match/");
  }
  {
    const Settings settings = robotSettings("Default", "Default");
    Global::Scope global(settings, dir / "Config");
    EXPECT_EQ(loadOrigin("BehaviorControl"), "Scenarios/Default/");
  }
}

TEST(ParameterSearchPathTest, PrefixAndFileName)
{
  TemporaryFolder dir;
  writeFile(dir / "Config/Scenarios/Default/BehaviorControl/codeReleaseKickAtGoalCard.cfg", "origin = card;\n");
  writeFile(dir / "Config/Scenarios/Default/codeReleaseKickAtGoalCard.cfg", "origin = wrong;\n");
  writeFile(dir / "Config/Robots/Default/special.cfg", "origin = special;\n");
  writeFile(dir / "Config/Robots/Default/BehaviorControl/special.cfg", "origin = prefixedSpecial;\n");
  const Settings settings = robotSettings();
  Global::Scope global(settings, dir / "Config");
  EXPECT_EQ(loadOrigin("CodeReleaseKickAtGoalCard", nullptr, "BehaviorControl/"), "card");
  EXPECT_EQ(loadOrigin("CodeReleaseKickAtGoalCard"), "wrong");
  EXPECT_EQ(loadOrigin("AnyModule", "special.cfg"), "special");
  EXPECT_EQ(loadOrigin("AnyModule", "special.cfg", "BehaviorControl/"), "prefixedSpecial");
}

TEST(ParameterSearchPathTest, MissingFileListsTheSearchedFolders)
{
  TemporaryFolder dir;
  const Settings settings = robotSettings();
  Global::Scope global(settings, dir / "Config");
  const std::string message = errorOf<ConfigError>([] { loadOrigin("TestFwPsMissing"); });
  std::string expected = "testFwPsMissing.cfg: parameter file of TestFwPsMissing not found; searched:";
  for(const std::string& folder : allFolders)
    expected += "\n  " + (dir / "Config") + "/" + folder;
  EXPECT_EQ(message, expected);

  const std::string prefixed = errorOf<ConfigError>([] { loadOrigin("SomeCard", nullptr, "BehaviorControl/"); });
  EXPECT_TRUE(startsWith(prefixed, "BehaviorControl/someCard.cfg: parameter file of SomeCard not found; searched:\n  ")) << prefixed;
}

TEST(ParameterSearchPathTest, AFolderOfTheNameIsNoFile)
{
  TemporaryFolder dir;
  std::filesystem::create_directories(dir / "Config/Robots/Default/folder.cfg");
  writeFile(dir / "Config/Scenarios/Default/folder.cfg", "origin = file;\n");
  const Settings settings = robotSettings();
  Global::Scope global(settings, dir / "Config");
  EXPECT_EQ(loadOrigin("Folder"), "file");
}

TEST(ParameterSearchPathTest, MalformedParameterFileNamesItsPath)
{
  TemporaryFolder dir;
  writeFile(dir / "Config/Robots/Keller/Head/broken.cfg", "origin = \"unclosed;\n");
  const Settings settings = robotSettings();
  Global::Scope global(settings, dir / "Config");
  const std::string message = errorOf<ConfigError>([] { loadOrigin("Broken"); });
  EXPECT_EQ(message, (dir / "Config/Robots/Keller/Head/broken.cfg") + ":1: string is not closed (missing \")");
}

TEST(ParameterSearchPathTest, ScopesNestAndAreThreadLocal)
{
  const Settings outer = robotSettings("Outer", "Default");
  const Settings inner = robotSettings("Inner", "Default");
  EXPECT_EQ(Global::getSettings().location, "Default") << "defaults without a scope";
  EXPECT_EQ(Global::getSettings().headName, "Default");
  EXPECT_EQ(Global::getConfigDirectory(), "Config");
  {
    Global::Scope a(outer, "/outer");
    EXPECT_EQ(Global::getSettings().location, "Outer");
    EXPECT_EQ(Global::getConfigDirectory(), "/outer");
    {
      Global::Scope b(inner, "/inner");
      EXPECT_EQ(&Global::getSettings(), &inner);
      EXPECT_EQ(Global::getConfigDirectory(), "/inner");
      std::string otherThreadLocation;
      std::string otherThreadDirectory;
      std::thread thread([&] {
        otherThreadLocation = Global::getSettings().location;
        otherThreadDirectory = Global::getConfigDirectory();
      });
      thread.join();
      EXPECT_EQ(otherThreadLocation, "Default") << "another thread does not see this thread's robot";
      EXPECT_EQ(otherThreadDirectory, "Config");
    }
    EXPECT_EQ(&Global::getSettings(), &outer);
    EXPECT_EQ(Global::getConfigDirectory(), "/outer");
  }
  EXPECT_EQ(Global::getConfigDirectory(), "Config");
}

TEST(ParameterSearchPathTest, SettingsFile)
{
  TemporaryFolder dir;
  writeFile(dir / "Config/settings.cfg",
    "teamNumber = 5;\nteamPort = 10005;\nteamColor = red;\nplayerNumber = 2;\nlocation = Lab;\nscenario = Match;\nmagicNumber = 7;\n");
  const Settings settings = Settings::load(dir / "Config");
  EXPECT_EQ(settings.teamNumber, 5);
  EXPECT_EQ(settings.teamPort, 10005);
  EXPECT_EQ(settings.teamColor, Settings::red);
  EXPECT_EQ(settings.playerNumber, 2);
  EXPECT_EQ(settings.location, "Lab");
  EXPECT_EQ(settings.scenario, "Match");
  EXPECT_EQ(settings.magicNumber, 7);
  EXPECT_EQ(settings.headName, "Default") << "head and body names are not part of settings.cfg";
  EXPECT_EQ(settings.bodyName, "Default");

  const std::string text = FrameworkTest::writeCfg(settings);
  EXPECT_FALSE(contains(text, "headName")) << text;
  EXPECT_FALSE(contains(text, "bodyName")) << text;
  EXPECT_EQ(text, "teamNumber = 5;\nteamPort = 10005;\nteamColor = red;\nplayerNumber = 2;\nlocation = Lab;\nscenario = Match;\nmagicNumber = 7;\n");

  const Settings defaults;
  EXPECT_EQ(defaults.teamNumber, 89);
  EXPECT_EQ(defaults.teamPort, 10089);
  EXPECT_EQ(defaults.teamColor, Settings::blue);
  EXPECT_EQ(defaults.playerNumber, 3);
  EXPECT_EQ(defaults.location, "Default");
  EXPECT_EQ(defaults.scenario, "Default");
  EXPECT_EQ(defaults.magicNumber, 89);
}

TEST(ParameterSearchPathTest, SettingsFileErrors)
{
  TemporaryFolder dir;
  const std::string missing = errorOf<ConfigError>([&] { Settings::load(dir / "Config"); });
  EXPECT_EQ(missing, (dir / "Config") + "/settings.cfg: cannot be opened");
  writeFile(dir / "Config/settings.cfg", "teamNumber = 5;\nteamPort = 10005;\nteamColor = pink;\nplayerNumber = 2;\nlocation = Lab;\nscenario = Match;\n");
  const std::string malformed = errorOf<ConfigError>([&] { Settings::load(dir / "Config"); });
  const std::string file = (dir / "Config") + "/settings.cfg";
  EXPECT_TRUE(startsWith(malformed, file + ":3: attribute 'teamColor': 'pink' is not a value of Settings::TeamColor (expected one of: blue, red,")) << malformed;
  EXPECT_TRUE(contains(malformed, file + ":1: missing attribute 'magicNumber'")) << malformed;
}

TEST(ParameterSearchPathTest, ThreadsCfgIsFoundOnTheSearchPath)
{
  TemporaryFolder dir;
  const std::string threads = "defaultRepresentations = [];\nthreads = [];\n";
  writeFile(dir / "Config/Scenarios/Default/threads.cfg", threads);
  writeFile(dir / "Config/Scenarios/Match/threads.cfg", "defaultRepresentations = [Match];\nthreads = [];\n");
  {
    const Settings settings = robotSettings("Default", "Match");
    Global::Scope global(settings, dir / "Config");
    std::string path;
    const ThreadsConfiguration config = ModuleManager::loadConfiguration(path);
    EXPECT_EQ(path, dir / "Config/Scenarios/Match/threads.cfg");
    EXPECT_EQ(config.defaultRepresentations, (std::vector<std::string>{"Match"}));
  }
  {
    const Settings settings = robotSettings("Default", "Default");
    Global::Scope global(settings, dir / "Config");
    std::string path;
    const ThreadsConfiguration config = ModuleManager::loadConfiguration(path);
    EXPECT_EQ(path, dir / "Config/Scenarios/Default/threads.cfg");
    EXPECT_TRUE(config.defaultRepresentations.empty());
  }
  {
    TemporaryFolder empty;
    const Settings settings = robotSettings("Default", "Default");
    Global::Scope global(settings, empty / "Config");
    std::string path;
    const std::string message = errorOf<ConfigError>([&] { ModuleManager::loadConfiguration(path); });
    EXPECT_TRUE(startsWith(message, "threads.cfg: not found")) << message;
  }
}
