/**
 * @file Simulation/Scene/SceneModel.cpp
 */

#include "SceneModel.h"
#include "PrimitiveTessellation.h"

namespace
{
  const float* entryFor(const std::vector<std::pair<std::string, float>>& entries, const std::string& name)
  {
    for(const auto& [material, value] : entries)
      if(material == name)
        return &value;
    return nullptr;
  }
}

std::optional<ScenePathTarget> SceneModel::find(const std::string& path) const
{
  const auto entry = paths.find(path);
  if(entry == paths.end())
    return std::nullopt;
  return entry->second;
}

int SceneModel::findObject(const std::string& path) const
{
  const std::optional<ScenePathTarget> target = find(path);
  return target && target->kind == ScenePathTarget::object ? target->index : -1;
}

float SceneModel::pairValue(int materialA, int materialB, std::vector<std::pair<std::string, float>> SceneMaterial::*entries, float fallback) const
{
  if(materialA < 0 || materialB < 0)
    return fallback;
  const SceneMaterial& a = materialList[materialA];
  const SceneMaterial& b = materialList[materialB];
  const float* ab = entryFor(a.*entries, b.name);
  const float* ba = entryFor(b.*entries, a.name);
  if(ab && ba)
    return (*ab + *ba) * 0.5f;
  return ab ? *ab : ba ? *ba
                       : fallback;
}

float SceneModel::friction(int materialA, int materialB) const
{
  return pairValue(materialA, materialB, &SceneMaterial::friction, 1.f);
}

float SceneModel::rollingFriction(int materialA, int materialB) const
{
  return pairValue(materialA, materialB, &SceneMaterial::rollingFriction, 0.f);
}

int SceneModel::findMaterial(const std::string& name) const
{
  for(std::size_t i = 0; i < materialList.size(); ++i)
    if(materialList[i].name == name)
      return static_cast<int>(i);
  return -1;
}

std::size_t SceneModel::appearanceTriangles(const SceneAppearance& appearance) const
{
  return appearance.mesh >= 0 ? meshList[appearance.mesh].triangles.size() : PrimitiveTessellation::triangleCount(appearance.kind);
}

std::size_t SceneModel::triangleCount() const
{
  std::size_t count = 0;
  for(const SceneAppearance& appearance : appearanceList)
    count += appearanceTriangles(appearance);
  return count;
}

std::size_t SceneModel::triangleCount(int object) const
{
  const SceneObject& o = objectList[object];
  std::size_t count = 0;
  std::vector<int> appearances = o.appearances;
  while(!appearances.empty())
  {
    const SceneAppearance& appearance = appearanceList[appearances.back()];
    appearances.pop_back();
    count += appearanceTriangles(appearance);
    appearances.insert(appearances.end(), appearance.children.begin(), appearance.children.end());
  }
  for(const int child : o.objects)
    count += triangleCount(child);
  for(const int joint : o.joints)
    count += triangleCount(jointList[joint].body);
  return count;
}

float SceneModel::subtreeMass(int object) const
{
  const SceneObject& o = objectList[object];
  float mass = o.mass;
  for(const int child : o.objects)
    mass += subtreeMass(child);
  for(const int joint : o.joints)
    mass += subtreeMass(jointList[joint].body);
  return mass;
}

int SceneModel::bodyCount(int object) const
{
  const SceneObject& o = objectList[object];
  int count = o.kind == SceneObject::body ? 1 : 0;
  for(const int child : o.objects)
    count += bodyCount(child);
  for(const int joint : o.joints)
    count += bodyCount(jointList[joint].body);
  return count;
}

int SceneModel::jointCount(int object) const
{
  const SceneObject& o = objectList[object];
  int count = static_cast<int>(o.joints.size());
  for(const int child : o.objects)
    count += jointCount(child);
  for(const int joint : o.joints)
    count += jointCount(jointList[joint].body);
  return count;
}

std::optional<std::string> SceneModel::variable(int object, const std::string& name) const
{
  for(int current = object; current >= 0; current = objectList[current].parent)
    for(const auto& [variableName, value] : objectList[current].variables)
      if(variableName == name)
        return value;
  return std::nullopt;
}
