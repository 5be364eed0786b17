/**
 * @file Simulation/Robots/SimulatedRobot.h
 *
 * One robot of a simulated match: its own RobotProcess (settings, blackboard and module graph
 * of its team's scenario), its perception and GameController view. Each behaviour frame it
 * writes what perception, motion and infrastructure provide on a NAO into its blackboard,
 * executes the module graph, and hands the requested motion to the world.
 */

#pragma once

#include "Representations/BehaviorControl/ActivationGraph.h"
#include "Representations/BehaviorControl/BehaviorStatus.h"
#include "Representations/BehaviorControl/DefenderAction.h"
#include "Representations/BehaviorControl/TeamBehaviorStatus.h"
#include "Representations/Communication/TeamData.h"
#include "Representations/Modeling/TeamBallModel.h"
#include "Representations/MotionControl/HeadMotionRequest.h"
#include "Representations/MotionControl/MotionRequest.h"
#include "Representations/MotionControl/OdometryData.h"
#include "SimulatedGameController.h"
#include "SimulatedPerception.h"
#include "SimulatedTeamCommunication.h"
#include "Tools/Framework/RobotProcess.h"
#include <memory>
#include <string>

class SimulatedRobot
{
public:
  /** Builds the robot's process for the scenario (ConfigError / ModuleGraphError on bad configuration). */
  SimulatedRobot(const SimModel& model, int index, const std::string& configDirectory, const std::string& scenario, std::uint64_t seed);

  /** A copy of a robot: its process (blackboard, modules, cards, skills), perception and GameController state (MatchSnapshot). */
  SimulatedRobot(const SimulatedRobot& other);
  SimulatedRobot& operator=(const SimulatedRobot&) = delete;

  /** Gives the robot's perception a new random generator (its state is kept). */
  void reseedPerception(std::uint64_t seed) { perception.reseed(seed); }

  /**
   * One behaviour frame: perceive, decide, and put the motion command into the state.
   * @param delayedBall The ball as perception sees it (with latency).
   */
  void think(const SimModel& model, WorldState& state, const SimBallState& delayedBall, SimulatedTeamCommunication& communication);

  /** Where a robot's time goes (accumulated only if profiling is enabled), seconds. */
  struct Timings
  {
    double inputs = 0.0; /**< Perception, GameController, team ball. */
    double behavior = 0.0; /**< The module graph. */
    double outputs = 0.0; /**< Motion command, team message. */
  };
  void enableProfiling(Timings* timings) { profile = timings; }

  const MotionRequest& motionRequest() const { return *theMotionRequest; }
  const BehaviorStatus& behaviorStatus() const { return *theBehaviorStatus; }
  const ActivationGraph& activationGraph() const { return *theActivationGraph; }
  const BallModel& ballModel() const { return *theBallModel; }
  const RobotPose& robotPose() const { return *theRobotPose; }
  /** The MCSDA defender's decision, if the robot's module graph provides one (else nullptr). */
  const DefenderAction* defenderAction() const { return theDefenderAction; }
  RobotProcess& process() { return *robotProcess; }

private:
  /** Looks up the representations the simulator writes and reads in the robot's blackboard. */
  void bindRepresentations();
  void updateTeamBall(unsigned now);
  /** Fills in every field of the team message this robot sends now. */
  void fillMessage(unsigned now, Teammate& teammate) const;

  int index;
  Timings* profile = nullptr;
  const DefenderAction* theDefenderAction = nullptr;
  std::unique_ptr<RobotProcess> robotProcess;
  SimulatedPerception perception;
  SimulatedGameController gameController;
  float frameSeconds;
  Pose2f fromOdometryOrigin; /**< The inverse of the start pose: odometry is the motion since then. */

  // Inputs, written every frame.
  FrameInfo* theFrameInfo;
  GameInfo* theGameInfo;
  OwnTeamInfo* theOwnTeamInfo;
  OpponentTeamInfo* theOpponentTeamInfo;
  RobotInfo* theRobotInfo;
  ExtendedGameInfo* theExtendedGameInfo;
  MotionInfo* theMotionInfo;
  OdometryData* theOdometryData;
  RobotPose* theRobotPose;
  BallModel* theBallModel;
  ObstacleModel* theObstacleModel;
  TeamData* theTeamData;
  TeamBallModel* theTeamBallModel;
  // Outputs.
  MotionRequest* theMotionRequest;
  HeadMotionRequest* theHeadMotionRequest;
  BehaviorStatus* theBehaviorStatus;
  TeamBehaviorStatus* theTeamBehaviorStatus;
  ActivationGraph* theActivationGraph;
};
