/**
 * @file TrainCommandTest.cpp
 *
 * mcsda train's checkpoints as the command uses them: "wrote" names only the files this run
 * wrote; a finished training goes on to more iterations; a checkpoint of more iterations than
 * asked for, a missing or another demonstrations file are refused by name; the policies go into
 * the work folder by default, never into the configuration's Policies/. With --init none no
 * demonstrations are read, iteration 0 is the standing policy, the JSON names the init and has
 * every iteration's mean value (resumed ones too); a resume with the other --init is refused.
 */

#include "Unit/TemporaryFolder.h"
#include "Unit/CommandTestSupport.h"
#include "Unit/Learning/SyntheticSamples.h"
#include "Learning/Dataset/DefenderDataset.h"
#include "Learning/Policy/PolicyFile.h"
#include "Learning/Training/TrainerCheckpoint.h"
#include "Platform/File.h"
#include "Tools/Messages.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <filesystem>

namespace
{
  const std::string config = std::string(MCSDA_SOURCE_DIR) + "/Config";

  /** A small training into WORK (its policies too) with the demonstrations FILE (more options appended); its exit code. */
  int train(const TemporaryFolder& folder, const std::string& demonstrations, int iterations, const std::string& save, std::string& out, std::string& err,
    const std::vector<std::string>& more = {})
  {
    std::vector<std::string> arguments = {"--demonstrations", demonstrations, "--work", folder.path("work"), "--policies", folder.path("work"), "--save", save, "--iterations", std::to_string(iterations),
      "--simulations", "1", "--steps", "2", "--config", config, "--quiet"};
    arguments.insert(arguments.end(), more.begin(), more.end());
    return runCommand("train", arguments, out, err);
  }

  std::string writeSamples(const TemporaryFolder& folder, const std::string& name, std::uint64_t seed)
  {
    DefenderDataset::write(folder.path(name), syntheticSamples(100, seed));
    return folder.path(name);
  }
}

TEST(TrainCommandTest, WroteNamesOnlyTheFilesWrittenAndAFinishedTrainingGoesOn)
{
  const TemporaryFolder folder;
  const std::string demonstrations = writeSamples(folder, "demos.dat", 7), work = folder.path("work");
  std::string out, err;
  ASSERT_EQ(train(folder, demonstrations, 1, "0,1,2", out, err), 0) << err;
  EXPECT_NE(out.find("wrote " + work + "/policy.cfg, " + work + "/dataset.dat, " + work + "/mcsdaImitation.cfg, " + work + "/mcsdaIteration1.cfg\n"), std::string::npos) << out;

  ASSERT_EQ(train(folder, demonstrations, 1, "0,1,2", out, err), 0) << err;
  EXPECT_NE(out.find("wrote " + work + "/policy.cfg, " + work + "/dataset.dat\n"), std::string::npos) << "a finished training writes no policy of --save again: " << out;

  ASSERT_EQ(train(folder, demonstrations, 2, "0,1,2", out, err), 0) << err;
  EXPECT_NE(out.find("2 iterations (1 this run)"), std::string::npos) << out;
  EXPECT_NE(out.find("wrote " + work + "/policy.cfg, " + work + "/dataset.dat, " + work + "/mcsdaIteration2.cfg\n"), std::string::npos) << out;
  EXPECT_TRUE(File::exists(work + "/mcsdaIteration2.cfg"));
}

TEST(TrainCommandTest, ACheckpointOfMoreIterationsThanAskedForIsRefused)
{
  const TemporaryFolder folder;
  const std::string demonstrations = writeSamples(folder, "demos.dat", 7), checkpointFile = folder.path("work/checkpoint.dat");
  std::string out, err;
  ASSERT_EQ(train(folder, demonstrations, 0, "0", out, err), 0) << err;
  TrainerCheckpoint checkpoint = TrainerCheckpointFile::read(checkpointFile);
  checkpoint.iteration = 1000000;
  checkpoint.meanValues.assign(1000000, 1.f);
  checkpoint.policy.iteration = 1000000;
  TrainerCheckpointFile::write(checkpointFile, checkpoint);
  std::filesystem::remove(folder.path("work/policy.cfg"));
  EXPECT_EQ(train(folder, demonstrations, 500, "100,200", out, err), CommandLine::badInput);
  EXPECT_NE(err.find(checkpointFile + ": the training has done 1000000 iterations, more than the 500 asked for"), std::string::npos) << err;
  EXPECT_EQ(out.find("wrote"), std::string::npos) << out;
  EXPECT_FALSE(File::exists(folder.path("work/policy.cfg")));
}

TEST(TrainCommandTest, AResumeWithAMissingOrAnotherDemonstrationsFileIsRefusedByName)
{
  const TemporaryFolder folder;
  const std::string demonstrations = writeSamples(folder, "demos.dat", 7), other = writeSamples(folder, "other.dat", 8);
  std::string out, err;
  ASSERT_EQ(train(folder, demonstrations, 1, "0", out, err), 0) << err;
  EXPECT_EQ(train(folder, folder.path("missing.dat"), 2, "0", out, err), CommandLine::badInput);
  EXPECT_NE(err.find("needs the demonstrations it was made from (--demonstrations): " + Messages::unreadable(folder.path("missing.dat"))), std::string::npos) << err;
  EXPECT_EQ(train(folder, other, 2, "0", out, err), CommandLine::badInput);
  EXPECT_NE(err.find("the CRC-32 of the demonstrations (" + other + ")"), std::string::npos) << err;
  EXPECT_NE(err.find("(use --fresh to start again)"), std::string::npos) << err;
}

TEST(TrainCommandTest, ARefusedResumeNamesTheDifferingParameter)
{
  const TemporaryFolder folder;
  const std::string demonstrations = writeSamples(folder, "demos.dat", 7);
  std::string out, err;
  ASSERT_EQ(train(folder, demonstrations, 1, "0", out, err), 0) << err;
  EXPECT_EQ(train(folder, demonstrations, 2, "0", out, err, {"--horizon", "5"}), CommandLine::badInput);
  EXPECT_NE(err.find("horizon 3 in the checkpoint, 5 now"), std::string::npos) << err;
}

TEST(TrainCommandTest, ThePoliciesGoIntoTheWorkFolderByDefault)
{
  const TemporaryFolder folder;
  const std::string copy = folder.path("Config");
  std::filesystem::copy(config, copy, std::filesystem::copy_options::recursive);
  std::filesystem::remove(copy + "/Policies/mcsdaImitation.cfg");
  std::string out, err;
  ASSERT_EQ(runCommand("train", {"--demonstrations", writeSamples(folder, "demos.dat", 7), "--work", folder.path("work"), "--save", "0", "--iterations", "0", "--config", copy, "--quiet"}, out, err), 0)
    << err;
  EXPECT_TRUE(File::exists(folder.path("work/mcsdaImitation.cfg")));
  EXPECT_FALSE(File::exists(copy + "/Policies/mcsdaImitation.cfg")) << "the configuration's policies are not replaced";
}

TEST(TrainCommandTest, WithoutInitialisationNoDemonstrationsAreReadAndEveryIterationIsInTheJson)
{
  const TemporaryFolder folder;
  const std::string missing = folder.path("missing.dat"), work = folder.path("work");
  std::string out, err;
  ASSERT_EQ(train(folder, missing, 2, "0,2", out, err, {"--init", "none", "--json", "-"}), 0) << err;
  nlohmann::json json = nlohmann::json::parse(out);
  EXPECT_EQ(json["init"], "none");
  EXPECT_EQ(json["samples"], 4) << "2 iterations of 2 labels, no demonstrations";
  ASSERT_EQ(json["perIteration"].size(), 2u);
  EXPECT_EQ(json["written"], nlohmann::json({work + "/policy.cfg", work + "/dataset.dat", work + "/mcsdaIteration0.cfg", work + "/mcsdaIteration2.cfg"}));
  const DefenderPolicy stand = PolicyFile::read(work + "/mcsdaIteration0.cfg");
  ASSERT_EQ(stand.trees.size(), 1u);
  ASSERT_EQ(stand.trees[0].nodes.size(), 1u);
  EXPECT_EQ(stand.trees[0].nodes[0].action, DefenderAction::stand);

  ASSERT_EQ(train(folder, missing, 3, "0", out, err, {"--init", "none", "--json", "-"}), 0) << err;
  json = nlohmann::json::parse(out);
  EXPECT_EQ(json["iterationsThisRun"], 1);
  ASSERT_EQ(json["perIteration"].size(), 3u) << "the resumed iterations too";
  for(int i = 0; i < 3; ++i)
    EXPECT_EQ(json["perIteration"][i]["iteration"], i + 1);
}

TEST(TrainCommandTest, AResumeWithTheOtherInitIsRefusedNamingIt)
{
  const TemporaryFolder folder;
  const std::string checkpointFile = folder.path("work/checkpoint.dat");
  std::string out, err;
  ASSERT_EQ(train(folder, folder.path("missing.dat"), 1, "0", out, err, {"--init", "none"}), 0) << err;
  EXPECT_EQ(train(folder, folder.path("missing.dat"), 2, "0", out, err), CommandLine::badInput);
  EXPECT_NE(err.find(checkpointFile + ": the checkpoint is of a training with --init none, not --init imitation (give --init none to go on with it) (use --fresh to start again)"),
    std::string::npos)
    << "before the demonstrations are looked for: " << err;

  const TemporaryFolder other;
  ASSERT_EQ(train(other, writeSamples(other, "demos.dat", 7), 1, "0", out, err, {"--json", "-"}), 0) << err;
  EXPECT_EQ(nlohmann::json::parse(out)["init"], "imitation");
  EXPECT_EQ(train(other, other.path("demos.dat"), 2, "0", out, err, {"--init", "none"}), CommandLine::badInput);
  EXPECT_NE(err.find("with --init imitation, not --init none"), std::string::npos) << err;
  EXPECT_EQ(train(other, other.path("demos.dat"), 2, "0", out, err, {"--init", "random"}), CommandLine::badInput);
  EXPECT_NE(err.find("random is not imitation or none"), std::string::npos) << err;
}
