/**
 * @file BaselineTestSupport.h
 *
 * One robot of a baseline team as the simulator would run it: a RobotProcess on the shipped
 * Config (a scenario of choice), with its pose, its ball, its teammates and the game state
 * written into its blackboard before each frame, and helpers that read what it decided.
 */

#pragma once

#include "Representations/BehaviorControl/ActivationGraph.h"
#include "Representations/BehaviorControl/BehaviorStatus.h"
#include "Representations/BehaviorControl/TeamBehaviorStatus.h"
#include "Representations/Communication/GameInfo.h"
#include "Representations/Communication/RobotInfo.h"
#include "Representations/Communication/TeamData.h"
#include "Representations/Communication/TeamInfo.h"
#include "Representations/Infrastructure/ExtendedGameInfo.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Modeling/BallModel.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Modeling/TeamBallModel.h"
#include "Representations/MotionControl/HeadMotionRequest.h"
#include "Representations/MotionControl/MotionRequest.h"
#include "Tools/Communication/RoboCupGameControlData.h"
#include "Tools/Framework/RobotProcess.h"
#include <stdexcept>
#include <string>

class BaselineRobot
{
public:
  static constexpr int ownTeam = 5;
  static constexpr int opponentTeam = 7;

  /** A robot with a player number in a scenario (of a configuration folder), in the playing state, not just unpenalised. */
  explicit BaselineRobot(int number, const std::string& scenario = "Default", const std::string& configDirectory = std::string(MCSDA_SOURCE_DIR) + "/Config")
    : robot(settingsFor(number, scenario), configDirectory)
  {
    robot.get<OwnTeamInfo>("OwnTeamInfo").teamNumber = ownTeam;
    robot.get<OpponentTeamInfo>("OpponentTeamInfo").teamNumber = opponentTeam;
    gameInfo().state = STATE_PLAYING;
    gameInfo().kickingTeam = ownTeam;
    robot.get<ExtendedGameInfo>("ExtendedGameInfo").timeSinceLastPenaltyEnded = 60000;
  }

  GameInfo& gameInfo() { return robot.get<GameInfo>("GameInfo"); }
  TeamData& teamData() { return robot.get<TeamData>("TeamData"); }
  const MotionRequest& motion() { return robot.get<MotionRequest>("MotionRequest"); }
  const BehaviorStatus& behavior() { return robot.get<BehaviorStatus>("BehaviorStatus"); }
  const HeadMotionRequest& head() { return robot.get<HeadMotionRequest>("HeadMotionRequest"); }
  const PlayerRole& role() { return robot.get<TeamBehaviorStatus>("TeamBehaviorStatus").role; }

  /** Places the robot (field coordinates). */
  void setPose(const Pose2f& pose) { robot.get<RobotPose>("RobotPose") = pose; }

  /** The robot sees the ball at a field position from now on. */
  void seeBall(const Vector2f& onField)
  {
    ballSeen = true;
    ballOnField = onField;
  }

  /** The robot no longer sees the ball. */
  void loseBall() { ballSeen = false; }

  /** Adds a playing teammate at a pose; if it sees the ball, it sees it at ballOnField from now on. */
  Teammate& addTeammate(int number, const Pose2f& pose, bool seesBall = true)
  {
    Teammate teammate;
    teammate.number = number;
    teammate.isGoalkeeper = number == 1;
    teammate.isPenalized = false;
    teammate.status = Teammate::PLAYING;
    teammate.theRobotPose = pose;
    teammate.theBallModel.timeWhenLastSeen = seesBall ? 1 : 0; // refreshed in every frame while seesBall
    teamData().teammates.push_back(teammate);
    return teamData().teammates.back();
  }

  /** A teammate by number (it must exist). */
  Teammate& teammate(int number)
  {
    for(Teammate& teammate : teamData().teammates)
      if(teammate.number == number)
        return teammate;
    throw std::logic_error("no teammate " + std::to_string(number));
  }

  /** Plays frames (33 ms each), refreshing what the robot and its teammates see. */
  void play(int frames = 1)
  {
    for(int i = 0; i < frames; ++i)
    {
      time += 33;
      robot.get<FrameInfo>("FrameInfo").time = time;
      BallModel& ball = robot.get<BallModel>("BallModel");
      const RobotPose& pose = robot.get<RobotPose>("RobotPose");
      if(ballSeen)
      {
        ball.estimate.position = pose.inversePose * ballOnField;
        ball.timeWhenLastSeen = time;
        ball.timeWhenDisappeared = time; // as B-Human's ball model does while the ball is seen
      }
      for(Teammate& teammate : teamData().teammates)
        if(teammate.theBallModel.timeWhenLastSeen > 0)
        {
          teammate.theBallModel.estimate.position = teammate.theRobotPose.inverse() * ballOnField;
          teammate.theBallModel.timeWhenLastSeen = time;
        }
      robot.execute();
    }
  }

  /** The card played last in the last frame (the one from the deck), as "Card/state". */
  std::string card()
  {
    const std::vector<ActivationGraph::Node>& graph = robot.get<ActivationGraph>("ActivationGraph").graph;
    if(graph.empty())
      return "";
    return graph.back().option + (graph.back().state.empty() ? "" : "/" + graph.back().state);
  }

  /** The walk target of the last frame in field coordinates. */
  Pose2f walkTargetOnField()
  {
    return Pose2f(robot.get<RobotPose>("RobotPose")) + motion().walkTarget;
  }

  /** The kick direction of the last frame in field coordinates. */
  float kickDirectionOnField()
  {
    return Angle::normalize(robot.get<RobotPose>("RobotPose").rotation + motion().targetDirection);
  }

  RobotProcess robot;
  unsigned time = 100000; /**< The time of the last frame (ms). */
  bool ballSeen = false; /**< Whether the robot sees the ball. */
  Vector2f ballOnField = Vector2f::Zero(); /**< Where the ball is (field coordinates). */

private:
  static Settings settingsFor(int number, const std::string& scenario)
  {
    Settings settings;
    settings.playerNumber = number;
    settings.scenario = scenario;
    return settings;
  }
};
