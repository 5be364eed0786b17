/**
 * @file Simulation/World/SimModel.cpp
 */

#include "SimModel.h"
#include "Tools/Messages.h"
#include "Platform/File.h"
#include "Modules/BehaviorControl/DefenderPolicyProvider/DefenderPolicyProvider.h"
#include "Tools/Communication/RoboCupGameControlData.h"
#include "Representations/Configuration/BallSpecificationFile.h"
#include "Simulation/Scene/SceneModel.h"
#include "Tools/Global.h"
#include "Tools/Settings.h"
#include "Tools/Streams/InStreams.h"
#include "Tools/Streams/ParameterRules.h"
#include <algorithm>
#include <cmath>
#include <stdexcept>

void loadSimParameters(Streamable& parameters, const std::string& configDirectory, const std::string& fileName, const std::function<void(ParameterRules&)>& checkRules)
{
  const std::string path = configDirectory + "/Simulation/" + fileName;
  if(!File::exists(path))
    throw UnreadableFileError(path);
  InMapFile stream(path);
  stream >> parameters;
  ParameterRules rules(stream);
  checkRules(rules);
  rules.check();
}

int loadDefenderNumber()
{
  const std::string file = "defenderPolicyProvider.cfg";
  const std::string path = File::findConfigFile(file);
  if(path.empty())
    throw ConfigError(Messages::notOnSearchPath(file) + " (the parameters of DefenderPolicyProvider, with the defender's number)");
  DefenderPolicyProviderModule::Parameters parameters{};
  InMapFile stream(path);
  stream >> parameters;
  ParameterRules rules(stream);
  rules.within("defenderNumber", parameters.defenderNumber, 1, MAX_NUM_PLAYERS); // a player number, as RobotInfo has it
  rules.check();
  return parameters.defenderNumber;
}

int SimModel::teamSize(int team) const
{
  return static_cast<int>(std::count_if(robots.begin(), robots.end(), [team](const Robot& robot) { return robot.team == team; }));
}

int SimModel::robotIndex(int team, int number) const
{
  for(std::size_t i = 0; i < robots.size(); ++i)
    if(robots[i].team == team && robots[i].number == number)
      return static_cast<int>(i);
  return -1;
}

float SimModel::fieldDiagonal() const
{
  return std::sqrt(sqr(2.f * field.xPosOpponentGroundLine) + sqr(2.f * field.yPosLeftSideline));
}

SimModel SimModel::build(const SceneModel& scene, const std::string& configDirectory)
{
  SimModel model;
  {
    Settings settings;
    Global::Scope scope(settings, configDirectory);
    model.field.load();
    loadBallSpecification(model.ballSpecification);
    model.defenderNumber = loadDefenderNumber();
  }
  loadSimParameters(model.robot, configDirectory, "robot.cfg", [&model](ParameterRules& rules) { SimParameterRules::check(rules, model.robot); });
  loadSimParameters(model.referee, configDirectory, "referee.cfg", [&model](ParameterRules& rules) { SimParameterRules::check(rules, model.referee, model.field); });
  loadSimParameters(model.perception, configDirectory, "perception.cfg", [&model](ParameterRules& rules) { SimParameterRules::check(rules, model.perception); });
  loadSimParameters(model.match, configDirectory, "match.cfg", [&model](ParameterRules& rules) { SimParameterRules::check(rules, model.match); });

  model.ballRadius = model.ballSpecification.radius;
  model.ballDeceleration = -model.ballSpecification.friction * 1000.f;
  if(!scene.ball())
    throw std::runtime_error("the scene has no ball (a body in the compound 'balls')");
  model.ballMass = scene.ball()->mass * 1000.f;

  for(const SceneRobot& sceneRobot : scene.robots())
  {
    Robot robot;
    robot.name = sceneRobot.name;
    robot.team = sceneRobot.team;
    robot.number = sceneRobot.playerNumber;
    const Vector3f x = sceneRobot.startPose.rotation * Vector3f::UnitX();
    robot.startPose = Pose2f(std::atan2(x.y(), x.x()), sceneRobot.startPose.translation.x() * 1000.f, sceneRobot.startPose.translation.y() * 1000.f);
    robot.teamColor = sceneRobot.teamColor;
    model.robots.push_back(robot);
  }
  std::stable_sort(model.robots.begin(), model.robots.end(), [](const Robot& a, const Robot& b) { return a.team != b.team ? a.team < b.team : a.number < b.number; });
  if(model.robots.empty())
    throw std::runtime_error("the scene has no robots (bodies robot<N> in the compound 'robots')");
  if(static_cast<int>(model.robots.size()) > 14)
    throw std::runtime_error("the scene has " + std::to_string(model.robots.size()) + " robots, more than 14");

  const FieldDimensions& f = model.field;
  model.goalPosts = {Vector2f(f.xPosOwnGoalPost, f.yPosLeftGoal), Vector2f(f.xPosOwnGoalPost, f.yPosRightGoal),
    Vector2f(f.xPosOpponentGoalPost, f.yPosLeftGoal), Vector2f(f.xPosOpponentGoalPost, f.yPosRightGoal)};
  return model;
}
