/**
 * @file CommandJsonTest.cpp
 *
 * Every command's --json output parses and fits its schema in Docs/Schemas; --json - writes the
 * JSON alone to stdout, --json FILE writes the file and leaves the text on stdout. (match: in
 * Tests/Unit/Rendering/MatchCommandTest.cpp, with the rendering commands.)
 */

#include "Unit/TemporaryFolder.h"
#include "Unit/Apps/Commands/JsonSchemaCheck.h"
#include "Unit/CommandTestSupport.h"
#include "Unit/Learning/SyntheticSamples.h"
#include "Learning/Dataset/DefenderDataset.h"
#include "Platform/File.h"
#include "Simulation/Match/Match.h"
#include "Simulation/Match/MatchRecorder.h"
#include <gtest/gtest.h>
#include <filesystem>

namespace
{
  const std::string config = std::string(MCSDA_SOURCE_DIR) + "/Config";
  const std::string policy = config + "/Policies/mcsdaDefender.cfg";

  /** Runs the command with --json - and checks stdout against the schema. */
  void expectJson(const std::string& command, std::vector<std::string> arguments, const std::string& schema)
  {
    arguments.insert(arguments.end(), {"--json", "-"});
    std::string out, err;
    ASSERT_EQ(runCommand(command, arguments, out, err), 0) << err;
    EXPECT_EQ(JsonSchemaCheck::check(out, schema), "") << out;
  }

  std::string writeSamples(const TemporaryFolder& folder, std::size_t count)
  {
    const std::string file = folder.path("samples.dat");
    DefenderDataset::write(file, syntheticSamples(count, 7));
    return file;
  }
}

TEST(CommandJsonTest, SchemaCheckFindsMissingKeysAndWrongTypes)
{
  const nlohmann::json schema = nlohmann::json::parse(R"({"type": "object", "required": ["a", "b"], "properties": {"a": {"type": "integer"}, "b": {"type": "array", "items": {"type": "string"}}}})");
  EXPECT_EQ(JsonSchemaCheck::problems(nlohmann::json::parse(R"({"a": 1, "b": ["x"]})"), schema), "");
  EXPECT_EQ(JsonSchemaCheck::problems(nlohmann::json::parse(R"({"a": 1.5, "b": [2]})"), schema), "$.a: not of type \"integer\": 1.5\n$.b[0]: not of type \"string\": 2\n");
  EXPECT_EQ(JsonSchemaCheck::problems(nlohmann::json::parse(R"({"b": []})"), schema), "$: no 'a'\n");
}

TEST(CommandJsonTest, SceneInfo)
{
  expectJson("scene", {"info", MCSDA_SOURCE_DIR "/Tests/Data/Scenes/TwoRobots.ros2"}, "scene-info");
}

TEST(CommandJsonTest, Scenarios)
{
  expectJson("scenarios", {"--config", config}, "scenarios");
}

TEST(CommandJsonTest, Seeds)
{
  expectJson("seeds", {"--config", config}, "seeds");
}

TEST(CommandJsonTest, Starts)
{
  const TemporaryFolder folder;
  expectJson("starts", {"--config", config, "--count", "3", "--csv", folder.path("starts.csv"), "--quiet"}, "starts");
  std::string csv;
  ASSERT_TRUE(File::readText(folder.path("starts.csv"), csv));
  EXPECT_EQ(csv.rfind("start,iteration,playingTime,ballX,ballY,scoreDifference\n", 0), 0u) << csv;
  EXPECT_NE(csv.find("\nwarmUp,1,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nsnapshotBank,3,"), std::string::npos) << csv;
}

TEST(CommandJsonTest, Backends)
{
  expectJson("backends", {"--config", config, "--iterations", "1"}, "backends");
}

TEST(CommandJsonTest, PolicyInfoWithADataset)
{
  const TemporaryFolder folder;
  expectJson("policy", {"info", policy, "--dataset", writeSamples(folder, 50)}, "policy-info");
}

TEST(CommandJsonTest, LearnAndCompare)
{
  const TemporaryFolder folder;
  const std::string samples = writeSamples(folder, 200);
  expectJson("learn", {samples, "--out", folder.path("policy.cfg")}, "learn");
  expectJson("learn", {samples, "--compare", "--folds", "2"}, "learn-compare");
}

TEST(CommandJsonTest, LogInfo)
{
  const TemporaryFolder folder;
  MatchSetup setup;
  setup.scene = config + "/Scenes/Game5vs5.ros2";
  setup.configDirectory = config;
  setup.halfDuration = 1000;
  Match match(setup);
  MatchRecorder recorder(folder.path("match.log"), match, "CommandJsonTest");
  while(match.step())
    recorder.record(match);
  recorder.close(match);
  expectJson("log", {"info", folder.path("match.log")}, "log-info");
}

TEST(CommandJsonTest, CollectWritesTheFileAndTheText)
{
  const TemporaryFolder folder;
  std::string out, err;
  ASSERT_EQ(runCommand("collect", {"--matches", "1", "--duration", "10", "--out", folder.path("demos.dat"), "--json", folder.path("collect.json"), "--config", config}, out, err), 0) << err;
  EXPECT_NE(out.find("recogniser accuracy against ground truth"), std::string::npos) << out;
  std::string json;
  ASSERT_TRUE(File::readText(folder.path("collect.json"), json));
  EXPECT_EQ(JsonSchemaCheck::check(json, "collect"), "");
  EXPECT_FALSE(std::filesystem::exists(folder.path("-")));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder.root()), std::filesystem::directory_iterator()), 2) << "a temporary file is left";
}

TEST(CommandJsonTest, Evaluate)
{
  expectJson("evaluate", {policy, "--baseline", policy, "--matches", "1", "--duration", "6", "--config", config, "--quiet"}, "evaluate");
}

TEST(CommandJsonTest, EvaluateHeadToHead)
{
  expectJson("evaluate", {"--head-to-head", policy, "--baseline", policy, "--matches", "1", "--duration", "6", "--config", config, "--quiet", "--traces"}, "evaluate-head-to-head");
}

TEST(CommandJsonTest, TrainWithItsIterations)
{
  const TemporaryFolder folder;
  std::string out, err;
  const std::vector<std::string> arguments = {"--demonstrations", writeSamples(folder, 100), "--work", folder.path("work"), "--policies", folder.path("work"), "--save", "0",
    "--iterations", "2", "--simulations", "1", "--steps", "2", "--config", config, "--quiet", "--json", "-"};
  ASSERT_EQ(runCommand("train", arguments, out, err), 0) << err;
  EXPECT_EQ(JsonSchemaCheck::check(out, "train"), "") << out;
  EXPECT_EQ(nlohmann::json::parse(out)["perIteration"].size(), 2u) << out;
}
