/**
 * @file Rendering/RenderScene.cpp
 */

#include "RenderScene.h"
#include "Simulation/Scene/PrimitiveTessellation.h"
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <tuple>

namespace
{
  /** The owner's frame without its tilt: where it stands, turned about z. */
  Pose3f uprightFrame(const Pose3f& pose)
  {
    const float yaw = std::atan2(pose.rotation(1, 0), pose.rotation(0, 0));
    return Pose3f(RotationMatrix(AngleAxisf(yaw, Vector3f::UnitZ())), pose.translation);
  }

  RenderScene::Mesh convert(const SceneMesh& mesh)
  {
    RenderScene::Mesh converted;
    converted.hasTexCoords = mesh.texCoords.size() == mesh.vertices.size() && !mesh.texCoords.empty();
    converted.vertices.reserve(mesh.triangles.size() * 24);
    for(const SceneMesh::Triangle& triangle : mesh.triangles)
      for(int corner = 0; corner < 3; ++corner)
      {
        const Vector3f& p = mesh.vertices[triangle.vertices[corner]];
        const int normalIndex = triangle.normals[corner];
        const Vector3f n = normalIndex >= 0 && normalIndex < static_cast<int>(mesh.normals.size()) ? mesh.normals[normalIndex] : Vector3f::UnitZ();
        const Vector2f t = converted.hasTexCoords ? mesh.texCoords[triangle.vertices[corner]] : Vector2f(p.x(), p.y());
        converted.vertices.insert(converted.vertices.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z(), t.x(), t.y()});
      }
    return converted;
  }

  bool sameSurface(const SceneSurface& a, const SceneSurface& b)
  {
    return a.diffuseColor == b.diffuseColor && a.ambientColor == b.ambientColor && a.specularColor == b.specularColor && a.emissionColor == b.emissionColor &&
      a.shininess == b.shininess && a.diffuseTexture == b.diffuseTexture;
  }
}

RenderScene RenderScene::build(const SceneModel& model)
{
  RenderScene scene;
  scene.background = model.settings().backgroundColor;
  scene.lights = model.lights();

  // Owners: the robots, then the ball; the frames their items are kept relative to.
  std::vector<int> ownerOfObject(model.objects().size(), -1);
  std::vector<Pose3f> ownerFrames;
  for(const SceneRobot& robot : model.robots())
  {
    Robot entry;
    entry.name = robot.name;
    entry.team = robot.team;
    entry.playerNumber = robot.playerNumber;
    entry.object = robot.object;
    const Pose3f& pose = model.objects()[robot.object].pose;
    entry.height = pose.translation.z();
    ownerOfObject[robot.object] = static_cast<int>(scene.robots.size());
    ownerFrames.push_back(uprightFrame(pose));
    scene.robots.push_back(entry);
  }
  const int ballOwner = static_cast<int>(scene.robots.size());
  if(model.ball())
  {
    const Pose3f& pose = model.objects()[model.ball()->object].pose;
    scene.ballHeight = pose.translation.z();
    ownerOfObject[model.ball()->object] = ballOwner;
  }
  ownerFrames.push_back(model.ball() ? uprightFrame(model.objects()[model.ball()->object].pose) : Pose3f());
  const auto ownerOf = [&](int object) {
    for(int o = object; o >= 0; o = model.objects()[o].parent)
      if(ownerOfObject[o] >= 0)
        return ownerOfObject[o];
    return -1;
  };
  for(std::size_t r = 0; r < scene.robots.size(); ++r)
    for(std::size_t s = 0; s < model.sensors().size() && scene.robots[r].cameraSensor < 0; ++s)
    {
      const SceneSensor& sensor = model.sensors()[s];
      Robot& robot = scene.robots[r];
      if(sensor.kind == SceneSensor::camera && ownerOf(sensor.object) == static_cast<int>(r))
      {
        robot.cameraSensor = static_cast<int>(s);
        robot.cameraLocal = ownerFrames[r].inverse() * sensor.pose;
        robot.cameraAngleX = sensor.angleX;
        robot.cameraAngleY = sensor.angleY;
      }
    }

  // Meshes, once per complex mesh and per primitive shape and size.
  std::map<int, int> complexMeshes;
  std::map<std::tuple<int, float, float, float, float>, int> primitiveMeshes;
  for(const SceneAppearance& appearance : model.appearances())
  {
    if(appearance.kind == SceneAppearance::group || !appearance.hasSurface)
      continue;
    if(appearance.kind == SceneAppearance::complex && appearance.mesh < 0)
      continue;
    int mesh;
    if(appearance.kind == SceneAppearance::complex)
    {
      auto [entry, added] = complexMeshes.emplace(appearance.mesh, static_cast<int>(scene.meshes.size()));
      if(added)
        scene.meshes.push_back(convert(model.meshes()[appearance.mesh]));
      mesh = entry->second;
    }
    else
    {
      const auto key = std::make_tuple(static_cast<int>(appearance.kind), appearance.width, appearance.height, appearance.depth, appearance.radius);
      auto [entry, added] = primitiveMeshes.emplace(key, static_cast<int>(scene.meshes.size()));
      if(added)
        scene.meshes.push_back(convert(PrimitiveTessellation::tessellate(appearance)));
      mesh = entry->second;
    }
    if(scene.meshes[mesh].vertices.empty())
      continue;
    int surface = -1;
    for(std::size_t s = 0; s < scene.surfaces.size() && surface < 0; ++s)
      if(sameSurface(scene.surfaces[s].surface, appearance.surface))
        surface = static_cast<int>(s);
    if(surface < 0)
    {
      Surface entry;
      entry.surface = appearance.surface;
      if(!appearance.surface.diffuseTexture.empty())
      {
        for(std::size_t t = 0; t < scene.textures.size() && entry.texture < 0; ++t)
          if(scene.textures[t] == appearance.surface.diffuseTexture)
            entry.texture = static_cast<int>(t);
        if(entry.texture < 0)
        {
          entry.texture = static_cast<int>(scene.textures.size());
          scene.textures.push_back(appearance.surface.diffuseTexture);
        }
      }
      surface = static_cast<int>(scene.surfaces.size());
      scene.surfaces.push_back(entry);
    }
    Item item;
    item.mesh = mesh;
    item.surface = surface;
    item.owner = ownerOf(appearance.object);
    item.local = item.owner >= 0 ? ownerFrames[item.owner].inverse() * appearance.pose : appearance.pose;
    scene.items.push_back(item);
  }

  std::map<std::pair<int, int>, int> batchOf;
  for(std::size_t i = 0; i < scene.items.size(); ++i)
  {
    const Item& item = scene.items[i];
    auto [entry, added] = batchOf.emplace(std::make_pair(item.mesh, item.surface), static_cast<int>(scene.batches.size()));
    if(added)
      scene.batches.push_back({item.mesh, item.surface, {}});
    scene.batches[entry->second].items.push_back(static_cast<int>(i));
  }
  // Opaque batches first, translucent ones (blended over what is behind them) last.
  std::stable_sort(scene.batches.begin(), scene.batches.end(), [&](const Batch& a, const Batch& b) {
    return scene.surfaces[a.surface].surface.diffuseColor.a > scene.surfaces[b.surface].surface.diffuseColor.a;
  });
  return scene;
}

int RenderScene::findRobot(const std::string& name) const
{
  for(std::size_t i = 0; i < robots.size(); ++i)
    if(robots[i].name == name)
      return static_cast<int>(i);
  return -1;
}

int RenderScene::findRobot(const std::string& name, int team, int playerNumber) const
{
  const int byName = findRobot(name);
  if(byName >= 0)
    return byName;
  for(std::size_t i = 0; i < robots.size(); ++i)
    if(robots[i].team == team && robots[i].playerNumber == playerNumber)
      return static_cast<int>(i);
  return -1;
}

std::size_t RenderScene::triangleCount() const
{
  std::size_t count = 0;
  for(const Item& item : items)
    count += meshes[item.mesh].triangles();
  return count;
}
