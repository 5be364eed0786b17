/**
 * @file Apps/Commands/SelfCheckCommand.cpp
 *
 * mcsda selfcheck: loads the configuration of one robot, builds its module graph and its cards,
 * plays a few frames in READY and PLAYING and prints what was built and what the behaviour did;
 * checks that the seed registry's held-out seeds are disjoint from the used ones.
 */

#include "CommandLine.h"
#include "CommonOptions.h"
#include "Learning/Evaluation/SeedRegistry.h"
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
#include "Simulation/Match/MatchSnapshot.h"
#include <chrono>
#include <iostream>
#include <memory>
#include <stdexcept>

namespace
{
  const char* const description =
    "Checks the framework on the shipped configuration: reads CONFIG/settings.cfg, builds the module\n"
    "graph of the configured scenario (threads.cfg on the search path), creates every card and skill,\n"
    "plays frames and prints the graph, the cards played and the motion requested (INITIAL, READY,\n"
    "PLAYING without and with the ball in sight), and checks that the held-out seeds of the seed registry\n"
    "CONFIG/Learning/seeds.cfg are disjoint from the used ones. It then plays 10 s of a match of the\n"
    "scenario against itself, takes a whole-match snapshot and plays the copy and the match side by side\n"
    "for 30 behaviour frames: a module, card or skill whose copy does not keep its state is named (exit 1;\n"
    "Docs/Snapshots.md). Anything wrong in the configuration gives exit code 2 with file:line messages.\n";

  /** A match of the scenario against itself, 10 s into it, checked against its own snapshot. */
  void checkSnapshots(const std::string& config, const std::string& scenario)
  {
    MatchSetup setup;
    setup.scene = config + "/Scenes/Game5vs5.ros2";
    setup.configDirectory = config;
    setup.scenarios = {scenario, scenario};
    setup.startPlaying = true;
    Match match(setup);
    while(match.state().time < 10000 && match.step())
      continue;
    MatchSnapshots::verify(match, 30);
    std::cout << "snapshots: a copy of a " << scenario << " match played 30 frames as the match did\n";
  }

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

  int run(const std::string& given)
  {
    const std::string config = CommonOptions::configDirectory(given);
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
    const std::string seedsFile = config + "/Learning/seeds.cfg";
    const SeedRegistry seeds = SeedRegistry::read(seedsFile);
    const std::string heldOutUsed = seeds.heldOutUsed();
    if(!heldOutUsed.empty())
      throw std::runtime_error(seedsFile + ": " + heldOutUsed);
    std::cout << "seed registry: the held-out seeds " << seeds.heldOutRange() << " are disjoint from the used ones\n";
    checkSnapshots(config, settings.scenario);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::cout << "self-check passed (" << static_cast<int>(ms) << " ms)\n";
    return CommandLine::done;
  }

  CommandLine::Run declare(CLI::App& app)
  {
    auto config = std::make_shared<std::string>();
    CommandLine::describe(app, description);
    CommonOptions::addConfig(app, *config);
    return [config](const std::vector<std::string>&) {
      try
      {
        return run(*config);
      }
      catch(const SnapshotMismatch& error) // code, not configuration
      {
        std::cerr << "mcsda selfcheck: " << error.what() << "\n";
        return CommandLine::failed;
      }
      catch(const std::exception& error) // whatever is wrong in the configuration
      {
        std::cerr << "mcsda selfcheck: " << error.what() << "\n";
        return CommandLine::badInput;
      }
    };
  }
}

MCSDA_COMMAND(selfCheck, "selfcheck", "check the framework on the configuration (load, build, play frames)", declare);
