/**
 * @file Simulation/Robots/SimulatedRobot.cpp
 */

#include "SimulatedRobot.h"
#include "MotionRequestTranslator.h"
#include "Tools/Communication/RoboCupGameControlData.h"
#include "Tools/Math/PoseTransform.h"
#include <algorithm>
#include <chrono>
#include <cmath>

namespace
{
  Settings::TeamColor settingsColor(const std::string& name, int team)
  {
    FOREACH_ENUM(Settings::TeamColor, color)
    if(name == TypeRegistry::getEnumName(color))
      return color;
    return team == 0 ? Settings::red : Settings::blue;
  }
}

SimulatedRobot::SimulatedRobot(const SimModel& model, int index, const std::string& configDirectory, const std::string& scenario, std::uint64_t seed) : index(index), perception(index, seed), gameController(model, index), frameSeconds(1.f / static_cast<float>(model.match.behaviorRate))
{
  const SimModel::Robot& robot = model.robots[index];
  Settings settings;
  settings.teamNumber = SimulatedGameController::teamNumber(model, robot.team);
  settings.teamPort = 10000 + settings.teamNumber;
  settings.teamColor = settingsColor(robot.teamColor, robot.team);
  settings.playerNumber = robot.number;
  settings.scenario = scenario;
  robotProcess = std::make_unique<RobotProcess>(settings, configDirectory);
  fromOdometryOrigin = robot.startPose.inverse();
  bindRepresentations();
}

SimulatedRobot::SimulatedRobot(const SimulatedRobot& other) : index(other.index), robotProcess(std::make_unique<RobotProcess>(*other.robotProcess)), perception(other.perception), gameController(other.gameController),
                                                              frameSeconds(other.frameSeconds), fromOdometryOrigin(other.fromOdometryOrigin)
{
  bindRepresentations();
}

void SimulatedRobot::bindRepresentations()
{
  RobotProcess& p = *robotProcess;
  theFrameInfo = &p.get<FrameInfo>("FrameInfo");
  theGameInfo = &p.get<GameInfo>("GameInfo");
  theOwnTeamInfo = &p.get<OwnTeamInfo>("OwnTeamInfo");
  theOpponentTeamInfo = &p.get<OpponentTeamInfo>("OpponentTeamInfo");
  theRobotInfo = &p.get<RobotInfo>("RobotInfo");
  theExtendedGameInfo = &p.get<ExtendedGameInfo>("ExtendedGameInfo");
  theMotionInfo = &p.get<MotionInfo>("MotionInfo");
  theOdometryData = &p.get<OdometryData>("OdometryData");
  theRobotPose = &p.get<RobotPose>("RobotPose");
  theBallModel = &p.get<BallModel>("BallModel");
  theObstacleModel = &p.get<ObstacleModel>("ObstacleModel");
  theTeamData = &p.get<TeamData>("TeamData");
  theTeamBallModel = &p.get<TeamBallModel>("TeamBallModel");
  theMotionRequest = &p.get<MotionRequest>("MotionRequest");
  theHeadMotionRequest = &p.get<HeadMotionRequest>("HeadMotionRequest");
  theBehaviorStatus = &p.get<BehaviorStatus>("BehaviorStatus");
  theTeamBehaviorStatus = &p.get<TeamBehaviorStatus>("TeamBehaviorStatus");
  theActivationGraph = &p.get<ActivationGraph>("ActivationGraph");
  if(p.getBlackboard().exists("DefenderAction"))
    theDefenderAction = &p.get<DefenderAction>("DefenderAction");
}

void SimulatedRobot::think(const SimModel& model, WorldState& state, const SimBallState& delayedBall, SimulatedTeamCommunication& communication)
{
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = profile ? Clock::now() : Clock::time_point();
  SimRobotState& self = state.robots[index];
  // The head turns towards where the behaviour wanted it last frame.
  const float maxPan = model.perception.headPanSpeed * frameSeconds;
  self.headPan += std::clamp(Angle::normalize(self.headPanTarget - self.headPan), -maxPan, maxPan);

  gameController.update(model, state, *theGameInfo, *theOwnTeamInfo, *theOpponentTeamInfo, *theRobotInfo, *theExtendedGameInfo, *theFrameInfo, *theMotionInfo);
  perception.update(model, state, delayedBall, *theRobotPose, *theBallModel, *theObstacleModel);
  // The walk's odometry is taken as exact: the robot's true motion since the start.
  static_cast<Pose2f&>(*theOdometryData) = fromOdometryOrigin * self.pose;
  communication.receive(index, *theTeamData);
  updateTeamBall(state.time);
  const Clock::time_point inputsDone = profile ? Clock::now() : Clock::time_point();

  robotProcess->execute();
  const Clock::time_point behaviorDone = profile ? Clock::now() : Clock::time_point();

  self.command = MotionRequestTranslator::translate(model, *theMotionRequest, self.pose);
  self.headPanTarget = MotionRequestTranslator::headPan(model, *theHeadMotionRequest);
  self.speedFactor = std::max(0.f, 1.f + state.random.normal(model.robot.walk.speedNoise));
  if(communication.isDue(state.time, index))
    fillMessage(state.time, communication.post(state.time, index));
  if(profile)
  {
    profile->inputs += std::chrono::duration<double>(inputsDone - start).count();
    profile->behavior += std::chrono::duration<double>(behaviorDone - inputsDone).count();
    profile->outputs += std::chrono::duration<double>(Clock::now() - behaviorDone).count();
  }
}

void SimulatedRobot::fillMessage(unsigned now, Teammate& teammate) const
{
  teammate.number = theRobotInfo->number;
  teammate.isGoalkeeper = theRobotInfo->number == 1;
  teammate.isPenalized = theRobotInfo->penalty != PENALTY_NONE;
  teammate.isUpright = theMotionInfo->executedPhase != MotionPhase::getUp;
  teammate.hasGroundContact = true;
  teammate.timeWhenLastUpright = now;
  teammate.timeOfLastGroundContact = now;
  teammate.timeWhenLastPacketSent = now;
  teammate.timeWhenLastPacketReceived = 0;
  teammate.timeWhenStatusChanged = 0;
  teammate.sequenceNumber = 0;
  teammate.returnSequenceNumber = 0;
  teammate.status = teammate.isPenalized ? Teammate::PENALIZED : teammate.isUpright ? Teammate::PLAYING
                                                                                    : Teammate::FALLEN;
  teammate.theRobotPose = *theRobotPose;
  teammate.theBallModel = *theBallModel;
  teammate.theFrameInfo = *theFrameInfo;
  teammate.theObstacleModel = *theObstacleModel;
  teammate.theBehaviorStatus = *theBehaviorStatus;
  teammate.theTeamBehaviorStatus = *theTeamBehaviorStatus;
}

void SimulatedRobot::updateTeamBall(unsigned now)
{
  // The own ball if seen recently, else the most recent teammate's, as field coordinates.
  TeamBallModel& teamBall = *theTeamBallModel;
  const BallModel* best = nullptr;
  const RobotPose* pose = nullptr;
  bool own = false;
  if(theBallModel->timeWhenLastSeen > 0 && now - theBallModel->timeWhenLastSeen < 2000)
  {
    best = theBallModel;
    pose = theRobotPose;
    own = true;
  }
  for(const Teammate& teammate : theTeamData->teammates)
    if(!teammate.isPenalized && teammate.theBallModel.timeWhenLastSeen > 0 && now - teammate.theBallModel.timeWhenLastSeen < 4000 &&
      (!best || (!own && teammate.theBallModel.timeWhenLastSeen > best->timeWhenLastSeen)))
    {
      best = &teammate.theBallModel;
      pose = &teammate.theRobotPose;
    }
  teamBall.isValid = best != nullptr;
  if(!best)
    return;
  const PoseTransform toField(*pose);
  teamBall.position = toField * best->estimate.position;
  teamBall.velocity = toField.rotate(best->estimate.velocity);
  teamBall.timeWhenLastValid = now;
  teamBall.timeWhenLastSeen = best->timeWhenLastSeen;
  teamBall.contributors = own ? TeamBallModel::onlyMe : TeamBallModel::oneOther;
}
