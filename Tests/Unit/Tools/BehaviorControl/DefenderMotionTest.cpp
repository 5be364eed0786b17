/**
 * @file DefenderMotionTest.cpp
 *
 * Tests of DefenderMotion, the one statement of how the MCSDA defender walks its actions: the
 * feasibility rule, and that the card on a robot and a full-simulator rollout request the same
 * walk for the same action in the same situation (both teams' frames, every action, near the
 * field lines too), with the parameters read from the card's own file.
 */

#include "Unit/Modules/BehaviorControl/BaselineTestSupport.h"
#include "Unit/Learning/Training/TrainingTestSupport.h"
#include "Learning/Training/Rollouts/FullSimulator/FullSimulatorRollout.h"
#include "Tools/BehaviorControl/DefenderMotion.h"
#include "Unit/ModifiedConfig.h"
#include <gtest/gtest.h>
#include <filesystem>
#include <set>

using namespace TrainingTestSupport;

TEST(DefenderMotionTest, MovesThatLeaveTheFieldAreNotFeasibleStandAlwaysIs)
{
  const FieldDimensions& field = model().field;
  DefenderMotionParameters parameters = TrainingTestSupport::parameters().motion;
  ASSERT_EQ(parameters.feasibilityLookahead, 300.f) << "the card's file";
  ASSERT_EQ(parameters.fieldMargin, 0.f);
  const Vector2f nearLeftLine(0.f, field.yPosLeftSideline - 100.f);
  EXPECT_FALSE(DefenderMotion::isFeasible(DefenderAction::moveLeft, nearLeftLine, field, parameters));
  EXPECT_TRUE(DefenderMotion::isFeasible(DefenderAction::moveRight, nearLeftLine, field, parameters));
  const Vector2f nearOwnGoalLine(field.xPosOwnGroundLine + 100.f, 0.f);
  EXPECT_FALSE(DefenderMotion::isFeasible(DefenderAction::moveDown, nearOwnGoalLine, field, parameters));
  EXPECT_TRUE(DefenderMotion::isFeasible(DefenderAction::stand, Vector2f(1e5f, 1e5f), field, parameters));
  parameters.fieldMargin = 250.f;
  EXPECT_TRUE(DefenderMotion::isFeasible(DefenderAction::moveLeft, nearLeftLine, field, parameters)) << "the margin allows it";
}

TEST(DefenderMotionTest, StandingTurnsOnlyToABallOffByMoreThanTheStandAngle)
{
  const FieldDimensions& field = model().field;
  const DefenderMotionParameters parameters = TrainingTestSupport::parameters().motion;
  EXPECT_TRUE(DefenderMotion::walk(DefenderAction::stand, Pose2f(), Vector2f(1000.f, 100.f), field, parameters).stand);
  const DefenderWalk turning = DefenderMotion::walk(DefenderAction::stand, Pose2f(), Vector2f(1000.f, 1000.f), field, parameters);
  EXPECT_FALSE(turning.stand);
  EXPECT_EQ(turning.speed.translation, Vector2f::Zero());
  EXPECT_NEAR(turning.speed.rotation, 1.f, 1e-6f) << "45 degrees times the gain 1.5, clipped to 1";
  const DefenderWalk infeasible = DefenderMotion::walk(DefenderAction::moveDown, Pose2f(field.xPosOwnGroundLine + 100.f, 0.f), Vector2f(1000.f, 0.f), field, parameters);
  EXPECT_TRUE(infeasible.stand) << "an infeasible move stands, as the ball is ahead";
}

TEST(DefenderMotionTest, TheCardAndAFullSimulatorRolloutWalkTheSameWayForTheSameAction)
{
  const MCSDAParameters parameters = TrainingTestSupport::parameters();
  const FullSimulatorRollout rollout(rolloutSettings(parameters), backendParameters<FullSimulatorParameters>("fullSimulator"));
  const float xLine = model().field.xPosOpponentGroundLine, yLine = model().field.yPosLeftSideline;
  std::set<int> actionsSeen;
  int standing = 0;
  // The hand-written policy stands in some of these states (the shipped one hardly ever stands).
  const ModifiedConfig config;
  std::filesystem::copy_file(std::string(MCSDA_SOURCE_DIR) + "/Tests/Data/Policies/handWritten.cfg", config.file("Policies/mcsdaDefender.cfg"),
    std::filesystem::copy_options::overwrite_existing);
  for(const Pose2f& pose : {Pose2f(0.f, -2000.f, 0.f), Pose2f(pi_2, -3000.f, 1000.f), Pose2f(-2.5f, -xLine + 150.f, -yLine + 150.f), Pose2f(0.3f, -1000.f, yLine - 100.f)})
    for(const Vector2f& ball : {Vector2f(0.f, 2000.f), Vector2f(-3500.f, 300.f), Vector2f(-500.f, -2500.f), Vector2f(2000.f, 0.f), Vector2f(pose.translation.x() + 1500.f, pose.translation.y() + 50.f)})
    {
      BaselineRobot defender(2, "MCSDA", config.directory());
      defender.setPose(pose);
      defender.seeBall(ball);
      defender.play();
      ASSERT_EQ(defender.card(), "MCSDADefenderCard/followPolicy");
      const DefenderAction::Action action = defender.robot.get<DefenderAction>("DefenderAction").chosenAction;
      actionsSeen.insert(action);
      for(const int team : {0, 1})
      {
        // The same situation in the world frame of either team's learner (no ball straight
        // behind the robot: turning left or right would then be a tie that rounding decides).
        const Pose2f ownToWorld = SimModel::teamToWorld(team);
        RolloutStart start = TrainingTestSupport::start(ownToWorld * pose.translation, ownToWorld * ball, Vector2f::Zero(), team);
        start.world.robots[start.learner].pose.rotation = Angle::normalize(pose.rotation + ownToWorld.rotation);
        const MotionRequest request = rollout.request(start.world, start.learner, team, action);
        const MotionRequest& card = defender.motion();
        ASSERT_EQ(request.motion, card.motion) << TypeRegistry::getEnumName(action) << " team " << team;
        standing += card.motion == MotionRequest::stand;
        if(card.motion == MotionRequest::walkAtRelativeSpeed)
        {
          EXPECT_NEAR(request.walkSpeed.rotation, card.walkSpeed.rotation, 1e-4f) << TypeRegistry::getEnumName(action) << " team " << team;
          EXPECT_NEAR((request.walkSpeed.translation - card.walkSpeed.translation).norm(), 0.f, 1e-4f) << TypeRegistry::getEnumName(action) << " team " << team;
        }
      }
    }
  EXPECT_GE(actionsSeen.size(), 3u) << "several actions compared";
  EXPECT_GT(standing, 0) << "standing compared too";
}

TEST(DefenderMotionTest, ParameterProblemsNameEachValueOutOfItsRange)
{
  DefenderMotionParameters parameters;
  parameters.walkSpeed = 1.f;
  parameters.turnGain = 1.5f;
  parameters.feasibilityLookahead = 300.f;
  parameters.fieldMargin = 0.f;
  parameters.standBallAngle = 10_deg;
  EXPECT_TRUE(DefenderMotion::parameterProblems(parameters).empty());
  parameters.walkSpeed = std::numeric_limits<float>::quiet_NaN();
  parameters.turnGain = -1.f;
  parameters.fieldMargin = std::numeric_limits<float>::infinity();
  const std::vector<DefenderMotion::ParameterProblem> problems = DefenderMotion::parameterProblems(parameters);
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_EQ(problems[0].attribute, "walkSpeed");
  EXPECT_EQ(problems[0].rule, "within (0, 1]");
  EXPECT_EQ(problems[1].attribute, "turnGain");
  EXPECT_EQ(problems[1].rule, ">= 0");
  EXPECT_EQ(problems[2].attribute, "fieldMargin");
}
