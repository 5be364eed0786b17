/**
 * @file RepresentationMethodsTest.cpp
 *
 * Tests of the methods, defaults and enumerations of the host's representations.
 */

#include "Modules/BehaviorControl/BehaviorControl/Skills/Head/HeadOrientation.h"
#include "Representations/BehaviorControl/BehaviorStatus.h"
#include "Representations/BehaviorControl/FieldBall.h"
#include "Representations/BehaviorControl/PlayerRole.h"
#include "Representations/BehaviorControl/TeamBehaviorStatus.h"
#include "Representations/Communication/GameInfo.h"
#include "Representations/Communication/RobotInfo.h"
#include "Representations/Communication/TeamData.h"
#include "Representations/Communication/TeamInfo.h"
#include "Representations/Configuration/BallSpecification.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Configuration/KickInfo.h"
#include "Representations/Infrastructure/ExtendedGameInfo.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Modeling/ObstacleModel.h"
#include "Representations/Modeling/TeamBallModel.h"
#include "Representations/MotionControl/ArmMotionRequest.h"
#include "Representations/MotionControl/HeadMotionRequest.h"
#include "Representations/MotionControl/KickRequest.h"
#include "Representations/MotionControl/MotionInfo.h"
#include "Representations/MotionControl/MotionRequest.h"
#include "Tools/BehaviorControl/Interception.h"
#include "Tools/Global.h"
#include "Tools/Modeling/Obstacle.h"
#include "Tools/Module/Blackboard.h"
#include "Tools/RobotParts/Arms.h"
#include "Tools/Settings.h"
#include "Tools/Streams/InStreams.h"
#include <gtest/gtest.h>
#include <cmath>
#include <limits>
#include <string>
#include <typeindex>
#include <vector>

namespace
{
  const std::string configDirectory = std::string(MCSDA_SOURCE_DIR) + "/Config";

  /** The names of an enum's elements in the order of their values. */
  template<typename E> std::vector<std::string> names()
  {
    const EnumDescriptor* descriptor = TypeRegistry::getEnum(std::type_index(typeid(E)));
    return descriptor ? descriptor->names : std::vector<std::string>();
  }
}

TEST(GameControllerDataTest, Constants)
{
  EXPECT_EQ(MAX_NUM_PLAYERS, 6);
  EXPECT_EQ(STATE_INITIAL, 0);
  EXPECT_EQ(STATE_FINISHED, 4);
  EXPECT_EQ(SET_PLAY_PENALTY_KICK, 5);
  EXPECT_EQ(GAME_PHASE_TIMEOUT, 3);
  EXPECT_EQ(PENALTY_SPL_ILLEGAL_POSITION_IN_SET, 9);
  EXPECT_EQ(PENALTY_SUBSTITUTE, 14);
  EXPECT_EQ(PENALTY_MANUAL, 15);
  EXPECT_EQ(TEAM_BLUE, 0);
  EXPECT_EQ(TEAM_GRAY, 9);
  EXPECT_EQ(GAMECONTROLLER_STRUCT_VERSION, 13);
  // The team colours of the settings have the GameController's values.
  EXPECT_EQ(static_cast<int>(Settings::red), TEAM_RED);
  EXPECT_EQ(static_cast<int>(Settings::gray), TEAM_GRAY);
  const RoboCup::RoboCupGameControlReturnData returnData;
  EXPECT_EQ(std::string(returnData.header, 4), "RGrt");
  EXPECT_EQ(returnData.version, GAMECONTROLLER_RETURN_STRUCT_VERSION);
}

TEST(GameInfoTest, DefaultsAreZero)
{
  const GameInfo info;
  EXPECT_EQ(info.state, STATE_INITIAL);
  EXPECT_EQ(info.setPlay, SET_PLAY_NONE);
  EXPECT_EQ(info.gamePhase, GAME_PHASE_NORMAL);
  EXPECT_EQ(info.playersPerTeam, 0);
  EXPECT_EQ(info.kickingTeam, 0);
  EXPECT_EQ(info.secsRemaining, 0);
  EXPECT_EQ(info.timeLastPacketReceived, 0u);
}

TEST(GameInfoTest, StateAsString)
{
  GameInfo info;
  EXPECT_EQ(info.getStateAsString(), "Initial");
  info.state = STATE_READY;
  EXPECT_EQ(info.getStateAsString(), "Ready");
  info.setPlay = SET_PLAY_PENALTY_KICK;
  EXPECT_EQ(info.getStateAsString(), "Ready (Penalty Kick)");
  info.state = STATE_SET;
  EXPECT_EQ(info.getStateAsString(), "Set (Penalty Kick)");
  info.state = STATE_PLAYING;
  EXPECT_EQ(info.getStateAsString(), "Penalty Kick");
  info.setPlay = SET_PLAY_NONE;
  EXPECT_EQ(info.getStateAsString(), "Playing");
  info.setPlay = SET_PLAY_GOAL_KICK;
  EXPECT_EQ(info.getStateAsString(), "Goal Kick");
  info.setPlay = SET_PLAY_PUSHING_FREE_KICK;
  EXPECT_EQ(info.getStateAsString(), "Pushing Free Kick");
  info.setPlay = SET_PLAY_CORNER_KICK;
  EXPECT_EQ(info.getStateAsString(), "Corner Kick");
  info.setPlay = SET_PLAY_KICK_IN;
  EXPECT_EQ(info.getStateAsString(), "Kick In");
  info.setPlay = 17;
  EXPECT_EQ(info.getStateAsString(), "Unknown");
  info.state = STATE_FINISHED;
  EXPECT_EQ(info.getStateAsString(), "Finished");
  info.state = 9;
  EXPECT_EQ(info.getStateAsString(), "Unknown");
}

TEST(TeamInfoTest, ColoursComeFromTheSettings)
{
  Settings settings;
  settings.teamColor = Settings::yellow;
  Global::Scope scope(settings, configDirectory);
  const OwnTeamInfo own;
  const OpponentTeamInfo opponent;
  EXPECT_EQ(own.teamColor, TEAM_YELLOW);
  EXPECT_EQ(opponent.teamColor, TEAM_BLACK);
  EXPECT_EQ(own.teamNumber, 0);
  EXPECT_EQ(own.score, 0);
  for(const RoboCup::RobotInfo& player : own.players)
    EXPECT_EQ(player.penalty, PENALTY_NONE);
}

TEST(TeamInfoTest, ShippedSettings)
{
  const Settings settings = Settings::load(configDirectory);
  EXPECT_EQ(settings.teamNumber, 89);
  EXPECT_EQ(settings.teamPort, 10089);
  EXPECT_EQ(settings.teamColor, Settings::blue);
  EXPECT_EQ(settings.playerNumber, 3);
  EXPECT_EQ(settings.location, "Default");
  EXPECT_EQ(settings.scenario, "Default");
  EXPECT_EQ(settings.magicNumber, 89);
  Global::Scope scope(settings, configDirectory);
  EXPECT_EQ(OwnTeamInfo().teamColor, TEAM_BLUE);
  EXPECT_EQ(OpponentTeamInfo().teamColor, TEAM_RED);
  EXPECT_EQ(RobotInfo().number, 3);
}

TEST(TeamInfoTest, SubstitutedPlayerNumber)
{
  OwnTeamInfo team;
  EXPECT_EQ(team.getSubstitutedPlayerNumber(3), 3);
  EXPECT_EQ(team.getSubstitutedPlayerNumber(6), 6);
  team.players[3].penalty = PENALTY_SUBSTITUTE;
  EXPECT_EQ(team.getSubstitutedPlayerNumber(6), 4);
  EXPECT_EQ(team.getSubstitutedPlayerNumber(7), 4);
  EXPECT_EQ(team.getSubstitutedPlayerNumber(2), 2);
  team.players[3].penalty = PENALTY_NONE;
  team.players[5].penalty = PENALTY_SUBSTITUTE; // player 6 is not substituted by anyone
  EXPECT_EQ(team.getSubstitutedPlayerNumber(6), 6);
}

TEST(RobotInfoTest, PenaltyAndGoalkeeper)
{
  Settings settings;
  settings.playerNumber = 1;
  Global::Scope scope(settings, configDirectory);
  RobotInfo info;
  EXPECT_EQ(info.number, 1);
  EXPECT_TRUE(info.isGoalkeeper());
  EXPECT_EQ(info.mode, RobotInfo::active);
  EXPECT_EQ(info.penalty, PENALTY_NONE);
  EXPECT_EQ(info.getPenaltyAsString(), "None");
  info.penalty = PENALTY_SPL_ILLEGAL_POSITION;
  EXPECT_EQ(info.getPenaltyAsString(), "Illegal Position");
  info.penalty = PENALTY_SPL_LOCAL_GAME_STUCK;
  EXPECT_EQ(info.getPenaltyAsString(), "Local Game Stuck");
  info.penalty = PENALTY_SUBSTITUTE;
  EXPECT_EQ(info.getPenaltyAsString(), "Substitute");
  info.penalty = PENALTY_MANUAL;
  EXPECT_EQ(info.getPenaltyAsString(), "Manual");
  info.number = 2;
  EXPECT_FALSE(info.isGoalkeeper());
  EXPECT_EQ(names<RobotInfo::Mode>(), (std::vector<std::string>{"unstiff", "active", "calibration"}));
}

TEST(FrameInfoTest, TimeSince)
{
  FrameInfo frame;
  frame.time = 10000;
  EXPECT_EQ(frame.getTimeSince(9000), 1000);
  EXPECT_EQ(frame.getTimeSince(10500), -500);
  EXPECT_EQ(frame.getTimeSince(0), 10000);
}

TEST(ExtendedGameInfoTest, Defaults)
{
  const ExtendedGameInfo info;
  EXPECT_EQ(info.timeSincePlayingStarted, 0);
  EXPECT_EQ(info.gameStateLastFrame, STATE_INITIAL);
  EXPECT_EQ(info.penaltyLastFrame, PENALTY_NONE);
  EXPECT_FALSE(info.manuallyPlaced);
}

TEST(FieldBallTest, DefaultsAndBallWasSeen)
{
  FieldBall ball;
  EXPECT_EQ(ball.timeUntilIntersectsOwnYAxis, std::numeric_limits<float>::max());
  EXPECT_EQ(ball.distanceToOwnPenaltyArea, 0.f);
  EXPECT_TRUE(ball.ballWasSeen());
  ball.timeSinceBallWasSeen = 500;
  EXPECT_TRUE(ball.ballWasSeen());
  ball.timeSinceBallWasSeen = 501;
  EXPECT_FALSE(ball.ballWasSeen());
  EXPECT_TRUE(ball.ballWasSeen(1000));
}

TEST(FieldBallTest, RecentBallPrefersTheOwnEstimate)
{
  FieldBall ball;
  ball.positionOnField = Vector2f(1.f, 0.f);
  ball.positionRelative = Vector2f(2.f, 0.f);
  ball.endPositionOnField = Vector2f(3.f, 0.f);
  ball.endPositionRelative = Vector2f(4.f, 0.f);
  ball.teamPositionOnField = Vector2f(-1.f, 0.f);
  ball.teamPositionRelative = Vector2f(-2.f, 0.f);
  ball.teamEndPositionOnField = Vector2f(-3.f, 0.f);
  ball.teamEndPositionRelative = Vector2f(-4.f, 0.f);

  // Own ball seen recently: own estimate, however recent the team ball is.
  ball.timeSinceBallWasSeen = 800;
  ball.timeSinceBallDisappeared = 0;
  ball.timeSinceTeamBallWasValid = 0;
  EXPECT_EQ(ball.recentBallPositionOnField(), Vector2f(1.f, 0.f));
  EXPECT_EQ(ball.recentBallPositionRelative(), Vector2f(2.f, 0.f));
  EXPECT_EQ(ball.recentBallEndPositionOnField(), Vector2f(3.f, 0.f));
  EXPECT_EQ(ball.recentBallEndPositionRelative(), Vector2f(4.f, 0.f));

  // Own ball too old and the team ball more recent: team ball.
  EXPECT_EQ(ball.recentBallPositionOnField(500), Vector2f(-1.f, 0.f));
  ball.timeSinceBallWasSeen = 2000;
  EXPECT_EQ(ball.recentBallPositionOnField(), Vector2f(-1.f, 0.f));
  EXPECT_EQ(ball.recentBallPositionRelative(), Vector2f(-2.f, 0.f));
  EXPECT_EQ(ball.recentBallEndPositionOnField(), Vector2f(-3.f, 0.f));
  EXPECT_EQ(ball.recentBallEndPositionRelative(), Vector2f(-4.f, 0.f));
  Vector2f onField, relative;
  ball.recentBallPositions(onField, relative);
  EXPECT_EQ(onField, Vector2f(-1.f, 0.f));
  EXPECT_EQ(relative, Vector2f(-2.f, 0.f));
  ball.recentBallEndPositions(onField, relative);
  EXPECT_EQ(onField, Vector2f(-3.f, 0.f));
  EXPECT_EQ(relative, Vector2f(-4.f, 0.f));

  // Team ball older than the own ball: own estimate.
  ball.timeSinceTeamBallWasValid = 3000;
  EXPECT_EQ(ball.recentBallPositionOnField(), Vector2f(1.f, 0.f));

  // Own ball recent, but disappeared: team ball if more recent.
  ball.timeSinceBallWasSeen = 200;
  ball.timeSinceBallDisappeared = 150;
  ball.timeSinceTeamBallWasValid = 100;
  EXPECT_EQ(ball.recentBallPositionOnField(), Vector2f(-1.f, 0.f));
  ball.recentBallPositions(onField, relative, 1000, 200);
  EXPECT_EQ(onField, Vector2f(1.f, 0.f));
  EXPECT_EQ(relative, Vector2f(2.f, 0.f));
}

TEST(BehaviorStatusTest, ActivitiesAndDefaults)
{
  const BehaviorStatus status;
  EXPECT_EQ(status.activity, BehaviorStatus::unknown);
  EXPECT_EQ(status.passTarget, -1);
  EXPECT_EQ(status.walkingTo, Vector2f::Zero());
  EXPECT_FALSE(status.searchesForBall());
  EXPECT_EQ(names<BehaviorStatus::Activity>(),
    (std::vector<std::string>{"unknown", "afterInterceptBall", "fallen", "finished", "initial", "lookAroundAfterPenalty", "set",
      "codeReleaseKickAtGoal", "codeReleasePositionForKickOff", "calibrationFinished",
      "goalkeeper", "defender", "striker", "supporter", "mcsdaDefender"}));
}

TEST(PlayerRoleTest, Roles)
{
  PlayerRole role;
  EXPECT_EQ(role.role, PlayerRole::none);
  EXPECT_EQ(role.supporterIndex(), -1);
  EXPECT_FALSE(role.isGoalkeeper());
  role.role = PlayerRole::goalkeeper;
  EXPECT_TRUE(role.isGoalkeeper());
  EXPECT_FALSE(role.playsTheBall());
  role.role = PlayerRole::ballPlayer;
  EXPECT_TRUE(role.playsTheBall());
  EXPECT_EQ(role.supporterIndex(), -1);
  role.role = PlayerRole::supporter0;
  EXPECT_EQ(role.supporterIndex(), 0);
  role.role = PlayerRole::supporter4;
  EXPECT_EQ(role.supporterIndex(), 4);
  EXPECT_EQ(PlayerRole::supporter0, PlayerRole::firstSupporterRole);
  EXPECT_EQ(PlayerRole::numOfRoleTypes, 8);
  EXPECT_STREQ(TypeRegistry::getEnumName(PlayerRole::supporter0), "firstSupporterRole");
  EXPECT_EQ(TypeRegistry::getEnumValue("PlayerRole::RoleType", "supporter0"), PlayerRole::firstSupporterRole);
}

TEST(TeamBehaviorStatusTest, RolesAndTimes)
{
  TeamBehaviorStatus status;
  EXPECT_EQ(status.teamActivity, TeamBehaviorStatus::noTeam);
  EXPECT_EQ(TeamBehaviorStatus::numOfTeamActivities, 1);
  EXPECT_EQ(status.timeToReachBall.timeWhenReachBall, std::numeric_limits<unsigned>::max());
  EXPECT_EQ(status.timeToReachBall.timeWhenReachBallStriker, std::numeric_limits<unsigned>::max());
  EXPECT_EQ(status.teammateRoles.captain, -1);
  const TeammateRoles& constRoles = status.teammateRoles;
  EXPECT_EQ(constRoles[4], -1);
  EXPECT_TRUE(constRoles.roles.empty());
  status.teammateRoles[2] = 7;
  EXPECT_EQ(status.teammateRoles.roles, (std::vector<int>{-1, -1, 7}));
  EXPECT_EQ(constRoles[2], 7);
  EXPECT_EQ(constRoles[3], -1);
}

TEST(TeamDataTest, EstimatedPosition)
{
  Teammate mate;
  EXPECT_EQ(mate.number, -1);
  EXPECT_EQ(mate.status, Teammate::PENALIZED);
  EXPECT_TRUE(mate.isPenalized);
  EXPECT_FALSE(mate.isGoalkeeper);
  mate.theRobotPose = Pose2f(90_deg, 1000.f, 0.f);
  mate.theBehaviorStatus.walkingTo = Vector2f(2000.f, 0.f); // relative: 2 m ahead, i.e. towards +y
  mate.theBehaviorStatus.speed = 200.f;
  mate.timeWhenLastPacketReceived = 10000;

  Vector2f p = mate.getEstimatedPosition(10000);
  EXPECT_NEAR(p.x(), 1000.f, 1e-3f);
  EXPECT_NEAR(p.y(), 0.f, 1e-3f);
  p = mate.getEstimatedPosition(12000); // 2 s at half of 200 mm/s
  EXPECT_NEAR(p.x(), 1000.f, 1e-2f);
  EXPECT_NEAR(p.y(), 200.f, 1e-2f);
  p = mate.getEstimatedPosition(100000); // not beyond the target
  EXPECT_NEAR(p.y(), 2000.f, 1e-2f);
  p = mate.getEstimatedPosition(5000); // a packet from the future counts as now
  EXPECT_NEAR(p.y(), 0.f, 1e-3f);
  EXPECT_EQ(names<Teammate::Status>(), (std::vector<std::string>{"PENALIZED", "FALLEN", "PLAYING"}));
}

TEST(ObstacleTest, TypesAndConstructors)
{
  EXPECT_EQ(Obstacle::getRobotDepth(), 80.f);
  EXPECT_EQ(names<Obstacle::Type>(), (std::vector<std::string>{"goalpost", "unknown", "someRobot", "opponent", "teammate", "fallenSomeRobot", "fallenOpponent", "fallenTeammate"}));
  Obstacle robot(Matrix2f::Identity(), Vector2f(1000.f, 0.f), 5u, Obstacle::opponent);
  EXPECT_EQ(robot.lastSeen, 5u);
  EXPECT_EQ(robot.velocity, Vector2f::Zero());
  EXPECT_NEAR((robot.left - Vector2f(1000.f, 80.f)).norm(), 0.f, 1e-3f);
  EXPECT_NEAR((robot.right - Vector2f(1000.f, -80.f)).norm(), 0.f, 1e-3f);
  EXPECT_TRUE(robot.isOpponent());
  EXPECT_FALSE(robot.isTeammate());
  robot.type = Obstacle::fallenOpponent;
  EXPECT_TRUE(robot.isOpponent());
  robot.type = Obstacle::fallenTeammate;
  EXPECT_TRUE(robot.isTeammate());
  robot.type = Obstacle::someRobot;
  EXPECT_FALSE(robot.isTeammate());
  EXPECT_FALSE(robot.isOpponent());

  const Obstacle mate(Matrix2f::Identity(), Vector2f(0.f, 500.f));
  EXPECT_EQ(mate.type, Obstacle::teammate);
  EXPECT_EQ(mate.lastSeen, 0u);

  // Without a blackboard a goal post has 55 mm, with FieldDimensions on it their goal post radius.
  const Obstacle post(Matrix2f::Identity(), Vector2f(2000.f, 0.f), 0u, Obstacle::goalpost);
  EXPECT_NEAR(post.left.y(), 55.f, 1e-3f);
  Blackboard blackboard;
  blackboard.alloc<FieldDimensions>("FieldDimensions").goalPostRadius = 50.f;
  Blackboard::Scope scope(blackboard);
  const Obstacle post2(Matrix2f::Identity(), Vector2f(2000.f, 0.f), 0u, Obstacle::goalpost);
  EXPECT_NEAR(post2.left.y(), 50.f, 1e-3f);

  const Obstacle full(Matrix2f::Identity(), Vector2f(1.f, 2.f), Vector2f(3.f, 4.f), Vector2f(5.f, 6.f), Vector2f(7.f, 8.f), 9u, Obstacle::unknown);
  EXPECT_EQ(full.right, Vector2f(5.f, 6.f));
  EXPECT_EQ(full.velocity, Vector2f(7.f, 8.f));
}

TEST(ObstacleTest, Fusion)
{
  Obstacle one(Matrix2f::Identity(), Vector2f(0.f, 0.f));
  const Obstacle other(Matrix2f::Identity(), Vector2f(100.f, 50.f));
  Obstacle::fusion2D(one, other);
  EXPECT_NEAR(one.center.x(), 50.f, 1e-3f);
  EXPECT_NEAR(one.center.y(), 25.f, 1e-3f);
  EXPECT_NEAR(one.covariance(0, 0), 0.5f, 1e-5f);
  EXPECT_NEAR(one.covariance(0, 1), 0.f, 1e-5f);

  // The more certain estimate dominates.
  Obstacle a(Matrix2f::Identity() * 9.f, Vector2f(0.f, 0.f));
  const Obstacle b(Matrix2f::Identity(), Vector2f(100.f, 0.f));
  Obstacle::fusion2D(a, b);
  EXPECT_NEAR(a.center.x(), 90.f, 1e-3f);
  EXPECT_NEAR(a.covariance(1, 1), 0.9f, 1e-5f);

  // Singular covariances change nothing.
  Obstacle c(Matrix2f::Zero(), Vector2f(1.f, 1.f));
  Obstacle::fusion2D(c, b);
  EXPECT_EQ(c.center, Vector2f(1.f, 1.f));
}

TEST(BallSpecificationTest, DefaultsAndShippedFile)
{
  BallSpecification ball;
  EXPECT_EQ(ball.radius, 50.f);
  EXPECT_EQ(ball.friction, -0.13f);
  EXPECT_EQ(ball.kickDistanceUpperBound, 20000.f);
  // v^2 = 2 * a * s: 2 * 130 mm/s^2 * 20000 mm.
  EXPECT_NEAR(ball.ballSpeedUpperBound(), std::sqrt(2.f * 130.f * 20000.f), 0.5f);

  InMapFile stream(configDirectory + "/Locations/Default/ballSpecification.cfg");
  ASSERT_TRUE(stream.exists());
  stream >> ball;
  EXPECT_EQ(ball.radius, 50.f);
  EXPECT_FLOAT_EQ(ball.friction, -0.35f);
  EXPECT_EQ(ball.kickDistanceUpperBound, 12000.f);
  EXPECT_NEAR(ball.ballSpeedUpperBound(), std::sqrt(2.f * 350.f * 12000.f), 0.5f);
}

TEST(MotionRequestTest, DefaultsAndIsWalking)
{
  MotionRequest request;
  EXPECT_EQ(request.motion, MotionRequest::playDead);
  EXPECT_EQ(request.kickType, KickInfo::forwardFastLeft);
  EXPECT_TRUE(request.preStepAllowed);
  EXPECT_TRUE(request.turnKickAllowed);
  EXPECT_FALSE(request.isWalking());
  for(MotionRequest::Motion motion : {MotionRequest::walkAtAbsoluteSpeed, MotionRequest::walkAtRelativeSpeed, MotionRequest::walkToPose,
        MotionRequest::walkToBallAndKick, MotionRequest::dribble, MotionRequest::replayWalk})
  {
    request.motion = motion;
    EXPECT_TRUE(request.isWalking()) << TypeRegistry::getEnumName(motion);
  }
  for(MotionRequest::Motion motion : {MotionRequest::playDead, MotionRequest::stand, MotionRequest::getUp, MotionRequest::keyframeMotion})
  {
    request.motion = motion;
    EXPECT_FALSE(request.isWalking()) << TypeRegistry::getEnumName(motion);
  }
  EXPECT_EQ(MotionRequest::numOfMotions, 10);
}

TEST(MotionInfoTest, Queries)
{
  MotionInfo info;
  EXPECT_EQ(info.executedPhase, MotionPhase::playDead);
  EXPECT_EQ(info.lastKickType, KickInfo::numOfKickTypes);
  EXPECT_TRUE(info.isMotion(MotionPhase::playDead));
  info.executedPhase = MotionPhase::walk;
  EXPECT_TRUE(info.isMotion(bit(MotionPhase::stand) | bit(MotionPhase::walk)));
  EXPECT_FALSE(info.isMotion(bit(MotionPhase::stand)));
  EXPECT_FALSE(info.isKicking());
  info.isWalkPhaseInWalkKick = true;
  EXPECT_TRUE(info.isKicking());
  info.executedPhase = MotionPhase::kick;
  EXPECT_TRUE(info.isKicking());
  info.executedPhase = MotionPhase::keyframeMotion;
  info.executedKeyframeMotion.keyframeMotion = KeyframeMotionRequest::genuflectStand;
  info.executedKeyframeMotion.mirror = true;
  EXPECT_TRUE(info.isKeyframeMotion(KeyframeMotionRequest::genuflectStand));
  EXPECT_TRUE(info.isKeyframeMotion(KeyframeMotionRequest::genuflectStand, true));
  EXPECT_FALSE(info.isKeyframeMotion(KeyframeMotionRequest::genuflectStand, false));
  EXPECT_FALSE(info.isKeyframeMotion(KeyframeMotionRequest::sitDown));
  EXPECT_EQ(names<MotionPhase::Type>(), (std::vector<std::string>{"playDead", "stand", "walk", "kick", "fall", "getUp", "keyframeMotion", "replayWalk"}));
}

TEST(EnumerationsTest, ElementLists)
{
  EXPECT_EQ(names<KickInfo::KickType>(),
    (std::vector<std::string>{"forwardFastRight", "forwardFastLeft", "forwardFastRightLong", "forwardFastLeftLong",
      "walkForwardsRight", "walkForwardsLeft", "walkForwardsRightLong", "walkForwardsLeftLong",
      "walkSidewardsRightFootToRight", "walkSidewardsLeftFootToLeft", "walkTurnRightFootToLeft",
      "walkTurnLeftFootToRight", "walkForwardStealBallLeft", "walkForwardStealBallRight",
      "walkForwardsRightAlternative", "walkForwardsLeftAlternative", "newKick"}));
  EXPECT_EQ(names<Interception::Method>(),
    (std::vector<std::string>{"stand", "genuflectFromSitting", "genuflectStandDefender", "genuflectStand", "jumpLeft", "jumpRight", "walk"}));
  EXPECT_EQ(names<Arms::Arm>(), (std::vector<std::string>{"left", "right"}));
  EXPECT_EQ(Arms::bothArmsEnumSet, 3u);
  EXPECT_EQ(names<ArmKeyFrameRequest::ArmKeyFrameId>(), (std::vector<std::string>{"useDefault", "back", "raiseArm", "keeperStand", "reverse"}));
  EXPECT_EQ(names<HeadMotionRequest::CameraControlMode>(), (std::vector<std::string>{"autoCamera", "lowerCamera", "upperCamera"}));
  EXPECT_EQ(names<HeadMotionRequest::Mode>(), (std::vector<std::string>{"panTiltMode", "targetMode", "targetOnGroundMode", "calibrationMode"}));
  EXPECT_EQ(KeyframeMotionRequest::sitDown, KeyframeMotionRequest::firstNonGetUpAction);
  EXPECT_EQ(KeyframeMotionRequest::numOfKeyframeMotionIDs, 22);
  EXPECT_STREQ(TypeRegistry::getEnumName(KeyframeMotionRequest::demoBannerWaveInitial), "demoBannerWaveInitial");
  EXPECT_EQ(names<TeamBallModel::Contributors>(), (std::vector<std::string>{"onlyMe", "oneOther", "multipleOthers", "meAndOthers"}));
}

TEST(KickInfoTest, KicksKnowTheirTypes)
{
  const KickInfo kickInfo;
  FOREACH_ENUM(KickInfo::KickType, kickType)
  EXPECT_EQ(kickInfo[kickType].kickType, kickType);
  EXPECT_EQ(KickRequest::getKickMotionFromName("kickForwardFastLong"), KickRequest::kickForwardFastLong);
  EXPECT_EQ(KickRequest::getKickMotionFromName("noSuchKick"), KickRequest::numOfKickMotionIDs);
}

TEST(MiscellaneousTest, Defaults)
{
  const HeadMotionRequest head;
  EXPECT_EQ(head.mode, HeadMotionRequest::panTiltMode);
  EXPECT_EQ(head.cameraControlMode, HeadMotionRequest::lowerCamera);
  EXPECT_EQ(head.speed, 1.f);
  const ArmMotionRequest arms;
  EXPECT_EQ(arms.armMotion[Arms::left], ArmMotionRequest::none);
  EXPECT_EQ(arms.armMotion[Arms::right], ArmMotionRequest::none);
  EXPECT_EQ(arms.armKeyFrameRequest.arms[Arms::left].motion, ArmKeyFrameRequest::useDefault);
  const HeadOrientation orientation;
  EXPECT_EQ(orientation.pan, 0.f);
  EXPECT_EQ(orientation.tilt, 0.f);
  const ObstacleModel obstacles;
  EXPECT_TRUE(obstacles.obstacles.empty());
}
