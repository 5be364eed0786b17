/**
 * @file NonInitialisedTrainingTest.cpp
 *
 * Training without initialisation (mcsda train --init none): iteration 0 is the standing policy,
 * a valid single leaf that the policy file writes and reads back, and an empty dataset; the
 * iterations aggregate and retrain as usual, also from the few samples of iteration 1 and with
 * the forest; the checkpoint round-trips; a resume with the other initialisation is refused
 * naming both; an imitation training's description is as before there was a choice.
 */

#include "Unit/ConfiguredOwnGoal.h"
#include "Learning/Classifiers/PolicyLearner.h"
#include "Learning/Policy/PolicyFile.h"
#include "Learning/Training/MCSDATrainer.h"
#include "Learning/Training/TrainingDescription.h"
#include "Tools/Streams/InStreams.h"
#include "Unit/Learning/Training/TrainingTestSupport.h"
#include "Unit/TemporaryFolder.h"
#include <gtest/gtest.h>

using namespace TrainingTestSupport;

namespace
{
  /** T = 10 states (the shipped value), K = 1: iteration 1 retrains from 10 samples. */
  MCSDAParameters small()
  {
    MCSDAParameters parameters = TrainingTestSupport::parameters();
    parameters.simulations = 1;
    parameters.rollInSteps = 10;
    parameters.maxWarmUp = 4000;
    return parameters;
  }

  std::vector<DefenderSample> demonstrations()
  {
    return TrainingTestSupport::demonstrations(50, 3, [](const DefenderFeatures& features) { return features.ball.y() > features.robot.y() ? DefenderAction::moveLeft : DefenderAction::moveRight; });
  }

  std::string resumeError(MCSDATrainer& trainer, const TrainerCheckpoint& checkpoint, const std::vector<DefenderSample>& samples)
  {
    try
    {
      trainer.resume(checkpoint, samples, "demos.dat");
    }
    catch(const std::runtime_error& error)
    {
      return error.what();
    }
    return "resumed";
  }
}

TEST(NonInitialisedTrainingTest, IterationZeroStandsWithAnEmptyDatasetAndThePolicyFileReadsIt)
{
  MCSDATrainer trainer(model(), configDirectory(), small(), 1, 1, TrainingInit::none);
  trainer.start();
  EXPECT_EQ(trainer.iteration(), 0);
  EXPECT_TRUE(trainer.dataset().empty());
  EXPECT_EQ(trainer.policy().check(), "");
  ASSERT_EQ(trainer.policy().trees.size(), 1u);
  ASSERT_EQ(trainer.policy().trees[0].nodes.size(), 1u);
  for(const DefenderSample& sample : demonstrations())
    EXPECT_EQ(trainer.policy().decide(sample.features, shippedOwnGoal()), DefenderAction::stand);

  const TemporaryFolder folder;
  PolicyFile::write(folder.path("stand.cfg"), trainer.policy());
  const DefenderPolicy read = PolicyFile::read(folder.path("stand.cfg"));
  EXPECT_EQ(PolicyFile::text(read), PolicyFile::text(trainer.policy()));
  EXPECT_EQ(read.iteration, 0);
  InMapFile stream(folder.path("stand.cfg")); // as the plugin's DefenderPolicyProvider reads it
  DefenderPolicy plugin;
  stream >> plugin;
  EXPECT_EQ(PolicyFile::text(plugin), PolicyFile::text(trainer.policy()));
  EXPECT_THROW(trainer.start(demonstrations()), std::invalid_argument) << "no demonstrations without initialisation";
}

TEST(NonInitialisedTrainingTest, IterationsRetrainFromTheFewSamplesAndTheCheckpointRoundTrips)
{
  const MCSDAParameters parameters = small();
  MCSDATrainer trainer(model(), configDirectory(), parameters, 1, 2, TrainingInit::none);
  trainer.start();
  EXPECT_EQ(TrainerCheckpointFile::encode(TrainerCheckpointFile::decode(TrainerCheckpointFile::encode(trainer.checkpoint()), "iteration0")),
    TrainerCheckpointFile::encode(trainer.checkpoint()));
  for(int i = 1; i <= 2; ++i)
  {
    trainer.iterate();
    EXPECT_EQ(trainer.dataset().size(), static_cast<std::size_t>(i * parameters.rollInSteps));
    EXPECT_EQ(trainer.policy().check(), "");
    EXPECT_EQ(trainer.policy().iteration, i);
    EXPECT_NE(trainer.policy().name.find("mcsda iteration " + std::to_string(i) + " without initialisation: decision tree"), std::string::npos) << trainer.policy().name;
  }
  ASSERT_EQ(trainer.checkpoint().meanValues.size(), 2u);
  const TrainerCheckpoint decoded = TrainerCheckpointFile::decode(TrainerCheckpointFile::encode(trainer.checkpoint()), "iteration2");
  MCSDATrainer resumed(model(), configDirectory(), parameters, 1, 1, TrainingInit::none);
  EXPECT_EQ(resumeError(resumed, decoded, {}), "resumed");
  EXPECT_EQ(resumed.iteration(), 2);
}

TEST(NonInitialisedTrainingTest, TheClassifiersLearnFromOneSampleOrOneClass)
{
  std::vector<DefenderSample> samples = demonstrations();
  samples.resize(10);
  for(DefenderSample& sample : samples)
    sample.action = DefenderAction::moveUp;
  for(const ClassifierKind kind : {ClassifierKind::decisionTree, ClassifierKind::randomForest})
  {
    PolicyLearnerSettings settings;
    settings.kind = kind;
    const DefenderPolicy policy = learnDefenderPolicy(samples, settings);
    EXPECT_EQ(policy.check(), "") << classifierName(kind);
    EXPECT_EQ(policy.decide(samples[3].features, shippedOwnGoal()), DefenderAction::moveUp) << classifierName(kind);
    const DefenderPolicy one = learnDefenderPolicy({samples[0]}, settings);
    EXPECT_EQ(one.check(), "") << classifierName(kind);
    EXPECT_EQ(one.decide(samples[5].features, shippedOwnGoal()), DefenderAction::moveUp) << classifierName(kind);
  }
}

TEST(NonInitialisedTrainingTest, AResumeWithTheOtherInitialisationIsRefusedNamingBoth)
{
  const MCSDAParameters parameters = small();
  MCSDATrainer none(model(), configDirectory(), parameters, 1, 1, TrainingInit::none), imitation(model(), configDirectory(), parameters, 1, 1);
  none.start();
  imitation.start(demonstrations());
  MCSDATrainer noneAgain(model(), configDirectory(), parameters, 1, 1, TrainingInit::none), imitationAgain(model(), configDirectory(), parameters, 1, 1);
  EXPECT_EQ(resumeError(imitationAgain, none.checkpoint(), demonstrations()),
    "the checkpoint is of a training with --init none, not --init imitation (give --init none to go on with it)");
  EXPECT_EQ(resumeError(noneAgain, imitation.checkpoint(), {}), "the checkpoint is of a training with --init imitation, not --init none (give --init imitation to go on with it)");
  EXPECT_EQ(MCSDATrainer::initMismatch(none.checkpoint(), TrainingInit::none), "");
  EXPECT_EQ(TrainingDescription::init(none.checkpoint().description), TrainingInit::none);
  EXPECT_EQ(TrainingDescription::init(imitation.checkpoint().description), TrainingInit::imitation);
}

TEST(NonInitialisedTrainingTest, TheDescriptionsDifferOnlyInTheInitialisation)
{
  const MCSDAParameters parameters = small();
  MCSDATrainer none(model(), configDirectory(), parameters, 1, 1, TrainingInit::none), imitation(model(), configDirectory(), parameters, 1, 1);
  const std::string withDemonstrations = imitation.description(demonstrations()), without = none.description({});
  EXPECT_EQ(withDemonstrations.find("init ="), std::string::npos) << "an imitation training is described as before there was a choice (its checkpoints resume)";
  EXPECT_NE(withDemonstrations.find(std::string(TrainingDescription::demonstrationsChecksum) + " = "), std::string::npos);
  EXPECT_EQ(without.find(TrainingDescription::demonstrationsChecksum), std::string::npos) << "no demonstrations";
  EXPECT_NE(without.find("\ninit = none\n"), std::string::npos) << without;
  const std::vector<std::string> differing = TrainingDescription::differing(withDemonstrations, without);
  EXPECT_EQ(differing, (std::vector<std::string>{TrainingDescription::demonstrationsChecksum, "init"}));
}
