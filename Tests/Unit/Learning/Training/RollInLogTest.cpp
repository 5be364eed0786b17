/**
 * @file RollInLogTest.cpp
 *
 * Tests of the recorded roll-ins (mcsda train --log): the log of an iteration holds its match and
 * the Monte Carlo search of every labelled state (values, K rollouts of H + 1 points starting at
 * the learner), agrees with the labels, is the same for the same seed, and does not change the
 * training; a log that cannot be written stops the iteration without changing the trainer.
 */

#include "Learning/SearchLog/SearchLog.h"
#include "Learning/Training/MCSDATrainer.h"
#include "Unit/Learning/Training/TrainingTestSupport.h"
#include "Unit/TemporaryFolder.h"
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

using namespace TrainingTestSupport;

namespace
{
  namespace fs = std::filesystem;

  MCSDAParameters small(const std::string& backend = "simplified")
  {
    MCSDAParameters parameters = TrainingTestSupport::parameters();
    parameters.simulations = 3;
    parameters.rollInSteps = 4;
    parameters.maxWarmUp = 3000;
    parameters.backend = backend;
    return parameters;
  }

  /** Demonstrations of a simple rule: walk level with the ball along the field. */
  std::vector<DefenderSample> demonstrations()
  {
    return TrainingTestSupport::demonstrations(200, 23, [](const DefenderFeatures& features) {
      const float dx = features.ball.x() - features.robot.x();
      return std::abs(dx) < 500.f ? DefenderAction::stand : dx > 0.f ? DefenderAction::moveUp
                                                                     : DefenderAction::moveDown;
    });
  }

  std::string bytes(const std::string& path)
  {
    std::ifstream file(path, std::ios::binary);
    std::ostringstream content;
    content << file.rdbuf();
    return content.str();
  }

  /** A recorded roll-in read whole, with its searches. */
  struct RecordedLog
  {
    explicit RecordedLog(const std::string& path) : match(SearchLog::read(path, searches)) {}

    std::vector<MatchLogSearch> searches;
    MatchLog match;
  };

  const MatchLogFrame* frameAt(const MatchLog& log, std::uint32_t time)
  {
    for(const MatchLogFrame& frame : log.frames)
      if(frame.time == time)
        return &frame;
    return nullptr;
  }

  /** Checks a recorded roll-in against the trainer that recorded it (its last iteration). */
  void expectLogMatchesTheIteration(const RecordedLog& log, const MCSDATrainer& trainer, const MCSDAParameters& parameters)
  {
    const int learner = model().robotIndex(0, model().defenderNumber);
    ASSERT_EQ(log.searches.size(), trainer.lastStates().size());
    for(std::size_t s = 0; s < log.searches.size(); ++s)
    {
      const MatchLogSearch& search = log.searches[s];
      const RolloutStart& state = trainer.lastStates()[s];
      const ActionValues& values = trainer.lastValues()[s];
      EXPECT_EQ(search.time, state.world.time);
      EXPECT_EQ(search.iteration, trainer.iteration());
      EXPECT_EQ(search.robot, learner);
      EXPECT_EQ(search.best, values.best) << "the search's best action is the label";
      const DefenderSample& label = trainer.dataset()[trainer.dataset().size() - trainer.lastStates().size() + s];
      EXPECT_EQ(search.best, label.action);
      const MatchLogFrame* frame = frameAt(log.match, search.time);
      ASSERT_NE(frame, nullptr) << "a frame at every decision";
      EXPECT_EQ(search.policyAction, frame->robots[learner].action) << "the policy's action is the one the learner played";
      std::size_t evaluated = 0;
      FOREACH_ENUM(DefenderAction::Action, action)
      {
        if(!std::isnan(values.values[action]))
          ++evaluated;
      }
      ASSERT_EQ(search.actions.size(), evaluated);
      for(const MatchLogActionValue& action : search.actions)
      {
        EXPECT_FLOAT_EQ(action.value, values.values[action.action]);
        ASSERT_EQ(static_cast<int>(action.rollouts.size()), parameters.simulations);
        float sum = 0.f;
        for(const MatchLogRollout& rollout : action.rollouts)
        {
          ASSERT_EQ(static_cast<int>(rollout.learner.size()), parameters.horizon + 1);
          ASSERT_EQ(rollout.ball.size(), rollout.learner.size());
          EXPECT_NEAR(rollout.learner[0].x, frame->robots[learner].x, 1.f) << "every rollout starts at the learner";
          EXPECT_NEAR(rollout.learner[0].y, frame->robots[learner].y, 1.f);
          EXPECT_LT(std::hypot(rollout.ball[0].x - frame->ballX, rollout.ball[0].y - frame->ballY), 6.f * parameters.ballPositionNoise) << "... and the ball near the true one";
          sum += rollout.value;
        }
        EXPECT_NEAR(sum / static_cast<float>(parameters.simulations), action.value, 1e-4f * std::abs(action.value)) << "V(s, a) is the mean of the rollouts";
      }
    }
  }

  /** The mean first step of an action's rollouts over all searches (world frame, mm). */
  Vector2f meanFirstStep(const RecordedLog& log, DefenderAction::Action of)
  {
    Vector2f sum = Vector2f::Zero();
    int count = 0;
    for(const MatchLogSearch& search : log.searches)
      for(const MatchLogActionValue& action : search.actions)
        if(action.action == of)
          for(const MatchLogRollout& rollout : action.rollouts)
          {
            sum += Vector2f(rollout.learner[1].x - rollout.learner[0].x, rollout.learner[1].y - rollout.learner[0].y);
            ++count;
          }
    return count ? Vector2f(sum / static_cast<float>(count)) : Vector2f::Zero();
  }
}

TEST(RollInLogTest, HoldsTheSearchOfEveryLabelledStateAndLeavesTheTrainingAsItIs)
{
  const TemporaryFolder folder;
  const MCSDAParameters parameters = small();
  MCSDATrainer logged(model(), configDirectory(), parameters, 4, 2), plain(model(), configDirectory(), parameters, 4, 2);
  logged.start(demonstrations());
  plain.start(demonstrations());
  for(int i = 1; i <= 2; ++i)
  {
    const MCSDATrainer::RollInLog log = {folder.path("iteration" + std::to_string(i) + ".log"), configDirectory() + "/Scenes/Game5vs5.ros2", "test"};
    logged.iterate(&log);
    plain.iterate();
    const RecordedLog read(log.path);
    EXPECT_EQ(read.match.header.scene, "Config/Scenes/Game5vs5.ros2") << "relative to the project root";
    EXPECT_NE(read.match.header.sceneCrc, 0u);
    EXPECT_EQ(read.match.header.created, "test");
    expectLogMatchesTheIteration(read, logged, parameters);
    for(const ActionValues& values : logged.lastValues())
      for(const std::vector<RolloutTrace>& traces : values.traces)
        EXPECT_TRUE(traces.empty()) << "the courses are not kept once written";
  }
  ASSERT_EQ(logged.dataset().size(), plain.dataset().size());
  for(std::size_t i = 0; i < plain.dataset().size(); ++i)
  {
    EXPECT_EQ(logged.dataset()[i].action, plain.dataset()[i].action) << i;
    EXPECT_EQ(logged.dataset()[i].features.robot, plain.dataset()[i].features.robot) << i;
  }
  EXPECT_EQ(logged.checkpoint().meanValues, plain.checkpoint().meanValues);

  // The moves go where their actions point (the first team plays towards +x).
  const RecordedLog second(folder.path("iteration2.log"));
  EXPECT_GT(meanFirstStep(second, DefenderAction::moveUp).x(), 40.f);
  EXPECT_LT(meanFirstStep(second, DefenderAction::moveDown).x(), -40.f);
  EXPECT_LT(meanFirstStep(second, DefenderAction::stand).norm(), 1.f);
}

TEST(RollInLogTest, FullSimulatorRolloutsAreRecordedToo)
{
  const TemporaryFolder folder;
  MCSDAParameters parameters = small("fullSimulator");
  parameters.simulations = 2;
  parameters.rollInSteps = 2;
  MCSDATrainer trainer(model(), configDirectory(), parameters, 9, 2);
  trainer.start(demonstrations());
  const MCSDATrainer::RollInLog log = {folder.path("full.log"), configDirectory() + "/Scenes/Game5vs5.ros2", "full"};
  trainer.iterate(&log);
  const RecordedLog read(log.path);
  expectLogMatchesTheIteration(read, trainer, parameters);
  // The simulated walk keeps some of the speed it had (so stand moves too); each move adds its own direction.
  const Vector2f stand = meanFirstStep(read, DefenderAction::stand);
  EXPECT_GT(meanFirstStep(read, DefenderAction::moveUp).x(), stand.x() + 5.f);
  EXPECT_LT(meanFirstStep(read, DefenderAction::moveDown).x(), stand.x() - 5.f);
  EXPECT_GT(meanFirstStep(read, DefenderAction::moveLeft).y(), stand.y() + 5.f);
}

TEST(RollInLogTest, TheSameSeedGivesTheSameLog)
{
  const TemporaryFolder folder;
  const MCSDAParameters parameters = small();
  std::string files[2];
  for(int run = 0; run < 2; ++run)
  {
    MCSDATrainer trainer(model(), configDirectory(), parameters, 11, run + 1);
    trainer.start(demonstrations());
    files[run] = folder.path("run" + std::to_string(run) + ".log");
    const MCSDATrainer::RollInLog log = {files[run], "scene.ros2", "same"};
    trainer.iterate(&log);
  }
  const std::string first = bytes(files[0]);
  EXPECT_GT(first.size(), 1000u);
  EXPECT_EQ(first, bytes(files[1])) << "on 1 and on 2 threads";
}

TEST(RollInLogTest, AnUnwritableLogStopsTheIterationAndChangesNothing)
{
  const TemporaryFolder folder;
  const MCSDAParameters parameters = small();
  MCSDATrainer trainer(model(), configDirectory(), parameters, 4, 2), plain(model(), configDirectory(), parameters, 4, 2);
  trainer.start(demonstrations());
  plain.start(demonstrations());
  const MCSDATrainer::RollInLog log = {folder.path("missing/iteration1.log"), "scene.ros2", ""};
  try
  {
    trainer.iterate(&log);
    ADD_FAILURE() << "a log in a missing folder was written";
  }
  catch(const std::runtime_error& error)
  {
    EXPECT_NE(std::string(error.what()).find("missing/iteration1.log"), std::string::npos) << error.what();
  }
  EXPECT_EQ(trainer.iteration(), 0);
  EXPECT_EQ(trainer.dataset().size(), plain.dataset().size());
  trainer.iterate();
  plain.iterate();
  EXPECT_EQ(trainer.checkpoint().meanValues, plain.checkpoint().meanValues) << "the next iteration is the one it would have been";
  EXPECT_FALSE(fs::exists(folder.path("missing")));
}
