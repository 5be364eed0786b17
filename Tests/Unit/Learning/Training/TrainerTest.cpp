/**
 * @file TrainerTest.cpp
 *
 * Tests of the MCSDA trainer: the roll-in plays with the given policy and yields T states of
 * PLAYING; iterations aggregate T labels each and retrain; the same seed gives the same policy
 * on any number of threads; a training resumed from a checkpoint file ends exactly as an
 * uninterrupted one; checkpoints with other parameters are refused; bad checkpoint files give
 * byte-offset errors.
 */

#include "Learning/Training/LearnerPolicy.h"
#include "Learning/Training/MCSDATrainer.h"
#include "Platform/File.h"
#include "Unit/Learning/Training/TrainingTestSupport.h"
#include "Unit/TemporaryFolder.h"
#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>

using namespace TrainingTestSupport;

namespace
{
  /** Small but real: T = 4 states, K = 2. */
  MCSDAParameters small()
  {
    MCSDAParameters parameters = TrainingTestSupport::parameters();
    parameters.simulations = 2;
    parameters.rollInSteps = 4;
    parameters.maxWarmUp = 4000;
    return parameters;
  }

  /** Demonstrations of a simple rule: walk level with the ball across the field. */
  std::vector<DefenderSample> demonstrations()
  {
    return TrainingTestSupport::demonstrations(300, 17, [](const DefenderFeatures& features) {
      const float dy = features.ball.y() - features.robot.y();
      return std::abs(dy) < 300.f ? DefenderAction::stand : dy > 0.f ? DefenderAction::moveLeft
                                                                     : DefenderAction::moveRight;
    });
  }
}

TEST(RollInTest, TheLearnerPlaysTheInstalledPolicy)
{
  MatchSetup setup;
  setup.configDirectory = configDirectory();
  setup.scenarios = {"MCSDA", "DirectAttack"};
  setup.startPlaying = true;
  Match match(setup, model());
  const int learner = model().robotIndex(0, model().defenderNumber);
  installPolicy(match, learner, constant(DefenderAction::moveRight));
  const DefenderAction& decision = match.robot(learner).process().get<DefenderAction>("DefenderAction");
  const unsigned first = decision.timeWhenDecided;
  while(decision.timeWhenDecided == first && match.step())
    continue;
  EXPECT_EQ(decision.chosenAction, DefenderAction::moveRight);
  EXPECT_EQ(match.state().game.state, STATE_PLAYING) << "startPlaying skips INITIAL, READY and SET";
}

TEST(RollInTest, YieldsTStatesOfPlayWithThePerceivedFeaturesDeterministically)
{
  const MCSDAParameters parameters = small();
  const RollIn rollIn(model(), configDirectory(), parameters);
  const DefenderPolicy policy = constant(DefenderAction::moveUp);
  const std::vector<RolloutStart> states = rollIn.play(policy, 5, 3);
  ASSERT_EQ(static_cast<int>(states.size()), parameters.rollInSteps);
  for(const RolloutStart& state : states)
  {
    EXPECT_EQ(state.world.game.state, STATE_PLAYING);
    EXPECT_EQ(state.learner, model().robotIndex(0, model().defenderNumber));
    EXPECT_LT((state.features.robot - state.world.robots[state.learner].pose.translation).norm(), 400.f) << "what it perceived is close to the truth";
  }
  for(std::size_t i = 1; i < states.size(); ++i)
    EXPECT_GE(states[i].world.time, states[i - 1].world.time + static_cast<unsigned>(parameters.decisionPeriod) - 50u) << "one state per decision";
  const std::vector<RolloutStart> again = rollIn.play(policy, 5, 3);
  ASSERT_EQ(again.size(), states.size());
  for(std::size_t i = 0; i < states.size(); ++i)
  {
    EXPECT_EQ(again[i].world.time, states[i].world.time);
    EXPECT_EQ(again[i].features.robot, states[i].features.robot);
  }
  // Another iteration plays another match (its seed is another stream index): somewhere in its T
  // states the world differs (the first state may be the kick-off of both).
  const std::vector<RolloutStart> other = rollIn.play(policy, 5, 4);
  ASSERT_EQ(other.size(), states.size());
  bool differs = false;
  for(std::size_t i = 0; i < states.size(); ++i)
    differs = differs || other[i].world.time != states[i].world.time || other[i].world.ball.position != states[i].world.ball.position ||
      other[i].world.robots[other[i].learner].pose.translation != states[i].world.robots[states[i].learner].pose.translation;
  EXPECT_TRUE(differs) << "another iteration, another roll-in";
}

TEST(MCSDATrainerTest, IterationsAggregateTLabelsAndRetrain)
{
  const MCSDAParameters parameters = small();
  MCSDATrainer trainer(model(), configDirectory(), parameters, 1, 2);
  trainer.start(demonstrations());
  EXPECT_EQ(trainer.iteration(), 0);
  EXPECT_EQ(trainer.policy().iteration, 0);
  EXPECT_TRUE(trainer.policy().check().empty());
  for(int i = 1; i <= 3; ++i)
  {
    trainer.iterate();
    EXPECT_EQ(trainer.iteration(), i);
    EXPECT_EQ(trainer.dataset().size(), 300u + static_cast<std::size_t>(i * parameters.rollInSteps));
    EXPECT_EQ(trainer.policy().iteration, i);
    ASSERT_EQ(trainer.lastValues().size(), static_cast<std::size_t>(parameters.rollInSteps));
    for(std::size_t s = 0; s < trainer.lastStates().size(); ++s)
    {
      const DefenderSample& label = trainer.dataset()[trainer.dataset().size() - parameters.rollInSteps + s];
      EXPECT_EQ(label.source, DefenderSample::mcsda);
      EXPECT_EQ(label.iteration, static_cast<std::uint32_t>(i));
      EXPECT_EQ(label.action, trainer.lastValues()[s].best);
      EXPECT_EQ(label.features.robot, trainer.lastStates()[s].features.robot);
      FOREACH_ENUM(DefenderAction::Action, action)
      {
        if(!std::isnan(trainer.lastValues()[s].values[action]))
        {
          EXPECT_LE(trainer.lastValues()[s].values[action], trainer.lastValues()[s].bestValue);
        }
      }
    }
  }
  ASSERT_EQ(trainer.checkpoint().meanValues.size(), 3u);
  EXPECT_GT(trainer.checkpoint().meanValues[0], 0.f);
  EXPECT_LE(trainer.checkpoint().meanValues[0], static_cast<float>(parameters.horizon));
}

TEST(MCSDATrainerTest, TheSameSeedGivesTheSamePolicyOnAnyNumberOfThreads)
{
  const MCSDAParameters parameters = small();
  MCSDATrainer one(model(), configDirectory(), parameters, 3, 1), two(model(), configDirectory(), parameters, 3, 2), other(model(), configDirectory(), parameters, 4, 2);
  for(MCSDATrainer* trainer : {&one, &two, &other})
  {
    trainer->start(demonstrations());
    trainer->iterate();
    trainer->iterate();
  }
  EXPECT_EQ(TrainerCheckpointFile::encode(one.checkpoint()), TrainerCheckpointFile::encode(two.checkpoint()));
  EXPECT_NE(DefenderDataset::encode(one.dataset()), DefenderDataset::encode(other.dataset())) << "another seed, other roll-ins";
}

TEST(MCSDATrainerTest, AResumedTrainingEndsAsAnUninterruptedOne)
{
  const MCSDAParameters parameters = small();
  MCSDATrainer uninterrupted(model(), configDirectory(), parameters, 2, 2);
  uninterrupted.start(demonstrations());
  for(int i = 0; i < 4; ++i)
    uninterrupted.iterate();

  const TemporaryFolder folder;
  const std::string file = folder.path("mcsdaResumeTest.dat");
  {
    MCSDATrainer killed(model(), configDirectory(), parameters, 2, 1);
    killed.start(demonstrations());
    killed.iterate();
    killed.iterate();
    TrainerCheckpointFile::write(file, killed.checkpoint());
    killed.iterate(); // lost: the process dies before the next checkpoint
  }
  MCSDATrainer resumed(model(), configDirectory(), parameters, 2, 2);
  resumed.resume(TrainerCheckpointFile::read(file), demonstrations(), "demos.dat");
  EXPECT_EQ(resumed.iteration(), 2);
  resumed.iterate();
  resumed.iterate();
  EXPECT_EQ(TrainerCheckpointFile::encode(resumed.checkpoint()), TrainerCheckpointFile::encode(uninterrupted.checkpoint()));
  std::remove(file.c_str());
}

TEST(MCSDATrainerTest, ACheckpointOfOtherParametersOrSeedIsRefused)
{
  const MCSDAParameters parameters = small();
  MCSDATrainer trainer(model(), configDirectory(), parameters, 2, 1);
  trainer.start(demonstrations());
  MCSDAParameters changed = parameters;
  changed.horizon = 4;
  MCSDATrainer otherParameters(model(), configDirectory(), changed, 2, 1), otherSeed(model(), configDirectory(), parameters, 3, 1);
  EXPECT_THROW(otherParameters.resume(trainer.checkpoint(), demonstrations(), "demos.dat"), std::runtime_error);
  EXPECT_THROW(otherSeed.resume(trainer.checkpoint(), demonstrations(), "demos.dat"), std::runtime_error);
  EXPECT_THROW(trainer.start({}), std::invalid_argument);
}

namespace
{
  /** What resume throws ("resumed" if it does not). */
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

TEST(MCSDATrainerTest, ARefusedResumeNamesEachDifferingValueWithBoth)
{
  const MCSDAParameters parameters = small();
  MCSDATrainer trainer(model(), configDirectory(), parameters, 2, 1);
  trainer.start(demonstrations());
  MCSDAParameters changed = parameters;
  changed.simulations = 5;
  changed.motion.walkSpeed = 0.25f;
  MCSDATrainer otherParameters(model(), configDirectory(), changed, 3, 1);
  const std::string error = resumeError(otherParameters, trainer.checkpoint(), demonstrations());
  EXPECT_NE(error.find("seed 2 in the checkpoint, 3 now"), std::string::npos) << error;
  EXPECT_NE(error.find("simulations 2 in the checkpoint, 5 now"), std::string::npos) << error;
  EXPECT_NE(error.find("motion.walkSpeed "), std::string::npos) << error;
  EXPECT_EQ(error.find("horizon"), std::string::npos) << "only what differs: " << error;
}

TEST(MCSDATrainerTest, OtherDemonstrationsAreRefusedByName)
{
  const MCSDAParameters parameters = small();
  MCSDATrainer trainer(model(), configDirectory(), parameters, 2, 1), again(model(), configDirectory(), parameters, 2, 1);
  trainer.start(demonstrations());
  std::vector<DefenderSample> other = demonstrations();
  other[7].action = other[7].action == DefenderAction::stand ? DefenderAction::moveUp : DefenderAction::stand;
  const std::string error = resumeError(again, trainer.checkpoint(), other);
  EXPECT_NE(error.find("the CRC-32 of the demonstrations (demos.dat)"), std::string::npos) << error;
  EXPECT_EQ(resumeError(again, trainer.checkpoint(), demonstrations()), "resumed");
}

TEST(MCSDATrainerTest, AFinishedTrainingGoesOnToMoreIterations)
{
  MCSDAParameters two = small(), three = small();
  two.iterations = 2;
  three.iterations = 3;
  MCSDATrainer uninterrupted(model(), configDirectory(), three, 2, 1), finished(model(), configDirectory(), two, 2, 1);
  uninterrupted.start(demonstrations());
  finished.start(demonstrations());
  for(int i = 0; i < 3; ++i)
    uninterrupted.iterate();
  finished.iterate();
  finished.iterate();
  MCSDATrainer extended(model(), configDirectory(), three, 2, 1);
  EXPECT_EQ(resumeError(extended, finished.checkpoint(), demonstrations()), "resumed") << "the iteration count is not part of the fingerprint";
  extended.iterate();
  EXPECT_EQ(TrainerCheckpointFile::encode(extended.checkpoint()), TrainerCheckpointFile::encode(uninterrupted.checkpoint()));
}

TEST(TrainerCheckpointTest, RoundTripAndByteOffsetErrors)
{
  TrainerCheckpoint checkpoint;
  checkpoint.fingerprint = 0x1234567890abcdefull;
  checkpoint.seed = 9;
  checkpoint.iteration = 2;
  checkpoint.description = "horizon = 3\n";
  checkpoint.meanValues = {1.5f, 2.25f};
  checkpoint.policy = constant(DefenderAction::moveLeft);
  checkpoint.policy.name = "test policy";
  checkpoint.policy.iteration = 2;
  checkpoint.dataset = demonstrations();
  const std::string bytes = TrainerCheckpointFile::encode(checkpoint);
  const TrainerCheckpoint back = TrainerCheckpointFile::decode(bytes, "x.dat");
  EXPECT_EQ(TrainerCheckpointFile::encode(back), bytes);
  EXPECT_EQ(back.policy.name, "test policy");
  EXPECT_EQ(back.meanValues, checkpoint.meanValues);
  EXPECT_EQ(back.description, checkpoint.description);

  const auto error = [](const std::string& data) {
    try
    {
      TrainerCheckpointFile::decode(data, "x.dat");
    }
    catch(const DatasetError& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("MCSDADAT"), "x.dat: byte 0: not an MCSDA training checkpoint (no MCSDACKP header)");
  std::string flipped = bytes;
  flipped[200] ^= 0x10;
  EXPECT_EQ(error(flipped), "x.dat: byte " + std::to_string(bytes.size() - 4) + ": checksum mismatch (corrupted or truncated)");
  EXPECT_NE(error(bytes.substr(0, bytes.size() - 7)).find("checksum mismatch"), std::string::npos);
  std::string version = bytes;
  version[8] = 1;
  EXPECT_NE(error(version).find("byte 8: checkpoint format version 1 is not supported (this is version 2)"), std::string::npos) << "the old format is refused clearly";
  version[8] = 7;
  EXPECT_NE(error(version).find("byte 8: checkpoint format version 7 is not supported"), std::string::npos);

  const TemporaryFolder folder;
  const std::string file = folder.path("mcsdaCheckpointTest.dat");
  TrainerCheckpointFile::write(file, checkpoint);
  EXPECT_EQ(TrainerCheckpointFile::encode(TrainerCheckpointFile::read(file)), bytes);
  for(const auto& entry : std::filesystem::directory_iterator(folder.root()))
    EXPECT_EQ(entry.path().filename().string().find("mcsdaCheckpointTest.dat.tmp"), std::string::npos) << "written atomically: no temporary file left";
  std::remove(file.c_str());
}

TEST(MCSDATrainerTest, TheImitationSetIsADeterministicDrawInFileOrder)
{
  std::vector<DefenderSample> demonstrations(50);
  for(std::size_t i = 0; i < demonstrations.size(); ++i)
    demonstrations[i].iteration = static_cast<unsigned>(i); // marks the file position
  const std::vector<DefenderSample> drawn = MCSDATrainer::imitationSet(demonstrations, 20, 7);
  ASSERT_EQ(drawn.size(), 20u);
  for(std::size_t i = 1; i < drawn.size(); ++i)
    EXPECT_LT(drawn[i - 1].iteration, drawn[i].iteration) << "distinct, in file order";
  const std::vector<DefenderSample> again = MCSDATrainer::imitationSet(demonstrations, 20, 7);
  const std::vector<DefenderSample> otherSeed = MCSDATrainer::imitationSet(demonstrations, 20, 8);
  bool sameAgain = true, sameOther = true;
  for(std::size_t i = 0; i < drawn.size(); ++i)
  {
    sameAgain = sameAgain && again[i].iteration == drawn[i].iteration;
    sameOther = sameOther && otherSeed[i].iteration == drawn[i].iteration;
  }
  EXPECT_TRUE(sameAgain);
  EXPECT_FALSE(sameOther) << "another seed draws another set";
  EXPECT_EQ(MCSDATrainer::imitationSet(demonstrations, 0, 7).size(), 50u) << "0: all";
  EXPECT_EQ(MCSDATrainer::imitationSet(demonstrations, 80, 7).size(), 50u) << "not more than there are";
}

namespace
{
  /** A valid checkpoint of `iterations` iterations with these mean values. */
  TrainerCheckpoint checkpointOf(int iterations, const std::vector<float>& means)
  {
    TrainerCheckpoint checkpoint;
    checkpoint.seed = 1;
    checkpoint.iteration = iterations;
    checkpoint.meanValues = means;
    checkpoint.policy = constant(DefenderAction::stand);
    checkpoint.policy.iteration = iterations;
    checkpoint.dataset = demonstrations();
    return checkpoint;
  }

  std::string decodeError(const TrainerCheckpoint& checkpoint)
  {
    try
    {
      TrainerCheckpointFile::decode(TrainerCheckpointFile::encode(checkpoint), "x.dat");
    }
    catch(const DatasetError& error)
    {
      return error.what();
    }
    return "no error";
  }
}

TEST(TrainerCheckpointTest, TheIterationCountAndTheMeansAreChecked)
{
  EXPECT_EQ(decodeError(checkpointOf(2, {1.f, 2.f})), "no error");
  EXPECT_EQ(decodeError(checkpointOf(TrainerCheckpointFile::maxIterations + 1, {})), "x.dat: byte 28: the iteration count 1000001 must be at most 1000000");
  EXPECT_EQ(decodeError(checkpointOf(3, {1.f, 2.f})), "x.dat: byte 36: the count of mean values 2 must be the iteration count, 3");
  EXPECT_EQ(decodeError(checkpointOf(2, {1.f, std::nanf("")})), "x.dat: byte 44: the mean value of iteration 2 (nan) must be finite");
  TrainerCheckpoint policyOfAnother = checkpointOf(2, {1.f, 2.f});
  policyOfAnother.policy.iteration = 500;
  EXPECT_NE(decodeError(policyOfAnother).find("the policy's iteration 500 must be the checkpoint's, 2"), std::string::npos);
  TrainerCheckpoint laterSamples = checkpointOf(2, {1.f, 2.f});
  laterSamples.dataset[5].iteration = 3;
  EXPECT_NE(decodeError(laterSamples).find("sample 5's iteration 3 must be at most the checkpoint's, 2"), std::string::npos);
}
