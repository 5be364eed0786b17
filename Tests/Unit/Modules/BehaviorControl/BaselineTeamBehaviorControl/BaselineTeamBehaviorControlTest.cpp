/**
 * @file BaselineTeamBehaviorControlTest.cpp
 *
 * The role assignment of the baseline teams (BaselineTeamBehaviorControl in the Default
 * scenario): goalkeeper by number, the closest field player but the defender plays the ball, with
 * hysteresis and a tie-break by number, supporters in ascending number, penalised robots ignored.
 */

#include "Unit/Modules/BehaviorControl/BaselineTestSupport.h"
#include <gtest/gtest.h>

TEST(BaselineTeamBehaviorControl, IsTheDefaultProviderOfTheTeamBehaviorStatus)
{
  BaselineRobot robot(3);
  bool found = false;
  for(const ModuleManager::Node& node : robot.robot.getModules().getNodes())
    for(const ModuleBase::Info& info : node.provides)
      if(std::string(info.representation) == "TeamBehaviorStatus")
      {
        EXPECT_EQ(std::string(node.descriptor->name), "BaselineTeamBehaviorControl");
        found = true;
      }
  EXPECT_TRUE(found);
}

TEST(BaselineTeamBehaviorControl, PlayerOneIsTheGoalkeeperEvenNextToTheBall)
{
  BaselineRobot robot(1);
  robot.setPose(Pose2f(0.f, -4000.f, 0.f));
  robot.seeBall(Vector2f(-3900.f, 0.f));
  robot.addTeammate(3, Pose2f(0.f, 0.f, 0.f));
  robot.play();
  EXPECT_EQ(robot.role().role, PlayerRole::goalkeeper);
  EXPECT_EQ(robot.role().numOfActiveSupporters, 0);
}

TEST(BaselineTeamBehaviorControl, TheClosestFieldPlayerButTheDefenderPlaysTheBall)
{
  // The ball at the centre spot: the defender (2) and the goalkeeper (1) are closest, then 3.
  BaselineRobot robot(4);
  robot.setPose(Pose2f(0.f, -2000.f, 0.f));
  robot.seeBall(Vector2f::Zero());
  robot.addTeammate(1, Pose2f(0.f, -500.f, 0.f));
  robot.addTeammate(2, Pose2f(0.f, -100.f, 0.f));
  robot.addTeammate(3, Pose2f(0.f, -1000.f, 0.f));
  robot.addTeammate(5, Pose2f(0.f, -3000.f, 0.f));
  robot.play();
  EXPECT_EQ(robot.role().role, PlayerRole::supporter1); // 2 is supporter0, 4 supporter1, 5 supporter2
  EXPECT_EQ(robot.role().numOfActiveSupporters, 3);

  BaselineRobot three(3);
  three.setPose(Pose2f(0.f, -1000.f, 0.f));
  three.seeBall(Vector2f::Zero());
  three.addTeammate(2, Pose2f(0.f, -100.f, 0.f));
  three.addTeammate(4, Pose2f(0.f, -2000.f, 0.f));
  three.play();
  EXPECT_EQ(three.role().role, PlayerRole::ballPlayer);

  BaselineRobot defender(2);
  defender.setPose(Pose2f(0.f, -100.f, 0.f));
  defender.seeBall(Vector2f::Zero());
  defender.addTeammate(3, Pose2f(0.f, -1000.f, 0.f));
  defender.play();
  EXPECT_EQ(defender.role().role, PlayerRole::supporter0);
}

TEST(BaselineTeamBehaviorControl, TheBallPlayerKeepsItsRoleWithinTheHysteresis)
{
  BaselineRobot robot(4);
  robot.setPose(Pose2f(0.f, -1000.f, 0.f));
  robot.seeBall(Vector2f::Zero());
  Teammate& three = robot.addTeammate(3, Pose2f(0.f, -1500.f, 0.f));
  robot.play();
  ASSERT_EQ(robot.role().role, PlayerRole::ballPlayer);

  // 3 gets 200 mm closer than 4 (the hysteresis is 400 mm): 4 stays the ball player.
  three.theRobotPose = Pose2f(0.f, -800.f, 0.f);
  robot.play();
  EXPECT_EQ(robot.role().role, PlayerRole::ballPlayer);
  // 500 mm closer: 3 takes over.
  robot.teammate(3).theRobotPose = Pose2f(0.f, -500.f, 0.f);
  robot.play();
  EXPECT_EQ(robot.role().role, PlayerRole::supporter0);
  // A teammate that says it is the ball player gets the same advantage.
  robot.teammate(3).theTeamBehaviorStatus.role.role = PlayerRole::ballPlayer;
  robot.teammate(3).theRobotPose = Pose2f(0.f, -1300.f, 0.f);
  robot.play();
  EXPECT_EQ(robot.role().role, PlayerRole::supporter0);
  robot.teammate(3).theRobotPose = Pose2f(0.f, -1500.f, 0.f);
  robot.play();
  EXPECT_EQ(robot.role().role, PlayerRole::ballPlayer);
}

TEST(BaselineTeamBehaviorControl, EqualDistancesGoToTheLowerNumber)
{
  BaselineRobot five(5);
  five.setPose(Pose2f(0.f, 0.f, 1000.f));
  five.seeBall(Vector2f::Zero());
  five.addTeammate(3, Pose2f(0.f, 0.f, -1000.f));
  five.play();
  EXPECT_EQ(five.role().role, PlayerRole::supporter0);

  BaselineRobot three(3);
  three.setPose(Pose2f(0.f, 0.f, -1000.f));
  three.seeBall(Vector2f::Zero());
  three.addTeammate(5, Pose2f(0.f, 0.f, 1000.f));
  three.play();
  EXPECT_EQ(three.role().role, PlayerRole::ballPlayer);
}

TEST(BaselineTeamBehaviorControl, PenalisedTeammatesAreIgnored)
{
  BaselineRobot robot(4);
  robot.setPose(Pose2f(0.f, -2000.f, 0.f));
  robot.seeBall(Vector2f::Zero());
  robot.addTeammate(2, Pose2f(0.f, -3000.f, 0.f));
  robot.addTeammate(3, Pose2f(0.f, -100.f, 0.f)).isPenalized = true;
  robot.addTeammate(5, Pose2f(0.f, -3000.f, 500.f));
  robot.play();
  EXPECT_EQ(robot.role().role, PlayerRole::ballPlayer);
  EXPECT_EQ(robot.role().numOfActiveSupporters, 2); // 2 and 5, not 3

  robot.teammate(3).isPenalized = false;
  robot.play();
  EXPECT_EQ(robot.role().role, PlayerRole::supporter1);
  EXPECT_EQ(robot.role().numOfActiveSupporters, 3);
}

TEST(BaselineTeamBehaviorControl, TeammatesWithoutABallUseTheTeamBallOrCountAsFar)
{
  // 3 is closer but does not see the ball; without a team ball 4 plays it.
  BaselineRobot robot(4);
  robot.setPose(Pose2f(0.f, -2000.f, 0.f));
  robot.seeBall(Vector2f::Zero());
  robot.addTeammate(3, Pose2f(0.f, -500.f, 0.f), /* seesBall: */ false);
  robot.play();
  EXPECT_EQ(robot.role().role, PlayerRole::ballPlayer);

  // With a valid team ball at the centre spot, 3's distance to it counts.
  TeamBallModel& teamBall = robot.robot.get<TeamBallModel>("TeamBallModel");
  teamBall.isValid = true;
  teamBall.position = Vector2f::Zero();
  robot.play();
  EXPECT_EQ(robot.role().role, PlayerRole::supporter0);
}

TEST(BaselineTeamBehaviorControl, APenalisedRobotHasNoRole)
{
  BaselineRobot robot(3);
  robot.seeBall(Vector2f(500.f, 0.f));
  robot.play();
  EXPECT_EQ(robot.role().role, PlayerRole::ballPlayer);
  robot.robot.get<RobotInfo>("RobotInfo").penalty = PENALTY_SPL_PLAYER_PUSHING;
  robot.play();
  EXPECT_EQ(robot.role().role, PlayerRole::none);
}
