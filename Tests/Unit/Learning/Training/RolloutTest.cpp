/**
 * @file RolloutTest.cpp
 *
 * Tests of the full-simulator rollouts and of the evaluation of actions: the learner walks as the
 * card walks in both teams' frames, rollouts are reproducible from their random generator, the
 * evaluator labels the obvious action, skips infeasible ones, sub-samples, and gives the same
 * values on any number of threads.
 */

#include "Learning/Training/Rollouts/FullSimulator/FullSimulatorRollout.h"
#include "Learning/Training/RolloutEvaluator.h"
#include "Unit/Learning/Training/TrainingTestSupport.h"
#include "Unit/TemporaryFolder.h"
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include "Tools/Messages.h"
#include <gtest/gtest.h>

using namespace TrainingTestSupport;

TEST(FullSimulatorRolloutTest, TheLearnerWalksItsActionsFieldAxisInItsOwnFrame)
{
  MCSDAParameters parameters = TrainingTestSupport::parameters();
  parameters.horizon = 2;
  const FullSimulatorRollout full(rolloutSettings(parameters), backendParameters<FullSimulatorParameters>("fullSimulator"));
  for(const int team : {0, 1})
  {
    // The learner at its own x -2000, the ball far to its left (own frame) so that it keeps walking.
    const Pose2f ownToWorld = SimModel::teamToWorld(team);
    const RolloutStart begin = start(ownToWorld * Vector2f(-2000.f, 0.f), ownToWorld * Vector2f(-2000.f, 2800.f), Vector2f::Zero(), team);
    EXPECT_NEAR((FullSimulatorRollout::features(begin.world, begin.learner, team).robot - Vector2f(-2000.f, 0.f)).norm(), 0.f, 0.1f);
    SimRandom random(1);
    WorldState end;
    full.rollout(begin, DefenderAction::moveLeft, constant(DefenderAction::moveLeft), random, &end);
    const Vector2f moved = FullSimulatorRollout::features(end, begin.learner, team).robot - Vector2f(-2000.f, 0.f);
    EXPECT_GT(moved.y(), 100.f) << "team " << team << ": moveLeft is +y in the own frame";
    EXPECT_LT(std::abs(moved.x()), 0.3f * moved.y()) << "team " << team;
    EXPECT_GT(end.time, begin.world.time + 900u);
  }
}

TEST(FullSimulatorRolloutTest, RolloutsAreReproducibleFromTheirGenerator)
{
  const FullSimulatorRollout full(rolloutSettings(), backendParameters<FullSimulatorParameters>("fullSimulator"));
  const RolloutStart begin = start(Vector2f(-2500.f, 500.f), Vector2f(-1000.f, -500.f), Vector2f(300.f, 200.f));
  const DefenderPolicy up = constant(DefenderAction::moveUp);
  SimRandom a(42), b(42);
  EXPECT_EQ(full.rollout(begin, DefenderAction::moveRight, up, a), full.rollout(begin, DefenderAction::moveRight, up, b));
  SimRandom c(42);
  const float towards = full.rollout(begin, DefenderAction::moveUp, up, c);
  SimRandom d(42);
  const float away = full.rollout(begin, DefenderAction::moveDown, up, d);
  EXPECT_GT(towards, away) << "walking towards the ball is worth more";
}

TEST(RolloutBackendsTest, TheBackEndsAreRegisteredByTheirConfigurationNames)
{
  EXPECT_EQ(RolloutBackends::names(), (std::vector<std::string>{"fullMatch", "fullSimulator", "simplified"}));
  EXPECT_FALSE(RolloutBackends::summary("simplified").empty());
  MCSDAParameters parameters = TrainingTestSupport::parameters();
  parameters.backend = "bogus";
  try
  {
    RolloutEvaluator(model(), parameters, 1);
    FAIL() << "an unknown back-end is refused";
  }
  catch(const std::invalid_argument& error)
  {
    EXPECT_NE(std::string(error.what()).find("unknown rollout back-end 'bogus' (there are: fullMatch, fullSimulator, simplified)"), std::string::npos) << error.what();
  }
}

TEST(RolloutBackendsTest, ABackEndsParameterFileIsReadStrictly)
{
  const TemporaryFolder temporary;
  const std::string folder = temporary.path("rolloutBackends");
  std::filesystem::create_directories(folder);
  File::writeAtomically(folder + "/simplified.cfg", "stepDuration = 50;\n");
  MCSDAParameters parameters = TrainingTestSupport::parameters();
  parameters.rolloutsDirectory = folder;
  try
  {
    RolloutEvaluator(model(), parameters, 1);
    FAIL() << "a file with missing attributes is refused";
  }
  catch(const ConfigError& error)
  {
    EXPECT_NE(std::string(error.what()).find(folder + "/simplified.cfg:"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("missing attribute 'learnerSpeed'"), std::string::npos) << error.what();
  }
  parameters.rolloutsDirectory = folder + "/none";
  EXPECT_THROW(RolloutEvaluator(model(), parameters, 1), UnreadableFileError) << "a missing file: the one wording of every reader";
}

TEST(RolloutEvaluatorTest, LabelsTheActionTowardsTheBallOnBothBackends)
{
  MCSDAParameters parameters = TrainingTestSupport::parameters();
  const std::vector<RolloutStart> states = {start(Vector2f(-3000.f, 0.f), Vector2f(-500.f, 0.f)), start(Vector2f(-2000.f, -1500.f), Vector2f(-2000.f, 1500.f)),
    start(Vector2f(2500.f, 0.f), Vector2f(-500.f, 0.f), Vector2f::Zero(), 1)};
  for(const char* backend : {"simplified", "fullSimulator"})
  {
    parameters.backend = backend;
    const RolloutEvaluator evaluator(model(), parameters, 2);
    const std::vector<ActionValues> values = evaluator.evaluate(states, constant(DefenderAction::stand), 1, 1);
    ASSERT_EQ(values.size(), states.size());
    EXPECT_EQ(values[0].best, DefenderAction::moveUp) << backend;
    EXPECT_EQ(values[1].best, DefenderAction::moveLeft) << backend;
    EXPECT_EQ(values[2].best, DefenderAction::moveUp) << "the second team's learner at world x 2500 walks to -x: its moveUp";
    EXPECT_EQ(values[0].bestValue, values[0].values[values[0].best]);
  }
}

TEST(RolloutEvaluatorTest, InfeasibleActionsAreNotEvaluatedAndSubsamplingDrawsTheGivenNumber)
{
  MCSDAParameters parameters = TrainingTestSupport::parameters();
  parameters.simulations = 2;
  const FieldDimensions& field = model().field;
  const RolloutStart corner = start(Vector2f(field.xPosOwnGroundLine + 100.f, field.yPosLeftSideline - 100.f), Vector2f(0.f, 0.f));
  const RolloutEvaluator all(model(), parameters, 1);
  const std::vector<ActionValues> values = all.evaluate({corner}, constant(DefenderAction::stand), 1, 1);
  EXPECT_TRUE(std::isnan(values[0].values[DefenderAction::moveLeft]));
  EXPECT_TRUE(std::isnan(values[0].values[DefenderAction::moveDown]));
  EXPECT_FALSE(std::isnan(values[0].values[DefenderAction::moveUp]));
  EXPECT_FALSE(std::isnan(values[0].values[DefenderAction::stand]));

  parameters.actionSubsample = 2;
  const RolloutEvaluator some(model(), parameters, 1);
  const RolloutStart middle = start(Vector2f(-1000.f, 0.f), Vector2f(0.f, 0.f));
  std::set<std::vector<DefenderAction::Action>> subsets;
  for(int index = 0; index < 20; ++index)
  {
    const std::vector<DefenderAction::Action> actions = some.actionsToEvaluate(middle, 1, 1, index);
    EXPECT_EQ(actions.size(), 2u);
    EXPECT_TRUE(std::is_sorted(actions.begin(), actions.end()));
    subsets.insert(actions);
  }
  EXPECT_GT(subsets.size(), 3u) << "different states draw different subsets";
}

TEST(RolloutEvaluatorTest, TheValuesDoNotDependOnTheNumberOfThreads)
{
  MCSDAParameters parameters = TrainingTestSupport::parameters();
  std::vector<RolloutStart> states;
  for(int i = 0; i < 6; ++i)
    states.push_back(start(Vector2f(-3000.f + 300.f * i, 200.f * i - 600.f), Vector2f(-500.f * i, 400.f), Vector2f(200.f, -100.f * i)));
  const DefenderPolicy up = constant(DefenderAction::moveUp);
  for(const char* backend : {"simplified", "fullSimulator"})
  {
    parameters.backend = backend;
    const std::vector<ActionValues> one = RolloutEvaluator(model(), parameters, 1).evaluate(states, up, 3, 7);
    const std::vector<ActionValues> two = RolloutEvaluator(model(), parameters, 2).evaluate(states, up, 3, 7);
    const std::vector<ActionValues> otherSeed = RolloutEvaluator(model(), parameters, 2).evaluate(states, up, 4, 7);
    bool differs = false;
    for(std::size_t s = 0; s < states.size(); ++s)
      FOREACH_ENUM(DefenderAction::Action, action)
      {
        EXPECT_EQ(one[s].values[action], two[s].values[action]);
        differs |= one[s].values[action] != otherSeed[s].values[action];
      }
    EXPECT_TRUE(differs) << "another seed draws other rollouts";
  }
}
