/**
 * @file SimulatedTeamCommunicationTest.cpp
 *
 * The team messages: a robot's TeamData holds each teammate's latest message, in sender order,
 * also when only some of the messages are new (only those are written over) and when a sender
 * appears before others that had been received already.
 */

#include "Simulation/Robots/SimulatedTeamCommunication.h"
#include "Unit/Simulation/World/SimTestSupport.h"
#include <gtest/gtest.h>

namespace
{
  /** The default model without dropped messages and without delay. */
  SimModel reliableModel()
  {
    SimModel model = SimTest::model();
    model.perception.teamMessageDropRate = 0.f;
    model.perception.teamMessageDelay = 0;
    return model;
  }

  /** Sends a message of a robot whose content tells its sender and its sending. */
  void send(SimulatedTeamCommunication& communication, const SimModel& model, unsigned now, int robot, float mark)
  {
    Teammate& message = communication.post(now, robot);
    message = Teammate();
    message.number = model.robots[robot].number;
    message.isPenalized = false;
    message.theRobotPose.translation = Vector2f(mark, static_cast<float>(robot));
    message.theObstacleModel.obstacles.assign(static_cast<std::size_t>(robot), Obstacle(Matrix2f::Identity(), Vector2f(mark, 0.f)));
  }

  /** The entries as (number, mark) pairs, with their obstacle lists checked against the mark. */
  std::vector<std::pair<int, float>> entries(const TeamData& teamData)
  {
    std::vector<std::pair<int, float>> result;
    for(const Teammate& teammate : teamData.teammates)
    {
      const float mark = teammate.theRobotPose.translation.x();
      for(const Obstacle& obstacle : teammate.theObstacleModel.obstacles)
        EXPECT_EQ(obstacle.center.x(), mark) << "an obstacle of another message in player " << teammate.number << "'s entry";
      result.emplace_back(teammate.number, mark);
    }
    return result;
  }
}

TEST(SimulatedTeamCommunicationTest, TeamDataHoldsEachTeammatesLatestMessageInSenderOrder)
{
  const SimModel model = reliableModel();
  ASSERT_GE(model.teamSize(0), 4);
  const int first = model.robotIndex(0, 1), second = model.robotIndex(0, 2), third = model.robotIndex(0, 3), fourth = model.robotIndex(0, 4);
  SimulatedTeamCommunication communication(model, 1);
  TeamData teamData;
  EXPECT_FALSE(communication.receive(first, teamData)) << "nothing sent yet";

  send(communication, model, 10, third, 1.f);
  send(communication, model, 10, fourth, 2.f);
  communication.deliver(10);
  ASSERT_TRUE(communication.receive(first, teamData));
  EXPECT_EQ(entries(teamData), (std::vector<std::pair<int, float>>{{3, 1.f}, {4, 2.f}}));
  EXPECT_EQ(teamData.teammates[0].timeWhenLastPacketReceived, 10u);
  EXPECT_FALSE(communication.receive(first, teamData)) << "nothing new";

  // A sender before the others: every entry moves one place on.
  send(communication, model, 20, second, 3.f);
  communication.deliver(20);
  ASSERT_TRUE(communication.receive(first, teamData));
  EXPECT_EQ(entries(teamData), (std::vector<std::pair<int, float>>{{2, 3.f}, {3, 1.f}, {4, 2.f}}));

  // Only one message new: the others stay as they were.
  send(communication, model, 30, third, 4.f);
  communication.deliver(30);
  ASSERT_TRUE(communication.receive(first, teamData));
  EXPECT_EQ(entries(teamData), (std::vector<std::pair<int, float>>{{2, 3.f}, {3, 4.f}, {4, 2.f}}));
  EXPECT_EQ(teamData.teammates[1].timeWhenLastPacketReceived, 30u);
  EXPECT_EQ(teamData.teammates[0].timeWhenLastPacketReceived, 20u);
  EXPECT_EQ(teamData.numberOfActiveTeammates, 3);

  // Another receiver of the same team got every message; one of the other team none.
  TeamData other;
  ASSERT_TRUE(communication.receive(fourth, other));
  EXPECT_EQ(entries(other), (std::vector<std::pair<int, float>>{{2, 3.f}, {3, 4.f}}));
  TeamData opponent;
  EXPECT_FALSE(communication.receive(model.robotIndex(1, 1), opponent));
}
