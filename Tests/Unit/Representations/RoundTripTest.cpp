/**
 * @file RoundTripTest.cpp
 *
 * Every representation of the host survives writing to .cfg text and reading it back: the text
 * written after reading equals the text written first, for default objects and for objects with
 * other values.
 */

#include "Modules/BehaviorControl/BehaviorControl/Skills/Head/HeadOrientation.h"
#include "Representations/BehaviorControl/ActivationGraph.h"
#include "Representations/BehaviorControl/BehaviorStatus.h"
#include "Representations/BehaviorControl/FieldBall.h"
#include "Representations/BehaviorControl/KickoffState.h"
#include "Representations/BehaviorControl/PlayerRole.h"
#include "Representations/BehaviorControl/TeamBehaviorStatus.h"
#include "Representations/BehaviorControl/TeammateRoles.h"
#include "Representations/BehaviorControl/TimeToReachBall.h"
#include "Representations/Communication/GameInfo.h"
#include "Representations/Communication/RobotInfo.h"
#include "Representations/Communication/TeamData.h"
#include "Representations/Communication/TeamInfo.h"
#include "Representations/Configuration/BallSpecification.h"
#include "Representations/Configuration/CalibrationRequest.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Configuration/KickInfo.h"
#include "Representations/Infrastructure/ExtendedGameInfo.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Modeling/BallModel.h"
#include "Representations/Modeling/ObstacleModel.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Modeling/TeamBallModel.h"
#include "Representations/Modeling/TeamPlayersModel.h"
#include "Representations/MotionControl/ArmKeyFrameRequest.h"
#include "Representations/MotionControl/ArmMotionRequest.h"
#include "Representations/MotionControl/HeadMotionRequest.h"
#include "Representations/MotionControl/KeyframeMotionRequest.h"
#include "Representations/MotionControl/KickRequest.h"
#include "Representations/MotionControl/MotionInfo.h"
#include "Representations/MotionControl/MotionRequest.h"
#include "Tools/Modeling/Obstacle.h"
#include "Tools/Streams/InStreams.h"
#include "Tools/Streams/OutStreams.h"
#include <gtest/gtest.h>
#include <string>

namespace
{
  template<typename T> std::string write(const T& value)
  {
    OutMapString stream;
    stream << value;
    return stream.text();
  }

  /** Writes, reads back and writes again; both texts must be equal. Returns the object read. */
  template<typename T> T roundTrip(const T& value)
  {
    const std::string text = write(value);
    InMapString stream(text, "roundTrip.cfg");
    T copy;
    stream >> copy;
    EXPECT_EQ(text, write(copy));
    return copy;
  }

  /** The default object. */
  template<typename T> T defaultObject()
  {
    return T();
  }

  /** Values differing from the defaults (the default objects are tested as they are). */
  template<typename T> void fill(T&) {}

  template<> void fill(GameInfo& value)
  {
    value.packetNumber = 17;
    value.competitionPhase = COMPETITION_PHASE_PLAYOFF;
    value.gamePhase = GAME_PHASE_OVERTIME;
    value.state = STATE_PLAYING;
    value.setPlay = SET_PLAY_CORNER_KICK;
    value.firstHalf = 1;
    value.kickingTeam = 89;
    value.secsRemaining = -12;
    value.secondaryTime = 25;
    value.timeLastPacketReceived = 123456;
  }

  template<> void fill(OwnTeamInfo& value)
  {
    value.teamNumber = 89;
    value.teamColor = TEAM_GRAY;
    value.score = 3;
    value.players[2].penalty = PENALTY_SPL_PLAYER_PUSHING;
    value.players[2].secsTillUnpenalised = 42;
    value.players[5].penalty = PENALTY_SUBSTITUTE;
  }

  template<> void fill(RobotInfo& value)
  {
    value.number = 5;
    value.mode = RobotInfo::calibration;
    value.penalty = PENALTY_MANUAL;
    value.secsTillUnpenalised = 9;
  }

  template<> void fill(RobotPose& value)
  {
    value = Pose2f(-1.25f, 4000.f, -2500.5f);
    value.quality = RobotPose::okay;
    value.covariance(2, 1) = 0.5f;
    value.timestampLastJump = 999;
  }

  template<> void fill(ObstacleModel& value)
  {
    value.obstacles.emplace_back(Matrix2f::Identity() * 100.f, Vector2f(1000.f, 200.f), 300u, Obstacle::opponent);
    value.obstacles.emplace_back(Matrix2f::Identity(), Vector2f(-500.f, 0.f), 0u, Obstacle::fallenTeammate);
  }

  template<> void fill(TeamData& value)
  {
    Teammate mate;
    mate.number = 2;
    mate.status = Teammate::PLAYING;
    mate.theRobotPose = Pose2f(0.5f, -100.f, 100.f);
    mate.theBallModel.estimate.position = Vector2f(300.f, 0.f);
    mate.theBehaviorStatus.activity = BehaviorStatus::mcsdaDefender;
    mate.theTeamBehaviorStatus.role.role = PlayerRole::supporter2;
    mate.theTeamBehaviorStatus.teammateRoles[3] = 1;
    fill(mate.theObstacleModel);
    value.teammates.push_back(mate);
    value.numberOfActiveTeammates = 1;
    value.receivedMessages = 12;
  }

  template<> void fill(MotionRequest& value)
  {
    value.motion = MotionRequest::walkToPose;
    value.walkSpeed = Pose2f(1.f, 1.f, 1.f);
    value.walkTarget = Pose2f(30_deg, 500.f, 100.f);
    value.obstacleAvoidance.avoidance = Vector2f(0.f, 1.f);
    MotionRequest::ObstacleAvoidance::PathSegment segment;
    segment.obstacle = Geometry::Circle(Vector2f(400.f, 0.f), 300.f);
    segment.clockwise = true;
    value.obstacleAvoidance.path.push_back(segment);
    value.directionPrecision = Rangea(-5_deg, 5_deg);
    value.kickType = KickInfo::walkSidewardsLeftFootToLeft;
    value.keyframeMotionRequest.keyframeMotion = KeyframeMotionRequest::sitDown;
  }

  template<> void fill(ActivationGraph& value)
  {
    value.graph.emplace_back("GameControlCard", 1, "", 100, 0);
    value.graph.emplace_back("DefenderCard", 2, "positioning", 50, 20, std::vector<std::string>{"x = 1", "mirror \"left\""});
  }

  template<> void fill(ArmMotionRequest& value)
  {
    value.armMotion[Arms::right] = ArmMotionRequest::keyFrame;
    value.armKeyFrameRequest.arms[Arms::right].motion = ArmKeyFrameRequest::back;
    value.armKeyFrameRequest.arms[Arms::right].fast = true;
  }

  template<> void fill(KickInfo& value)
  {
    value.kicks[KickInfo::forwardFastLeft].range = Rangef(1000.f, 5000.f);
    value.kicks[KickInfo::forwardFastLeft].rotationOffset = 10_deg;
  }

  template<> void fill(MotionInfo& value)
  {
    value = defaultObject<MotionInfo>();
    value.executedPhase = MotionPhase::walk;
    value.speed = Pose2f(0.1f, 100.f, -20.f);
    value.lastKickType = KickInfo::walkForwardsLeftLong;
    value.executedKeyframeMotion.mirror = true;
  }

  template<> void fill(FieldBall& value)
  {
    value.positionOnField = Vector2f(1.f, 2.f);
    value.timeSinceBallWasSeen = 300;
    value.isRollingTowardsOwnGoal = true;
    value.distanceToOwnPenaltyArea = -1.f;
  }
}

template<typename T> class RoundTripTest : public ::testing::Test
{};

using Representations = ::testing::Types<
  ActivationGraph, TeamActivationGraph, BehaviorStatus, FieldBall, KickoffState, PlayerRole, TeamBehaviorStatus,
  TeammateRoles, TimeToReachBall, GameInfo, RawGameInfo, OwnTeamInfo, OpponentTeamInfo, RobotInfo, Teammate, TeamData,
  BallSpecification, CalibrationRequest, FieldDimensions, KickInfo, ExtendedGameInfo, FrameInfo, CognitionFrameInfo,
  BallState, BallModel, GroundTruthBallModel, ObstacleModel, RobotPose, GroundTruthRobotPose, TeamBallModel,
  TeamPlayersModel, Obstacle, ArmKeyFrameRequest, ArmMotionRequest, HeadMotionRequest, KeyframeMotionRequest,
  KickRequest, DynPoint, MotionInfo, MotionRequest, HeadOrientation>;
TYPED_TEST_SUITE(RoundTripTest, Representations);

TYPED_TEST(RoundTripTest, DefaultObject)
{
  roundTrip(defaultObject<TypeParam>());
}

/** MotionInfo's default lastKickType is numOfKickTypes ("no kick yet"), which has no name: it is written and read as a number. */
TEST(RoundTripTest, MotionInfoWithoutKick)
{
  const MotionInfo copy = roundTrip(MotionInfo());
  EXPECT_EQ(copy.lastKickType, KickInfo::numOfKickTypes);
}

TYPED_TEST(RoundTripTest, ChangedObject)
{
  TypeParam value;
  fill(value);
  const TypeParam copy = roundTrip(value);
  EXPECT_EQ(write(copy), write(value));
}

TEST(RoundTripTest, ValuesAreRead)
{
  GameInfo gameInfo;
  fill(gameInfo);
  const GameInfo gameInfoCopy = roundTrip(gameInfo);
  EXPECT_EQ(gameInfoCopy.state, STATE_PLAYING);
  EXPECT_EQ(gameInfoCopy.secsRemaining, -12);
  EXPECT_EQ(gameInfoCopy.timeLastPacketReceived, 123456u);

  OwnTeamInfo team;
  fill(team);
  const OwnTeamInfo teamCopy = roundTrip(team);
  EXPECT_EQ(teamCopy.players[2].penalty, PENALTY_SPL_PLAYER_PUSHING);
  EXPECT_EQ(teamCopy.players[2].secsTillUnpenalised, 42);
  EXPECT_EQ(teamCopy.players[5].penalty, PENALTY_SUBSTITUTE);
  EXPECT_EQ(teamCopy.teamColor, TEAM_GRAY);

  TeamData teamData;
  fill(teamData);
  const TeamData teamDataCopy = roundTrip(teamData);
  ASSERT_EQ(teamDataCopy.teammates.size(), 1u);
  EXPECT_EQ(teamDataCopy.teammates[0].theBehaviorStatus.activity, BehaviorStatus::mcsdaDefender);
  EXPECT_EQ(teamDataCopy.teammates[0].theTeamBehaviorStatus.teammateRoles[3], 1);
  EXPECT_EQ(teamDataCopy.teammates[0].theRobotPose.inversePose, teamData.teammates[0].theRobotPose.inversePose);
  ASSERT_EQ(teamDataCopy.teammates[0].theObstacleModel.obstacles.size(), 2u);
  EXPECT_EQ(teamDataCopy.teammates[0].theObstacleModel.obstacles[0].type, Obstacle::opponent);

  MotionRequest request;
  fill(request);
  const MotionRequest requestCopy = roundTrip(request);
  ASSERT_EQ(requestCopy.obstacleAvoidance.path.size(), 1u);
  EXPECT_EQ(requestCopy.obstacleAvoidance.path[0].obstacle.radius, 300.f);
  EXPECT_TRUE(requestCopy.obstacleAvoidance.path[0].clockwise);
  EXPECT_EQ(requestCopy.keyframeMotionRequest.keyframeMotion, KeyframeMotionRequest::sitDown);

  ActivationGraph graph;
  fill(graph);
  const ActivationGraph graphCopy = roundTrip(graph);
  ASSERT_EQ(graphCopy.graph.size(), 2u);
  EXPECT_EQ(graphCopy.graph[1].state, "positioning");
  EXPECT_EQ(graphCopy.graph[1].parameters[1], "mirror \"left\"");
}

TEST(RoundTripTest, StreamedAttributeNames)
{
  // B-Human's names, so that .cfg and log files of both trees agree.
  const std::string gameInfo = write(GameInfo());
  for(const char* name : {"packetNumber", "competitionPhase", "competitionType", "gamePhase", "state", "setPlay",
        "firstHalf", "kickingTeam", "secsRemaining", "secondaryTime", "timeLastPacketReceived"})
    EXPECT_NE(gameInfo.find(std::string(name) + " = "), std::string::npos) << name;
  EXPECT_EQ(gameInfo.find("header"), std::string::npos);
  EXPECT_EQ(gameInfo.find("teams"), std::string::npos);

  const std::string teamInfo = write(OwnTeamInfo());
  for(const char* name : {"teamNumber", "teamColor", "score", "players", "penalty", "secsTillUnpenalised"})
    EXPECT_NE(teamInfo.find(name), std::string::npos) << name;
  EXPECT_EQ(teamInfo.find("penaltyShot"), std::string::npos);

  const std::string robotInfo = write(RobotInfo());
  for(const char* name : {"number", "mode", "penalty", "secsTillUnpenalised"})
    EXPECT_NE(robotInfo.find(name), std::string::npos) << name;
}
