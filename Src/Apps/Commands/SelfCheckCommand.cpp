/**
 * @file Apps/Commands/SelfCheckCommand.cpp
 *
 * mcsda selfcheck: loads the configuration of one robot, builds its module graph and its cards,
 * plays a few frames in READY and PLAYING and prints what was built and what the behaviour did.
 */

#include "CommandLine.h"
#include "Representations/BehaviorControl/ActivationGraph.h"
#include "Representations/Communication/GameInfo.h"
#include "Representations/Communication/RobotInfo.h"
#include "Representations/Communication/TeamInfo.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Infrastructure/ExtendedGameInfo.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Modeling/BallModel.h"
#include "Representations/MotionControl/MotionRequest.h"
#include "Tools/Communication/RoboCupGameControlData.h"
#include "Tools/BehaviorControl/Framework/Card/Card.h"
#include "Tools/Framework/RobotProcess.h"
#include <chrono>
#include <iostream>
#include <stdexcept>

namespace
{
  const char* const usage =
    "Usage: mcsda selfcheck [--config DIR]\n\n"
    "Checks the framework on the shipped configuration: reads Config/settings.cfg, builds the\n"
    "module graph of the configured scenario (threads.cfg on the search path), creates every card\n"
    "and skill, plays frames and prints the graph, the cards played and the motion\n"
    "requested (INITIAL, READY, PLAYING without and with the ball in sight). Exit code 0 if everything works, 2 with file:line messages if not.\n\n"
    "  --config DIR   configuration folder (default: ./Config, else the source tree's Config)\n";

  /**
   * Plays frames in one game state and prints the cards played and the motion requested.
   * @param ballSeen Whether the robot sees the ball 1 m ahead in these frames.
   */
  void playFrames(RobotProcess& robot, unsigned char gameState, int frames, bool ballSeen, unsigned& time)
  {
    robot.get<GameInfo>("GameInfo").state = gameState;
    BallModel& ball = robot.get<BallModel>("BallModel");
    for(int frame = 0; frame < frames; ++frame)
    {
      time += 33;
      robot.get<FrameInfo>("FrameInfo").time = time;
      if(ballSeen)
      {
        ball.estimate.position = Vector2f(1000.f, 0.f);
        ball.timeWhenLastSeen = time;
      }
      robot.execute();
    }
    std::cout << "  " << robot.get<GameInfo>("GameInfo").getStateAsString() << (ballSeen ? ", ball seen" : "") << ":";
    for(const ActivationGraph::Node& node : robot.get<ActivationGraph>("ActivationGraph").graph)
      std::cout << " " << node.option << (node.state.empty() ? "" : "/" + node.state);
    const MotionRequest& motionRequest = robot.get<MotionRequest>("MotionRequest");
    std::cout << " -> motion " << TypeRegistry::getEnumName(motionRequest.motion) << "\n";
  }

  int run(const std::vector<std::string>& arguments)
  {
    std::string config;
    for(std::size_t i = 0; i < arguments.size(); ++i)
    {
      if(arguments[i] == "--config" && i + 1 < arguments.size())
        config = arguments[++i];
      else
      {
        std::cerr << "mcsda selfcheck: unknown argument '" << arguments[i] << "'\n"
                  << usage;
        return CommandLine::badInput;
      }
    }
    config = CommandLine::configDirectory(config);
    const auto start = std::chrono::steady_clock::now();

    const Settings settings = Settings::load(config);
    std::cout << "configuration: " << config << "\n"
              << "settings: team " << settings.teamNumber << " (" << TypeRegistry::getEnumName(settings.teamColor)
              << "), player " << settings.playerNumber << ", location " << settings.location << ", scenario "
              << settings.scenario << "\n";

    RobotProcess robot(settings, config);
    std::cout << "module graph (" << robot.getThreadsFile() << "), in execution order:\n";
    for(const ModuleManager::Node& node : robot.getModules().getNodes())
    {
      std::cout << "  " << node.descriptor->name << ": provides";
      for(const ModuleBase::Info& info : node.provides)
        std::cout << " " << info.representation;
      std::cout << "; requires " << node.requires_.size() << " representations\n";
    }
    std::cout << "skills and cards: " << CardRegistry::descriptors().size() << " card types, "
              << SkillImplementationDescriptor::all().size() << " skill implementations\n";

    RobotInfo& robotInfo = robot.get<RobotInfo>("RobotInfo");
    robotInfo.number = settings.playerNumber;
    robotInfo.penalty = PENALTY_NONE;
    robot.get<OwnTeamInfo>("OwnTeamInfo").teamNumber = static_cast<uint8_t>(settings.teamNumber);
    robot.get<GameInfo>("GameInfo").kickingTeam = static_cast<uint8_t>(settings.teamNumber);
    robot.get<ExtendedGameInfo>("ExtendedGameInfo").timeSinceLastPenaltyEnded = 60000; // not just unpenalised
    std::cout << "frames played:\n";
    unsigned time = 100000; // well after the ball was last seen (never)
    playFrames(robot, STATE_INITIAL, 3, false, time);
    playFrames(robot, STATE_READY, 3, false, time);
    playFrames(robot, STATE_PLAYING, 45, false, time);
    playFrames(robot, STATE_PLAYING, 3, true, time);

    const FieldDimensions& field = robot.get<FieldDimensions>("FieldDimensions");
    if(field.xPosOpponentGroundLine <= 0.f || field.yPosLeftSideline <= 0.f)
      throw std::runtime_error("FieldDimensions were not provided");
    std::cout << "field: " << 2.f * field.xPosOpponentGroundLine << " mm x " << 2.f * field.yPosLeftSideline << " mm\n";
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::cout << "self-check passed (" << static_cast<int>(ms) << " ms)\n";
    return 0;
  }
}

MCSDA_COMMAND(selfCheck, "selfcheck", "check the framework on the configuration (load, build, play frames)", usage, run);
