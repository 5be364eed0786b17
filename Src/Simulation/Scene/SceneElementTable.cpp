/**
 * @file Simulation/Scene/SceneElementTable.cpp
 */

#include "SceneElementTable.h"
#include <algorithm>
#include <cstring>

namespace
{
  using C = SceneElementClass;

  const std::vector<SceneElementType>& table()
  {
    const std::vector<const char*> odeSceneAttributes = {"ERP", "CFM", "contactSoftERP", "contactSoftCFM", "slip1", "slip2", "quickSolver", "quickSolverIterations"};
    const std::vector<C> objectChildren = {C::set, C::translation, C::rotation, C::compound, C::body, C::joint, C::appearance, C::geometry, C::sensor};
    const std::vector<C> bodyChildren = {C::set, C::translation, C::rotation, C::joint, C::mass, C::geometry, C::appearance, C::sensor};
    const std::vector<C> massChildren = {C::set, C::translation, C::rotation, C::mass};
    const std::vector<C> geometryChildren = {C::set, C::translation, C::rotation, C::geometry, C::material};
    const std::vector<C> appearanceChildren = {C::set, C::translation, C::rotation, C::appearance, C::surface};
    const std::vector<C> complexChildren = {C::set, C::translation, C::rotation, C::appearance, C::surface, C::vertices, C::normals, C::texCoords, C::triangles, C::quads};
    const std::vector<C> poseChildren = {C::set, C::translation, C::rotation};
    const std::vector<C> setOnly = {C::set};
    const std::vector<const char*> pointLight = {"ref", "x", "y", "z", "diffuseColor", "ambientColor", "specularColor", "constantAttenuation", "linearAttenuation", "quadraticAttenuation"};
    std::vector<const char*> spotLight = pointLight;
    spotLight.insert(spotLight.end(), {"dirX", "dirY", "dirZ", "cutoff"});
    const std::vector<const char*> imageSensor = {"name", "ref", "imageWidth", "imageHeight", "angleX", "angleY"};
    std::vector<const char*> depthSensor = imageSensor;
    depthSensor.insert(depthSensor.end(), {"min", "max", "projection"});

    static const std::vector<SceneElementType> types = {
      {"Simulation", C::simulation, {}, {}, {}, {}},
      {"Include", C::include, {"href"}, {"href"}, {}, {}},
      {"Scene", C::scene, {"name", "ref", "controller", "color", "stepLength", "gravity", "bodyCollisions"}, {}, odeSceneAttributes, {C::set, C::light, C::compound, C::body, C::joint, C::appearance, C::geometry, C::sensor}},
      {"Set", C::set, {"name", "value"}, {"name", "value"}, {}, {}},
      {"Light", C::light, pointLight, {}, {}, setOnly},
      {"PointLight", C::light, pointLight, {}, {}, setOnly},
      {"DirLight", C::light, {"ref", "x", "y", "z", "diffuseColor", "ambientColor", "specularColor"}, {}, {}, setOnly},
      {"SpotLight", C::light, spotLight, {}, {}, setOnly},
      {"Compound", C::compound, {"name", "ref"}, {}, {}, objectChildren},
      {"Body", C::body, {"name", "ref", "collideWithParent"}, {}, {}, bodyChildren},
      {"Hinge", C::joint, {"name", "ref"}, {}, {}, {C::set, C::translation, C::rotation, C::axis, C::body}},
      {"Slider", C::joint, {"name", "ref"}, {}, {}, {C::set, C::translation, C::rotation, C::axis, C::body}},
      {"Translation", C::translation, {"ref", "x", "y", "z"}, {}, {}, setOnly},
      {"Rotation", C::rotation, {"ref", "x", "y", "z"}, {}, {}, setOnly},
      {"Axis", C::axis, {"ref", "x", "y", "z"}, {}, {"cfm", "erp"}, {C::set, C::deflection, C::motor}},
      {"Deflection", C::deflection, {"ref", "min", "max", "init", "isActive"}, {"min", "max"}, {"stopCFM", "stopERP"}, setOnly},
      {"ServoMotor", C::motor, {"ref", "maxVelocity", "maxForce", "p", "i", "d"}, {"maxVelocity", "maxForce", "p"}, {"delay"}, setOnly},
      {"VelocityMotor", C::motor, {"ref", "maxVelocity", "maxForce"}, {"maxVelocity", "maxForce"}, {}, setOnly},
      {"PT2Motor", C::motor, {"ref", "T", "D", "K", "V", "F"}, {"T", "D", "K", "V", "F"}, {}, setOnly},
      {"Mass", C::mass, {"name", "ref"}, {}, {}, massChildren},
      {"BoxMass", C::mass, {"name", "ref", "value", "width", "height", "depth"}, {"value", "width", "height", "depth"}, {}, massChildren},
      {"SphereMass", C::mass, {"name", "ref", "value", "radius"}, {"value", "radius"}, {}, massChildren},
      {"CylinderMass", C::mass, {"name", "ref", "value", "radius", "height"}, {"value", "radius", "height"}, {}, massChildren},
      {"CapsuleMass", C::mass, {"name", "ref", "value", "radius", "height"}, {"value", "radius", "height"}, {}, massChildren},
      {"InertiaMatrixMass", C::mass, {"name", "ref", "value", "x", "y", "z", "ixx", "ixy", "ixz", "iyy", "iyz", "izz"}, {"value", "ixx", "iyy", "izz"}, {}, massChildren},
      {"Geometry", C::geometry, {"name", "ref", "color"}, {}, {}, geometryChildren},
      {"BoxGeometry", C::geometry, {"name", "ref", "color", "width", "height", "depth"}, {"width", "height", "depth"}, {}, geometryChildren},
      {"SphereGeometry", C::geometry, {"name", "ref", "color", "radius"}, {"radius"}, {}, geometryChildren},
      {"CylinderGeometry", C::geometry, {"name", "ref", "color", "radius", "height"}, {"radius", "height"}, {}, geometryChildren},
      {"CapsuleGeometry", C::geometry, {"name", "ref", "color", "radius", "height"}, {"radius", "height"}, {}, geometryChildren},
      {"Material", C::material, {"name", "ref"}, {}, {}, {C::set, C::friction}},
      {"Friction", C::friction, {"ref", "material", "value"}, {"material", "value"}, {}, setOnly},
      {"RollingFriction", C::friction, {"ref", "material", "value"}, {"material", "value"}, {}, setOnly},
      {"Appearance", C::appearance, {"name", "ref"}, {}, {}, appearanceChildren},
      {"BoxAppearance", C::appearance, {"name", "ref", "width", "height", "depth"}, {"width", "height", "depth"}, {}, appearanceChildren},
      {"SphereAppearance", C::appearance, {"name", "ref", "radius"}, {"radius"}, {}, appearanceChildren},
      {"CylinderAppearance", C::appearance, {"name", "ref", "radius", "height"}, {"radius", "height"}, {}, appearanceChildren},
      {"CapsuleAppearance", C::appearance, {"name", "ref", "radius", "height"}, {"radius", "height"}, {}, appearanceChildren},
      {"ComplexAppearance", C::appearance, {"name", "ref"}, {}, {}, complexChildren},
      // Extension of mcsda: an appearance whose mesh is an external file (see Docs/Scenes.md).
      {"MeshAppearance", C::appearance, {"name", "ref", "href", "unit"}, {"href"}, {}, appearanceChildren},
      {"Surface", C::surface, {"name", "ref", "diffuseColor", "ambientColor", "specularColor", "emissionColor", "shininess", "diffuseTexture"}, {"diffuseColor"}, {}, setOnly},
      {"Vertices", C::vertices, {"name", "ref", "unit"}, {}, {}, setOnly, true},
      {"Normals", C::normals, {"name", "ref"}, {}, {}, setOnly, true},
      {"TexCoords", C::texCoords, {"name", "ref"}, {}, {}, setOnly, true},
      {"Triangles", C::triangles, {"name", "ref"}, {}, {}, setOnly, true},
      {"Quads", C::quads, {"name", "ref"}, {}, {}, setOnly, true},
      {"Camera", C::sensor, imageSensor, {"imageWidth", "imageHeight", "angleX", "angleY"}, {}, poseChildren},
      {"ObjectSegmentedImageSensor", C::sensor, imageSensor, {"imageWidth", "imageHeight", "angleX", "angleY"}, {}, poseChildren},
      {"DepthImageSensor", C::sensor, depthSensor, {"imageWidth", "angleX", "angleY"}, {}, poseChildren},
      {"SingleDistanceSensor", C::sensor, {"name", "ref", "min", "max"}, {}, {}, poseChildren},
      {"ApproxDistanceSensor", C::sensor, {"name", "ref", "min", "max", "angleX", "angleY"}, {}, {}, poseChildren},
      {"CollisionSensor", C::sensor, {"name", "ref"}, {}, {}, {C::set, C::translation, C::rotation, C::geometry}},
      {"Gyroscope", C::sensor, {"name", "ref"}, {}, {}, poseChildren},
      {"Accelerometer", C::sensor, {"name", "ref"}, {}, {}, poseChildren},
    };
    return types;
  }

  bool contains(const std::vector<const char*>& names, std::string_view name)
  {
    return std::any_of(names.begin(), names.end(), [name](const char* entry) { return name == entry; });
  }
}

const SceneElementType* SceneElementTable::find(std::string_view name)
{
  for(const SceneElementType& type : table())
    if(name == type.name)
      return &type;
  return nullptr;
}

bool SceneElementTable::isRepeatable(SceneElementClass elementClass)
{
  switch(elementClass)
  {
    case C::translation:
    case C::rotation:
    case C::surface:
    case C::vertices:
    case C::normals:
    case C::texCoords:
    case C::material:
    case C::axis:
    case C::deflection:
    case C::motor:
      return false;
    default:
      return true;
  }
}

bool SceneElementTable::hasAttribute(const SceneElementType& type, std::string_view attribute)
{
  return contains(type.attributes, attribute);
}

bool SceneElementTable::isEngineOnly(const SceneElementType& type, std::string_view attribute)
{
  return contains(type.engineOnly, attribute);
}

bool SceneElementTable::allowsChild(const SceneElementType& parent, const SceneElementType& child)
{
  return std::find(parent.children.begin(), parent.children.end(), child.elementClass) != parent.children.end();
}
