/**
 * @file Tests/Unit/Learning/Policy/PolicyFileTest.cpp
 *
 * Policy files: a learned policy reads back identically (also through the plugin's InMapFile),
 * writing is atomic, malformed and invalid files give their file and line.
 */

#include "Learning/Classifiers/PolicyLearner.h"
#include "Learning/Policy/PolicyFile.h"
#include "Tools/Messages.h"
#include "Tools/Streams/InStreams.h"
#include "Unit/Learning/SyntheticSamples.h"
#include "Unit/TemporaryFolder.h"
#include <gtest/gtest.h>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace
{
  namespace fs = std::filesystem;

  void expectEqual(const DefenderPolicy& a, const DefenderPolicy& b)
  {
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.iteration, b.iteration);
    ASSERT_EQ(a.trees.size(), b.trees.size());
    for(std::size_t t = 0; t < a.trees.size(); ++t)
    {
      ASSERT_EQ(a.trees[t].nodes.size(), b.trees[t].nodes.size());
      for(std::size_t i = 0; i < a.trees[t].nodes.size(); ++i)
      {
        const DefenderPolicyNode& x = a.trees[t].nodes[i];
        const DefenderPolicyNode& y = b.trees[t].nodes[i];
        EXPECT_EQ(x.feature, y.feature);
        EXPECT_EQ(std::memcmp(&x.threshold, &y.threshold, sizeof(float)), 0) << "the threshold is exact: " << x.threshold << " " << y.threshold;
        EXPECT_EQ(x.below, y.below);
        EXPECT_EQ(x.above, y.above);
        EXPECT_EQ(x.action, y.action);
      }
    }
  }

  std::string errorOf(const std::string& path)
  {
    try
    {
      PolicyFile::read(path);
    }
    catch(const ConfigError& error)
    {
      return error.what();
    }
    return "";
  }
}

TEST(PolicyFileTest, ALearnedPolicyReadsBackIdentically)
{
  const TemporaryFolder folder;
  PolicyLearnerSettings settings;
  settings.kind = ClassifierKind::randomForest;
  settings.trees = 4;
  DefenderPolicy policy = learnDefenderPolicy(syntheticSamples(1500, 21, 0.2), settings);
  policy.name = "forest \"quoted\"; with = signs";
  const std::string path = folder.path("learned.cfg");
  PolicyFile::write(path, policy);
  expectEqual(PolicyFile::read(path), policy);

  // As the plugin's DefenderPolicyProvider reads it.
  InMapFile stream(path);
  ASSERT_TRUE(stream.exists());
  DefenderPolicy plugin;
  stream >> plugin;
  expectEqual(plugin, policy);

  std::ifstream file(path);
  std::string first;
  std::getline(file, first);
  EXPECT_EQ(first.rfind("// MCSDA defender policy", 0), 0u) << first;
  EXPECT_NE(first.find("iteration"), std::string::npos) << first;
}

TEST(PolicyFileTest, WritesAtomicallyAndLeavesNoTemporaryFile)
{
  const TemporaryFolder folder;
  const std::string path = folder.path("policy.cfg");
  DefenderPolicy policy = learnDefenderPolicy(syntheticSamples(300, 22), PolicyLearnerSettings());
  PolicyFile::write(path, policy);
  policy.iteration = 7;
  PolicyFile::write(path, policy);
  EXPECT_EQ(PolicyFile::read(path).iteration, 7);
  std::vector<std::string> names;
  for(const fs::directory_entry& entry : fs::directory_iterator(folder.root()))
    names.push_back(entry.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"policy.cfg"});
  EXPECT_THROW(PolicyFile::write(folder.path("no/such/folder/policy.cfg"), policy), std::runtime_error);
}

TEST(PolicyFileTest, MalformedOrInvalidFilesGiveFileAndLine)
{
  const TemporaryFolder folder;
  const std::string malformed = folder.path("malformed.cfg");
  std::ofstream(malformed) << "name = \"x\";\niteration = 0;\ntrees = [\n  {nodes = [{feature = -1; threshold = 0; below = 0; above = 0; action = jump;}];},\n];\n";
  std::string message = errorOf(malformed);
  EXPECT_NE(message.find(malformed + ":4:"), std::string::npos) << message;
  EXPECT_NE(message.find("jump"), std::string::npos) << message;

  const std::string invalid = folder.path("invalid.cfg");
  std::ofstream(invalid) << "name = \"x\";\niteration = 0;\ntrees = [{nodes = [{feature = 2; threshold = 0; below = 0; above = 5; action = stand;}];}];\n";
  message = errorOf(invalid);
  EXPECT_NE(message.find(invalid + ": invalid policy: tree 0 node 0: child"), std::string::npos) << message;

  EXPECT_THROW(PolicyFile::read(folder.path("missing.cfg")), UnreadableFileError);

  // The malformed policy of the command line test.
  message = errorOf(std::string(MCSDA_SOURCE_DIR) + "/Tests/Data/Policies/malformed.cfg");
  EXPECT_NE(message.find("malformed.cfg:"), std::string::npos) << message;
}

TEST(PolicyFileTest, NonFiniteThresholdsAndUnknownActionsAreInvalid)
{
  const TemporaryFolder folder;
  const auto policyWith = [&](const std::string& name, const std::string& threshold, const std::string& action) {
    const std::string path = folder.path(name);
    std::ofstream(path) << "name = \"x\";\niteration = 0;\ntrees = [{nodes = [{feature = 2; threshold = " << threshold << "; below = 1; above = 2; action = stand;},"
                        << "{feature = -1; threshold = 0; below = 0; above = 0; action = stand;}, {feature = -1; threshold = 0; below = 0; above = 0; action = " << action << ";}];}];\n";
    return path;
  };
  for(const char* threshold : {"nan", "inf", "-inf"})
  {
    const std::string path = policyWith(std::string("threshold") + threshold + ".cfg", threshold, "moveUp");
    const std::string message = errorOf(path);
    // The reader refuses the number itself (a policy made in memory meets DefenderPolicy::check()'s rule).
    EXPECT_EQ(message, path + ":3: attribute 'trees[0].nodes[0].threshold': '" + threshold + "' is not a finite number");
  }
  const std::string action = policyWith("action.cfg", "0", "5");
  const std::string message = errorOf(action);
  EXPECT_NE(message.find(action), std::string::npos) << message;
  EXPECT_NE(message.find("5"), std::string::npos) << message;
  EXPECT_NO_THROW(PolicyFile::read(policyWith("valid.cfg", "-1.5", "moveUp")));
}

TEST(PolicyFileTest, TheShippedPoliciesRead)
{
  const DefenderPolicy policy = PolicyFile::read(std::string(MCSDA_SOURCE_DIR) + "/Config/Policies/mcsdaDefender.cfg");
  EXPECT_EQ(policy.check(), "");
  EXPECT_FALSE(policy.trees.empty());
  // The trained ones beside it: imitation and the saved MCSDA iterations, each naming its iteration.
  const std::vector<std::pair<std::string, int>> trained = {
    {"mcsdaImitation.cfg", 0}, {"mcsdaIteration100.cfg", 100}, {"mcsdaIteration200.cfg", 200}, {"mcsdaIteration300.cfg", 300}, {"mcsdaIteration400.cfg", 400}, {"mcsdaIteration500.cfg", 500}};
  for(const auto& [file, iteration] : trained)
  {
    const DefenderPolicy learned = PolicyFile::read(std::string(MCSDA_SOURCE_DIR) + "/Config/Policies/" + file);
    EXPECT_EQ(learned.check(), "") << file;
    EXPECT_EQ(learned.iteration, iteration) << file;
    EXPECT_FALSE(learned.trees.empty()) << file;
  }
}
