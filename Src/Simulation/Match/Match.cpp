/**
 * @file Simulation/Match/Match.cpp
 */

#include "Match.h"
#include "Platform/File.h"
#include "Tools/Global.h"
#include "Tools/Settings.h"
#include "Tools/Streams/SimpleMap.h"
#include "Simulation/Scene/SceneLoader.h"
#include "Simulation/World/RandomStreams.h"
#include "Simulation/World/SimReferee.h"
#include "Simulation/World/SimWorld.h"
#include <chrono>

namespace
{
  SimModel loadModel(const MatchSetup& setup)
  {
    const SceneModel scene = SceneLoader::load(setup.scene);
    return SimModel::build(scene, setup.configDirectory);
  }
}

Match::Match(const MatchSetup& setup) : Match(setup, loadModel(setup)) {}

Match::Match(const MatchSetup& setup, const SimModel& model) : matchSetup(setup), stats(model)
{
  init(model);
}

Match::Match(const Match& other) : matchSetup(other.matchSetup), sharedModel(other.sharedModel), world(other.world), communication(std::make_unique<SimulatedTeamCommunication>(*other.communication)),
                                   stats(other.stats), ballHistory(other.ballHistory), stepEvents(other.stepEvents), frameCount(other.frameCount), thought(other.thought)
{
  robots.reserve(other.robots.size());
  for(const std::unique_ptr<SimulatedRobot>& robot : other.robots)
    robots.push_back(std::make_unique<SimulatedRobot>(*robot));
}

namespace
{
  /** The statistics and the trainer take the Default scenario's defender (SimModel::defenderNumber): a team's scenario may not name another. */
  void checkDefenderNumber(const SimModel& model, const std::string& configDirectory, const std::string& scenario)
  {
    Settings settings;
    settings.scenario = scenario;
    Global::Scope scope(settings, configDirectory);
    const int defenderNumber = loadDefenderNumber();
    if(defenderNumber != model.defenderNumber)
      throw ConfigError(File::findConfigFile("defenderPolicyProvider.cfg") + ": defenderNumber = " + std::to_string(defenderNumber) + " in scenario '" + scenario +
        "', but " + std::to_string(model.defenderNumber) + " in Default: the match statistics and the trainer take one defender number for every team");
  }
}

void Match::init(SimModel model)
{
  if(matchSetup.halfDuration >= 0)
    model.referee.halfDuration = matchSetup.halfDuration;
  if(matchSetup.oracle >= 0)
    model.perception.oracle = matchSetup.oracle != 0;
  for(int team = 0; team < 2; ++team)
    if(model.teamSize(team) > MAX_NUM_PLAYERS)
      throw std::runtime_error("team " + std::to_string(team + 1) + " has " + std::to_string(model.teamSize(team)) + " robots; the B-Human 2021 GameController data allows " +
        std::to_string(MAX_NUM_PLAYERS));
  for(int team = 0; team < 2; ++team)
    if(team == 0 || matchSetup.scenarios[1] != matchSetup.scenarios[0])
      checkDefenderNumber(model, matchSetup.configDirectory, matchSetup.scenarios[team]);
  sharedModel = std::make_shared<const SimModel>(std::move(model));
  const SimModel& simModel = *sharedModel;
  stats = MatchStatistics(simModel);
  world = SimWorld::initialState(simModel, matchSetup.seed, matchSetup.kickOffTeam);
  if(matchSetup.startPlaying)
    SimReferee::startPlaying(simModel, world);
  communication = std::make_unique<SimulatedTeamCommunication>(simModel, streamSeed(matchSetup.seed, RandomStream::teamCommunication));
  for(int i = 0; i < world.robotCount; ++i)
    robots.push_back(std::make_unique<SimulatedRobot>(simModel, i, matchSetup.configDirectory, matchSetup.scenarios[simModel.robots[i].team], memberSeed(matchSetup.seed, RandomStream::robotPerception, static_cast<std::uint64_t>(i))));
  ballHistory.pushBack() = {world.time, world.ball};
}

void Match::reseed(SimRandom& random)
{
  world.random.reseed(random.next());
  communication->reseed(random.next());
  for(std::unique_ptr<SimulatedRobot>& robot : robots)
    robot->reseedPerception(random.next());
}

const SimBallState& Match::delayedBall() const
{
  const SimModel& simModel = *sharedModel;
  const unsigned latency = static_cast<unsigned>(std::max(0, simModel.perception.ballLatency));
  for(std::size_t i = ballHistory.size(); i-- > 0;)
    if(ballHistory[i].first + latency <= world.time)
      return ballHistory[i].second;
  return ballHistory.front().second;
}

bool Match::thinksInNextStep() const
{
  // Behaviour frame k is due at k / behaviorRate seconds.
  const unsigned nextFrame = static_cast<unsigned>(static_cast<std::uint64_t>(frameCount) * 1000u / static_cast<unsigned>(sharedModel->match.behaviorRate));
  return !world.game.over && world.time >= nextFrame;
}

bool Match::step()
{
  const SimModel& simModel = *sharedModel;
  stepEvents.clear();
  if(world.game.over)
    return false;
  thought = thinksInNextStep();
  if(thought)
  {
    communication->deliver(world.time);
    const SimBallState& ball = delayedBall();
    for(std::unique_ptr<SimulatedRobot>& robot : robots)
      robot->think(simModel, world, ball, *communication);
    ++frameCount;
  }
  const auto worldStart = profiling ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point();
  SimWorld::step(simModel, world, &stepEvents);
  stats.addEvents(simModel, world, stepEvents);
  stats.addStep(simModel, world);
  if(profiling)
    timing.world += std::chrono::duration<double>(std::chrono::steady_clock::now() - worldStart).count();
  ballHistory.pushBack() = {world.time, world.ball};
  const unsigned keep = static_cast<unsigned>(std::max(0, simModel.perception.ballLatency)) + 2u * static_cast<unsigned>(simModel.match.stepDuration);
  while(ballHistory.size() > 2 && ballHistory.front().first + keep < world.time)
    ballHistory.popFront();
  return !world.game.over;
}

void Match::enableProfiling()
{
  profiling = true;
  for(std::unique_ptr<SimulatedRobot>& robot : robots)
    robot->enableProfiling(&timing.robots);
}

void Match::run()
{
  while(step())
    continue;
}
