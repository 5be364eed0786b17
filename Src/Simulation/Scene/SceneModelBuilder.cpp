/**
 * @file Simulation/Scene/SceneModelBuilder.cpp
 */

#include "SceneModelBuilder.h"
#include <algorithm>
#include <cctype>

int SceneModelBuilder::addMesh(SceneMesh&& mesh)
{
  model.meshList.push_back(std::move(mesh));
  return static_cast<int>(model.meshList.size()) - 1;
}

bool SceneModelBuilder::addPath(const std::string& path, ScenePathTarget target)
{
  return model.paths.emplace(path, target).second;
}

SceneModel SceneModelBuilder::finish()
{
  for(SceneObject& object : model.objectList)
    if(object.kind == SceneObject::body)
      computeBodyMass(object);
  findRobots();
  findBall();
  return std::move(model);
}

void SceneModelBuilder::computeBodyMass(SceneObject& body)
{
  // Total mass and centre of mass first, then every inertia moved to that centre (parallel axes).
  float total = 0.f;
  Vector3f weighted = Vector3f::Zero();
  for(const int index : body.masses)
  {
    const SceneMass& mass = model.massList[index];
    total += mass.value;
    weighted += mass.value * (mass.localPose * mass.centerOfMass);
  }
  body.mass = total;
  body.centerOfMass = total > 0.f ? Vector3f(weighted / total) : Vector3f::Zero();
  Matrix3f inertia = Matrix3f::Zero();
  for(const int index : body.masses)
  {
    const SceneMass& mass = model.massList[index];
    const Matrix3f& rotation = mass.localPose.rotation;
    const Vector3f offset = mass.localPose * mass.centerOfMass - body.centerOfMass;
    inertia += rotation * mass.inertia * rotation.transpose();
    inertia += mass.value * (offset.squaredNorm() * Matrix3f::Identity() - offset * offset.transpose());
  }
  body.inertia = inertia;
}

void SceneModelBuilder::findRobots()
{
  const int robots = model.findObject(model.sceneSettings.name + ".robots");
  if(robots < 0)
    return;
  for(const int index : model.objectList[robots].objects)
  {
    const SceneObject& object = model.objectList[index];
    if(object.kind != SceneObject::body || object.name.size() <= 5 || object.name.size() > 11 || object.name.compare(0, 5, "robot") != 0 || !std::all_of(object.name.begin() + 5, object.name.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
      continue;
    SceneRobot robot;
    robot.object = index;
    robot.name = object.name;
    robot.number = std::stoi(object.name.substr(5));
    robot.startPose = object.pose;
    std::optional<std::string> color = model.variable(index, "TeamColor");
    if(!color)
      color = model.variable(index, "NaoColor");
    robot.teamColor = color ? *color : std::string();
    model.robotList.push_back(robot);
  }
  // B-Human since 2022 numbers the second team from 21, the 2021 release from 7.
  const bool offsetBy20 = std::any_of(model.robotList.begin(), model.robotList.end(), [](const SceneRobot& robot) { return robot.number > 20; });
  const int offset = offsetBy20 ? 20 : 6;
  for(SceneRobot& robot : model.robotList)
  {
    robot.team = robot.number > offset ? 1 : 0;
    robot.playerNumber = robot.number - robot.team * offset;
  }
  std::stable_sort(model.robotList.begin(), model.robotList.end(), [](const SceneRobot& a, const SceneRobot& b) { return a.number < b.number; });
}

void SceneModelBuilder::findBall()
{
  const int balls = model.findObject(model.sceneSettings.name + ".balls");
  if(balls < 0)
    return;
  for(const int index : model.objectList[balls].objects)
  {
    const SceneObject& object = model.objectList[index];
    if(object.kind != SceneObject::body)
      continue;
    SceneBall ball;
    ball.object = index;
    ball.mass = object.mass;
    ball.startPose = object.pose;
    const int carpet = model.findMaterial("fieldCarpet");
    for(const int geometryIndex : object.geometries)
    {
      const SceneGeometry& geometry = model.geometryList[geometryIndex];
      if(geometry.kind != SceneGeometry::sphere)
        continue;
      ball.radius = geometry.radius;
      if(geometry.material >= 0 && carpet < 0)
      {
        // The carpet material is not in the scene: use the ball's own entries for it.
        const SceneMaterial& material = model.materialList[geometry.material];
        for(const auto& [name, value] : material.friction)
          if(name == "fieldCarpet")
            ball.friction = value;
        for(const auto& [name, value] : material.rollingFriction)
          if(name == "fieldCarpet")
            ball.rollingFriction = value;
      }
      else
      {
        ball.friction = model.friction(geometry.material, carpet);
        ball.rollingFriction = model.rollingFriction(geometry.material, carpet);
      }
      break;
    }
    model.sceneBall = ball;
    return;
  }
}
