/**
 * @file Simulation/Scene/SceneModel.h
 *
 * The immutable scene graph of a loaded SimRobot scene. Built once by SceneModelBuilder (see
 * SceneLoader), then only read: later stages (simulator, renderer) never re-parse the files.
 */

#pragma once

#include "SceneNodes.h"
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

class SceneModel
{
public:
  const SceneSettings& settings() const { return sceneSettings; }
  const std::vector<SceneObject>& objects() const { return objectList; } /**< objects()[0] is the Scene. */
  const std::vector<SceneJoint>& joints() const { return jointList; }
  const std::vector<SceneMass>& masses() const { return massList; }
  const std::vector<SceneGeometry>& geometries() const { return geometryList; }
  const std::vector<SceneMaterial>& materials() const { return materialList; }
  const std::vector<SceneAppearance>& appearances() const { return appearanceList; }
  const std::vector<SceneMesh>& meshes() const { return meshList; } /**< One per definition, shared by appearances. */
  const std::vector<SceneLight>& lights() const { return lightList; }
  const std::vector<SceneSensor>& sensors() const { return sensorList; }
  const std::vector<std::string>& warnings() const { return warningList; } /**< "file:line: message" */
  const std::vector<std::string>& files() const { return fileList; } /**< Every file read, the main file first. */

  /** What a dotted path such as "RoboCup.robots.robot1" names, nothing if it names nothing. */
  std::optional<ScenePathTarget> find(const std::string& path) const;

  /** The object at a dotted path, -1 if there is none. */
  int findObject(const std::string& path) const;

  /** The bodies named robot<N> directly in the compound "robots" of the Scene, by number. */
  const std::vector<SceneRobot>& robots() const { return robotList; }

  /** The first body of the compound "balls" of the Scene (nothing if there is none). */
  const std::optional<SceneBall>& ball() const { return sceneBall; }

  /**
   * Contact friction between two materials (indices, -1 for none): the mean of the entries of
   * both directions that exist, 1 if either has no material or neither names the other.
   */
  float friction(int materialA, int materialB) const;

  /** Rolling friction as friction(), 0 if neither names the other. */
  float rollingFriction(int materialA, int materialB) const;

  /** The material with this name, -1 if there is none. */
  int findMaterial(const std::string& name) const;

  /** The triangles of one appearance: its mesh's, or those of its tessellated primitive (see PrimitiveTessellation). */
  std::size_t appearanceTriangles(const SceneAppearance& appearance) const;

  /** The number of triangles over all appearance instances, primitives tessellated. */
  std::size_t triangleCount() const;

  /** The number of triangles (primitives tessellated) of the appearances in the subtree of an object (bodies behind joints included). */
  std::size_t triangleCount(int object) const;

  /** The sum of the masses of the bodies in the subtree of an object, kg. */
  float subtreeMass(int object) const;

  /** The number of bodies in the subtree of an object, the object included if it is a body. */
  int bodyCount(int object) const;

  /** The number of joints in the subtree of an object. */
  int jointCount(int object) const;

  /** The value of a variable as seen from an object's scope (own Sets, then the enclosing objects'). */
  std::optional<std::string> variable(int object, const std::string& name) const;

private:
  /** A per-pair coefficient: the mean of both materials' entries for each other, one of them, or fallback. */
  float pairValue(int materialA, int materialB, std::vector<std::pair<std::string, float>> SceneMaterial::*entries, float fallback) const;

  friend class SceneModelBuilder;

  SceneSettings sceneSettings;
  std::vector<SceneObject> objectList;
  std::vector<SceneJoint> jointList;
  std::vector<SceneMass> massList;
  std::vector<SceneGeometry> geometryList;
  std::vector<SceneMaterial> materialList;
  std::vector<SceneAppearance> appearanceList;
  std::vector<SceneMesh> meshList;
  std::vector<SceneLight> lightList;
  std::vector<SceneSensor> sensorList;
  std::vector<std::string> warningList;
  std::vector<std::string> fileList;
  std::unordered_map<std::string, ScenePathTarget> paths;
  std::vector<SceneRobot> robotList;
  std::optional<SceneBall> sceneBall;
};
