/**
 * @file RobotProcessTest.cpp
 *
 * The shipped Default scenario as one robot runs it: module graph, behaviour, penalties, and
 * several robots in one process and on several threads.
 */

#include "Representations/BehaviorControl/ActivationGraph.h"
#include "Representations/BehaviorControl/BehaviorStatus.h"
#include "Representations/BehaviorControl/TeamBehaviorStatus.h"
#include "Representations/Communication/GameInfo.h"
#include "Representations/Communication/RobotInfo.h"
#include "Representations/Infrastructure/ExtendedGameInfo.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Modeling/BallModel.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/MotionControl/MotionRequest.h"
#include "Tools/Communication/RoboCupGameControlData.h"
#include "Tools/Framework/RobotProcess.h"
#include "Tools/Streams/OutStreams.h"
#include <gtest/gtest.h>
#include <thread>

namespace
{
  const std::string config = std::string(MCSDA_SOURCE_DIR) + "/Config";

  /** Plays frames of PLAYING with the ball at a relative position; returns the cards played last. */
  std::string play(RobotProcess& robot, int frames, const Vector2f& ball, unsigned& time)
  {
    robot.get<GameInfo>("GameInfo").state = STATE_PLAYING;
    robot.get<ExtendedGameInfo>("ExtendedGameInfo").timeSinceLastPenaltyEnded = 60000;
    for(int i = 0; i < frames; ++i)
    {
      time += 33;
      robot.get<FrameInfo>("FrameInfo").time = time;
      BallModel& ballModel = robot.get<BallModel>("BallModel");
      ballModel.estimate.position = ball;
      ballModel.timeWhenLastSeen = time;
      robot.execute();
    }
    std::string cards;
    for(const ActivationGraph::Node& node : robot.get<ActivationGraph>("ActivationGraph").graph)
      cards += (cards.empty() ? "" : " ") + node.option + (node.state.empty() ? "" : "/" + node.state);
    return cards;
  }
}

TEST(RobotProcess, DefaultScenarioPlaysTheBaselineStriker)
{
  // Player 3 alone (no teammates) is the ball player; at the centre spot it shoots at the goal.
  Settings settings;
  RobotProcess robot(settings, config);
  unsigned time = 100000;
  const std::string cards = play(robot, 40, Vector2f(1000.f, 0.f), time);
  EXPECT_EQ(cards, "GameControlCard GameplayCard/normalPlay BaselineStrikerCard/kickAtGoal");
  EXPECT_EQ(robot.get<TeamBehaviorStatus>("TeamBehaviorStatus").role.role, PlayerRole::ballPlayer);
  const MotionRequest& motion = robot.get<MotionRequest>("MotionRequest");
  EXPECT_EQ(motion.motion, MotionRequest::walkToBallAndKick);
  // BehaviorControl hands the ball estimate to the motion.
  EXPECT_EQ(motion.ballEstimate.position, Vector2f(1000.f, 0.f));
  EXPECT_EQ(motion.ballEstimateTimestamp, time);
}

TEST(RobotProcess, PenalisedRobotStandsHighAndPlaysNoCard)
{
  Settings settings;
  RobotProcess robot(settings, config);
  unsigned time = 100000;
  play(robot, 5, Vector2f(1000.f, 0.f), time);
  robot.get<RobotInfo>("RobotInfo").penalty = PENALTY_SPL_ILLEGAL_BALL_CONTACT;
  EXPECT_EQ(play(robot, 1, Vector2f(1000.f, 0.f), time), "");
  const MotionRequest& motion = robot.get<MotionRequest>("MotionRequest");
  EXPECT_EQ(motion.motion, MotionRequest::stand);
  EXPECT_TRUE(motion.standHigh);
}

TEST(RobotProcess, RobotsInOneProcessAreIndependent)
{
  Settings first;
  first.playerNumber = 2;
  Settings second;
  second.playerNumber = 4;
  RobotProcess a(first, config);
  RobotProcess b(second, config);
  EXPECT_EQ(a.get<RobotInfo>("RobotInfo").number, 2);
  EXPECT_EQ(b.get<RobotInfo>("RobotInfo").number, 4);
  unsigned timeA = 100000;
  unsigned timeB = 100000;
  play(a, 40, Vector2f(1000.f, 0.f), timeA);
  // b never sees the ball: it searches while a goes to the ball.
  b.get<GameInfo>("GameInfo").state = STATE_PLAYING;
  b.get<ExtendedGameInfo>("ExtendedGameInfo").timeSinceLastPenaltyEnded = 60000;
  for(int i = 0; i < 300; ++i)
  {
    timeB += 33;
    b.get<FrameInfo>("FrameInfo").time = timeB;
    b.execute();
  }
  // a is the defender (player 2): the ball 1 m ahead at the centre spot is not in its zone.
  EXPECT_EQ(a.get<BehaviorStatus>("BehaviorStatus").activity, BehaviorStatus::defender);
  EXPECT_EQ(a.get<MotionRequest>("MotionRequest").motion, MotionRequest::walkToPose);
  EXPECT_EQ(b.get<TeamBehaviorStatus>("TeamBehaviorStatus").role.role, PlayerRole::ballPlayer);
  EXPECT_EQ(b.get<MotionRequest>("MotionRequest").motion, MotionRequest::walkAtRelativeSpeed);
}

TEST(RobotProcess, RobotsOnTwoThreadsGiveTheSameResultsAsOneAfterTheOther)
{
  // Everything the behaviour decided, as text: the cards played and the whole motion request.
  auto run = [](const Vector2f& ball, std::string& cards, std::string& motion) {
    Settings settings;
    RobotProcess robot(settings, config);
    unsigned time = 100000;
    for(int i = 0; i < 20; ++i)
      cards = play(robot, 10, Vector2f(ball.x() - 40.f * static_cast<float>(i), ball.y()), time);
    OutMapString stream;
    stream << robot.get<MotionRequest>("MotionRequest");
    motion = stream.text();
  };
  std::string sequentialCards[2], parallelCards[2];
  std::string sequentialTarget[2], parallelTarget[2];
  const Vector2f balls[2] = {Vector2f(1500.f, 300.f), Vector2f(2500.f, -700.f)};
  for(int i = 0; i < 2; ++i)
    run(balls[i], sequentialCards[i], sequentialTarget[i]);
  std::thread t0(run, balls[0], std::ref(parallelCards[0]), std::ref(parallelTarget[0]));
  std::thread t1(run, balls[1], std::ref(parallelCards[1]), std::ref(parallelTarget[1]));
  t0.join();
  t1.join();
  for(int i = 0; i < 2; ++i)
  {
    EXPECT_EQ(parallelCards[i], sequentialCards[i]);
    EXPECT_EQ(parallelTarget[i], sequentialTarget[i]);
  }
  EXPECT_NE(sequentialTarget[0], sequentialTarget[1]);
}
