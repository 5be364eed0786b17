/**
 * @file CompatFixtureTest.cpp
 *
 * Runs the compatibility fixture in the host: the fixture module in the Default scenario's
 * module graph, and the fixture card through the behaviour framework, as a B-Human tree would.
 */

#include "Representations/BehaviorControl/ActivationGraph.h"
#include "Representations/BehaviorControl/CompatDefenderTarget.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Modeling/BallModel.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/MotionControl/MotionRequest.h"
#include "Tools/BehaviorControl/Framework/Card/Card.h"
#include "Tools/Global.h"
#include "Tools/Module/ModuleManager.h"
#include "Tools/Settings.h"
#include <gtest/gtest.h>

namespace
{
  /** The Default scenario's graph plus the fixture's provider. */
  struct CompatRobot
  {
    Settings settings;
    std::string config = std::string(MCSDA_SOURCE_DIR) + "/Config";
    Blackboard blackboard;
    std::unique_ptr<ModuleManager> modules;

    CompatRobot()
    {
      Global::Scope scope(settings, config);
      std::string path;
      ThreadsConfiguration configuration = ModuleManager::loadConfiguration(path);
      RepresentationProvider provider;
      provider.representation = "CompatDefenderTarget";
      provider.provider = "CompatDefenderTargetProvider";
      configuration.threads.front().representationProviders.push_back(provider);
      modules = std::make_unique<ModuleManager>(configuration, path);
      modules->instantiate(blackboard);
    }

    void frame(unsigned time)
    {
      Global::Scope scope(settings, config);
      blackboard.alloc<FrameInfo>("FrameInfo").time = time;
      modules->execute(blackboard);
    }
  };
}

TEST(CompatFixture, ModuleRunsInTheDefaultGraphAfterItsProviders)
{
  CompatRobot robot;
  std::vector<std::string> order;
  for(const ModuleManager::Node& node : robot.modules->getNodes())
    order.push_back(node.descriptor->name);
  const auto position = [&](const std::string& name) { return std::find(order.begin(), order.end(), name) - order.begin(); };
  ASSERT_LT(position("CompatDefenderTargetProvider"), static_cast<long>(order.size()));
  EXPECT_LT(position("FieldBallProvider"), position("CompatDefenderTargetProvider"));
  EXPECT_LT(position("ConfigurationDataProvider"), position("CompatDefenderTargetProvider"));
  // The card REQUIRES the target, so BehaviorControl runs after the fixture module.
  EXPECT_LT(position("CompatDefenderTargetProvider"), position("BehaviorControl"));

  // Ball at the centre spot, robot at the origin: the target lies on the ball-goal line.
  RobotPose& pose = robot.blackboard.alloc<RobotPose>("RobotPose");
  pose = Pose2f(0.f, 0.f, 0.f);
  BallModel& ball = robot.blackboard.alloc<BallModel>("BallModel");
  ball.estimate.position = Vector2f(2000.f, 1000.f);
  robot.frame(100);
  const CompatDefenderTarget& target = robot.blackboard.alloc<CompatDefenderTarget>("CompatDefenderTarget");
  const Vector2f goal(-4500.f, 0.f);
  const Vector2f toBall = Vector2f(2000.f, 1000.f) - goal;
  EXPECT_NEAR((target.position - goal).norm(), 2000.f, 1.f); // capped by maxDistanceToGoal
  EXPECT_NEAR(std::abs(toBall.x() * (target.position - goal).y() - toBall.y() * (target.position - goal).x()), 0.f, 1.f);
  EXPECT_EQ(target.ballZone, CompatDefenderTarget::opponentHalf);

  ball.estimate.position = Vector2f(-5000.f, 0.f);
  robot.frame(200);
  EXPECT_EQ(target.ballZone, CompatDefenderTarget::ownHalf);
}

TEST(CompatFixture, CardWalksToTheTargetAndWaitsThere)
{
  CompatRobot robot;
  Global::Scope global(robot.settings, robot.config);
  Blackboard::Scope scope(robot.blackboard);
  SkillRegistry skills({}, "skills.cfg");
  SkillRegistry::Scope skillScope(skills);
  CardRegistry cards;
  CardRegistry::Scope cardScope(cards);
  skills.checkImplemented();
  CardBase* card = cards.getCard("CompatDefenderCard");
  ASSERT_NE(card, nullptr);

  CompatDefenderTarget& target = robot.blackboard.alloc<CompatDefenderTarget>("CompatDefenderTarget");
  RobotPose& pose = robot.blackboard.alloc<RobotPose>("RobotPose");
  const MotionRequest& motion = robot.blackboard.alloc<MotionRequest>("MotionRequest");
  target.position = Vector2f(-3000.f, 500.f);
  pose = Pose2f(0.f, -1000.f, 0.f);

  unsigned time = 1000;
  auto play = [&]() {
    time += 100;
    skills.preProcess(time);
    cards.preProcess(time);
    card->call();
    cards.postProcess();
    skills.postProcess();
    return std::string(cards.activations.front().state ? cards.activations.front().state : "");
  };
  EXPECT_EQ(play(), "walkToTarget");
  EXPECT_EQ(motion.motion, MotionRequest::walkToPose);
  // The walk target is the target in robot coordinates.
  EXPECT_NEAR(motion.walkTarget.translation.x(), -2000.f, 1.f);
  EXPECT_NEAR(motion.walkTarget.translation.y(), 500.f, 1.f);

  pose = Pose2f(0.f, -3000.f, 450.f); // 50 mm from the target
  for(int i = 0; i < 10; ++i)
    play();
  EXPECT_EQ(play(), "waitAtTarget");
  EXPECT_EQ(motion.motion, MotionRequest::stand);

  pose = Pose2f(0.f, -2000.f, 450.f); // pushed away: walk again
  EXPECT_EQ(play(), "walkToTarget");
}
