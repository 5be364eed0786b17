/**
 * @file Tests/Unit/Learning/Training/WholeMatchTrainingTest.cpp
 *
 * What whole-match snapshots give the trainer: the rollout back-end fullMatch (the match plays on
 * from a snapshot before the decision, the evaluated action first) and roll-ins that start from a
 * bank of snapshots; both deterministic on any number of threads and across a resume.
 */

#include "Learning/Training/LearnerPolicy.h"
#include "Learning/Training/MCSDATrainer.h"
#include "Learning/Training/Rollouts/FullMatch/FullMatchRollout.h"
#include "Learning/Training/SnapshotBank.h"
#include "Unit/Learning/Training/TrainingTestSupport.h"
#include <gtest/gtest.h>
#include <set>

using namespace TrainingTestSupport;

namespace
{
  MCSDAParameters small(const std::string& backend, const std::string& rollInStart)
  {
    MCSDAParameters parameters = TrainingTestSupport::parameters();
    parameters.simulations = 2;
    parameters.rollInSteps = 3;
    parameters.maxWarmUp = 6000;
    parameters.backend = backend;
    parameters.rollInStart = rollInStart;
    parameters.bankSize = 6;
    parameters.bankMatches = 2;
    parameters.bankRefresh = 3;
    return parameters;
  }

  std::vector<DefenderSample> demonstrations()
  {
    return TrainingTestSupport::demonstrations(200, 23, [](const DefenderFeatures& features) {
      return features.ball.x() > features.robot.x() ? DefenderAction::moveUp : DefenderAction::moveDown;
    });
  }

  std::string train(const MCSDAParameters& parameters, int threads, int iterations)
  {
    MCSDATrainer trainer(model(), configDirectory(), parameters, 4, threads);
    trainer.start(demonstrations());
    for(int i = 0; i < iterations; ++i)
      trainer.iterate();
    return TrainerCheckpointFile::encode(trainer.checkpoint());
  }

  /** The states of a roll-in that takes match snapshots. */
  std::vector<RolloutStart> snapshotStates(const MCSDAParameters& parameters)
  {
    RollIn rollIn(model(), configDirectory(), parameters);
    rollIn.takeMatchSnapshots(true);
    return rollIn.play(constant(DefenderAction::moveUp), 9, 1);
  }
}

TEST(FullMatchRolloutTest, TheRollInTakesASnapshotBeforeEveryDecision)
{
  const MCSDAParameters parameters = small("fullMatch", "warmUp");
  const std::vector<RolloutStart> states = snapshotStates(parameters);
  ASSERT_EQ(static_cast<int>(states.size()), parameters.rollInSteps);
  for(const RolloutStart& state : states)
  {
    ASSERT_NE(state.match, nullptr);
    // Played on by one step, the snapshot is the state: the learner has decided as it did.
    const std::unique_ptr<Match> match = state.match->start();
    const DefenderAction& decision = match->robot(state.learner).process().get<DefenderAction>("DefenderAction");
    const unsigned before = decision.timeWhenDecided;
    match->step();
    EXPECT_NE(decision.timeWhenDecided, before);
    EXPECT_EQ(match->state().time, state.world.time);
    EXPECT_EQ(match->state().ball.position, state.world.ball.position);
    EXPECT_EQ(decision.features.robot, state.features.robot);
  }
  RollIn withoutSnapshots(model(), configDirectory(), parameters);
  EXPECT_EQ(withoutSnapshots.play(constant(DefenderAction::moveUp), 9, 1)[0].match, nullptr);
}

TEST(FullMatchRolloutTest, TheEvaluatedActionComesFirstAndReseedingGivesOtherFutures)
{
  const MCSDAParameters parameters = small("fullMatch", "warmUp");
  const std::vector<RolloutStart> states = snapshotStates(parameters);
  const RolloutSettings settings = RolloutEvaluator::settings(model(), parameters);
  FullMatchParameters reseeded, fixed;
  reseeded.reseed = true;
  fixed.reseed = false;
  const FullMatchRollout rollouts(settings, reseeded), withoutReseed(settings, fixed);
  const DefenderPolicy policy = constant(DefenderAction::stand);
  auto traced = [&](const FullMatchRollout& backend, DefenderAction::Action first, std::uint64_t seed) {
    SimRandom random(seed);
    RolloutTrace trace;
    const float value = backend.rollout(states[0], first, policy, random, &trace);
    EXPECT_EQ(trace.learner.size(), static_cast<std::size_t>(parameters.horizon + 1));
    EXPECT_FLOAT_EQ(trace.value, value);
    return trace;
  };
  // Moving up and moving down take the learner to different places in the first step; standing
  // after that, the distance stays.
  const RolloutTrace up = traced(rollouts, DefenderAction::moveUp, 1), down = traced(rollouts, DefenderAction::moveDown, 1);
  EXPECT_GT((up.learner[1] - down.learner[1]).norm(), 40.f);
  // The same stream gives the same future; another stream another one; without reseeding every stream the match's own.
  EXPECT_EQ(traced(rollouts, DefenderAction::moveUp, 1).ball, up.ball);
  EXPECT_NE(traced(rollouts, DefenderAction::moveUp, 2).learner, up.learner);
  EXPECT_EQ(traced(withoutReseed, DefenderAction::moveUp, 1).learner, traced(withoutReseed, DefenderAction::moveUp, 2).learner);
}

TEST(FullMatchRolloutTest, WithoutASnapshotItSaysSo)
{
  const MCSDAParameters parameters = small("fullMatch", "warmUp");
  FullMatchParameters backendParameters;
  backendParameters.reseed = true;
  const FullMatchRollout rollouts(RolloutEvaluator::settings(model(), parameters), backendParameters);
  SimRandom random(1);
  EXPECT_THROW(rollouts.rollout(start(Vector2f(-3000.f, 0.f), Vector2f(0.f, 0.f)), DefenderAction::stand, constant(DefenderAction::stand), random, nullptr), std::invalid_argument);
}

TEST(FullMatchRolloutTest, TheSameLabelsOnOneAndTwoThreads)
{
  const MCSDAParameters parameters = small("fullMatch", "warmUp");
  EXPECT_EQ(train(parameters, 1, 2), train(parameters, 2, 2));
}

TEST(SnapshotBankTest, AFillTakesItsSnapshotsAtWarmUpTimesWithBothKickOffs)
{
  const MCSDAParameters parameters = small("simplified", "snapshotBank");
  const RollIn rollIn(model(), configDirectory(), parameters);
  SnapshotBank bank(rollIn, parameters);
  bank.fill(constant(DefenderAction::stand), 3, 0, 2);
  ASSERT_EQ(static_cast<int>(bank.snapshots().size()), parameters.bankSize);
  std::set<int> kickOffs;
  for(const auto& snapshot : bank.snapshots())
  {
    EXPECT_LE(snapshot->match().statistics().playingTime(), static_cast<unsigned>(parameters.maxWarmUp) + 10u);
    kickOffs.insert(snapshot->match().state().game.firstKickOffTeam);
  }
  EXPECT_EQ(kickOffs.size(), 2u);
  // The same seed and fill on one thread give the same bank; a draw is a reseeded copy.
  SnapshotBank again(rollIn, parameters);
  again.fill(constant(DefenderAction::stand), 3, 0, 1);
  for(std::size_t i = 0; i < bank.snapshots().size(); ++i)
    EXPECT_EQ(again.snapshots()[i]->match().state().ball.position, bank.snapshots()[i]->match().state().ball.position);
  EXPECT_EQ(bank.draw(3, 1)->state().time, again.draw(3, 1)->state().time);
}

TEST(SnapshotBankTest, TrainingFromTheBankIsTheSameOnAnyNumberOfThreadsAndAfterAResume)
{
  const MCSDAParameters parameters = small("simplified", "snapshotBank");
  const std::string uninterrupted = train(parameters, 2, 5);
  EXPECT_EQ(train(parameters, 1, 5), uninterrupted);
  EXPECT_NE(train(small("simplified", "warmUp"), 2, 5), uninterrupted) << "the bank is another initial state distribution";
  // Resumed after iteration 2: iteration 3 draws from the first fill, made with iteration 0's policy, which is learned again.
  MCSDATrainer killed(model(), configDirectory(), parameters, 4, 2);
  killed.start(demonstrations());
  killed.iterate();
  killed.iterate();
  MCSDATrainer resumed(model(), configDirectory(), parameters, 4, 2);
  resumed.resume(killed.checkpoint(), demonstrations(), "demos.dat");
  for(int i = 0; i < 3; ++i)
    resumed.iterate();
  EXPECT_EQ(TrainerCheckpointFile::encode(resumed.checkpoint()), uninterrupted);
}
