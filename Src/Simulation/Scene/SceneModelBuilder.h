/**
 * @file Simulation/Scene/SceneModelBuilder.h
 *
 * Collects the nodes of a scene while the loader walks it, then hands out the finished,
 * immutable SceneModel with its path index and the robot and ball queries filled in.
 */

#pragma once

#include "SceneModel.h"

class SceneModelBuilder
{
public:
  SceneSettings& settings() { return model.sceneSettings; }

  int addObject(const SceneObject& object) { return add(model.objectList, object); }
  int addJoint(const SceneJoint& joint) { return add(model.jointList, joint); }
  int addMass(const SceneMass& mass) { return add(model.massList, mass); }
  int addGeometry(const SceneGeometry& geometry) { return add(model.geometryList, geometry); }
  int addMaterial(const SceneMaterial& material) { return add(model.materialList, material); }
  int addAppearance(const SceneAppearance& appearance) { return add(model.appearanceList, appearance); }
  int addMesh(SceneMesh&& mesh);
  int addLight(const SceneLight& light) { return add(model.lightList, light); }
  int addSensor(const SceneSensor& sensor) { return add(model.sensorList, sensor); }
  void addWarning(const std::string& warning) { model.warningList.push_back(warning); }
  void setFiles(const std::vector<std::string>& files) { model.fileList = files; }

  SceneObject& object(int index) { return model.objectList[index]; }
  SceneJoint& joint(int index) { return model.jointList[index]; }
  SceneAppearance& appearance(int index) { return model.appearanceList[index]; }
  SceneGeometry& geometry(int index) { return model.geometryList[index]; }
  const SceneModel& current() const { return model; }

  /**
   * Registers a dotted path; the first element with a path keeps it.
   * @return Whether the path was new.
   */
  bool addPath(const std::string& path, ScenePathTarget target);

  /** Computes the body masses, the robots and the ball, and returns the model. */
  SceneModel finish();

private:
  template<typename T> static int add(std::vector<T>& list, const T& element)
  {
    list.push_back(element);
    return static_cast<int>(list.size()) - 1;
  }

  void computeBodyMass(SceneObject& body);
  void findRobots();
  void findBall();

  SceneModel model;
};
