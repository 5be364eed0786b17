/**
 * @file Simulation/Scene/SceneNodes.h
 *
 * The plain data of a loaded scene: objects (the Scene, compounds, bodies), joints, masses,
 * collision geometries, materials, appearances with their meshes, lights and sensors. Poses
 * are in metres and radians; "pose" is the world pose at load time (hinge deflections `init`
 * applied), "localPose" the pose relative to the owning element's frame.
 */

#pragma once

#include "SceneUnits.h"
#include "Tools/Math/Eigen.h"
#include "Tools/Math/Pose3f.h"
#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

/** Where an element was written. */
struct SceneLocation
{
  std::string file;
  int line = 0;
};

/** The attributes of the <Scene> element. */
struct SceneSettings
{
  std::string name;
  std::string controller;
  SceneColor backgroundColor{0.f, 0.f, 0.f, 1.f};
  float stepLength = 0.01f; /**< s */
  float gravity = -9.80665f; /**< m/s^2, along z */
  bool bodyCollisions = true;
};

/** A Scene, Compound or Body. */
struct SceneObject
{
  enum Kind
  {
    scene,
    compound,
    body,
  };
  Kind kind = compound;
  std::string name;
  std::string path; /**< Dotted, e.g. "RoboCup.robots.robot1"; empty for unnamed objects. */
  int parent = -1; /**< The enclosing object (for a body behind a joint: the joint's parent object). */
  int joint = -1; /**< The joint that connects this body to its parent, -1 if none. */
  Pose3f localPose; /**< Relative to the parent object (or the joint frame). */
  Pose3f pose;
  bool collideWithParent = false;
  float mass = 0.f; /**< kg, sum of the masses */
  Vector3f centerOfMass = Vector3f::Zero(); /**< In the body frame. */
  Matrix3f inertia = Matrix3f::Zero(); /**< About the centre of mass, in the body frame, kg*m^2. */
  std::vector<int> objects; /**< Child compounds and bodies directly inside (not behind joints). */
  std::vector<int> joints;
  std::vector<int> masses;
  std::vector<int> geometries;
  std::vector<int> appearances;
  std::vector<int> sensors;
  std::vector<std::pair<std::string, std::string>> variables; /**< The Sets of this element's scope. */
  SceneLocation location;
};

/** The motor of a joint. */
struct SceneMotor
{
  enum Kind
  {
    none,
    servo,
    velocity,
    pt2,
  };
  Kind kind = none;
  float maxVelocity = 0.f; /**< rad/s for hinges, m/s for sliders */
  float maxForce = 0.f; /**< N (N*m for hinges) */
  float p = 0.f;
  float i = 0.f;
  float d = 0.f;
  float t = 0.f; /**< PT2: time constant T */
  float damping = 0.f; /**< PT2: D */
  float gain = 0.f; /**< PT2: K */
  float pt2MaxVelocity = 0.f; /**< PT2: V */
  float pt2MaxForce = 0.f; /**< PT2: F */
};

/** A Hinge or Slider. */
struct SceneJoint
{
  enum Kind
  {
    hinge,
    slider,
  };
  Kind kind = hinge;
  std::string name;
  std::string path;
  int parent = -1; /**< The object the joint is in. */
  int body = -1; /**< The body it moves. */
  Pose3f localPose; /**< Anchor frame relative to the parent object. */
  Pose3f pose; /**< Anchor frame in the world, before the deflection. */
  Vector3f axis = Vector3f::UnitX(); /**< Normalised, in the anchor frame. */
  bool hasDeflection = false;
  float min = 0.f; /**< rad (hinge) or m (slider) */
  float max = 0.f;
  float init = 0.f;
  bool isActive = false;
  SceneMotor motor;
  SceneLocation location;
};

/** A mass element of a body. */
struct SceneMass
{
  enum Kind
  {
    group,
    box,
    sphere,
    cylinder,
    capsule,
    inertiaMatrix,
  };
  Kind kind = group;
  std::string name;
  int body = -1;
  Pose3f localPose; /**< Relative to the body. */
  float value = 0.f; /**< kg */
  float width = 0.f, height = 0.f, depth = 0.f, radius = 0.f; /**< m */
  Vector3f centerOfMass = Vector3f::Zero(); /**< InertiaMatrixMass: relative to its frame. */
  Matrix3f inertia = Matrix3f::Zero(); /**< About its centre of mass, in its frame. */
  SceneLocation location;
};

/** A material with its friction coefficients against other materials (by name). */
struct SceneMaterial
{
  std::string name;
  std::vector<std::pair<std::string, float>> friction;
  std::vector<std::pair<std::string, float>> rollingFriction;
  SceneLocation location;
};

/** A collision geometry. */
struct SceneGeometry
{
  enum Kind
  {
    group,
    box,
    sphere,
    cylinder,
    capsule,
  };
  Kind kind = group;
  std::string name;
  std::string path;
  int object = -1; /**< The body (or static compound) it belongs to. */
  int parent = -1; /**< The enclosing geometry, -1 if none. */
  Pose3f localPose; /**< Relative to the object. */
  Pose3f pose;
  float width = 0.f, height = 0.f, depth = 0.f, radius = 0.f; /**< m: depth along x, width along y, height along z */
  bool hasColor = false;
  SceneColor color;
  int material = -1;
  SceneLocation location;
};

/** The look of an appearance. */
struct SceneSurface
{
  SceneColor diffuseColor{0.8f, 0.8f, 0.8f, 1.f};
  SceneColor ambientColor{0.8f, 0.8f, 0.8f, 1.f};
  SceneColor specularColor{0.f, 0.f, 0.f, 1.f};
  SceneColor emissionColor{0.f, 0.f, 0.f, 1.f};
  float shininess = 0.f;
  std::string diffuseTexture; /**< Resolved relative to the file that names it; empty: none. */
};

/** A triangle mesh, shared by all instances of one definition. */
struct SceneMesh
{
  struct Triangle
  {
    std::array<int, 3> vertices;
    std::array<int, 3> normals;
  };
  std::vector<Vector3f> vertices; /**< m */
  std::vector<Vector3f> normals; /**< Normalised; given, or averaged face normals per vertex. */
  std::vector<Vector2f> texCoords; /**< One per vertex, or none. */
  std::vector<Triangle> triangles; /**< Counter-clockwise; quads are split into (1 2 3), (3 4 1). */
  bool smoothNormals = false; /**< Whether normals were computed (one per vertex). */
  std::string importedFrom; /**< The mesh file of a <MeshAppearance>; empty for inline data. */
};

/** A rendering element. */
struct SceneAppearance
{
  enum Kind
  {
    group,
    box,
    sphere,
    cylinder,
    capsule,
    complex,
  };
  Kind kind = group;
  std::string name;
  std::string path;
  int object = -1;
  int parent = -1; /**< The enclosing appearance, -1 if none. */
  std::vector<int> children;
  Pose3f localPose; /**< Relative to the object. */
  Pose3f pose;
  float width = 0.f, height = 0.f, depth = 0.f, radius = 0.f;
  bool hasSurface = false;
  SceneSurface surface;
  int mesh = -1; /**< Index into SceneModel::meshes(). */
  SceneLocation location;
};

/** A light of the scene. */
struct SceneLight
{
  enum Kind
  {
    point,
    directional,
    spot,
  };
  Kind kind = point;
  Vector3f position = Vector3f::Zero(); /**< Point and spot lights, m. */
  Vector3f direction = Vector3f::UnitZ(); /**< Directional lights: towards the light; spot lights: the cone axis. */
  SceneColor diffuseColor{1.f, 1.f, 1.f, 1.f};
  SceneColor ambientColor{0.f, 0.f, 0.f, 1.f};
  SceneColor specularColor{1.f, 1.f, 1.f, 1.f};
  float constantAttenuation = 1.f;
  float linearAttenuation = 0.f;
  float quadraticAttenuation = 0.f;
  float cutoff = 0.f; /**< Spot lights, rad. */
  SceneLocation location;
};

/** A camera or another sensor. */
struct SceneSensor
{
  enum Kind
  {
    camera,
    objectSegmentedImage,
    depthImage,
    singleDistance,
    approxDistance,
    collision,
    gyroscope,
    accelerometer,
  };
  Kind kind = camera;
  std::string name;
  std::string path;
  int object = -1;
  Pose3f localPose;
  Pose3f pose; /**< Cameras look along +x with +z up. */
  int imageWidth = 0;
  int imageHeight = 0;
  float angleX = 0.f; /**< Horizontal opening angle, rad. */
  float angleY = 0.f; /**< Vertical opening angle, rad. */
  float min = 0.f; /**< Distance sensors, m. */
  float max = 0.f;
  SceneLocation location;
};

/** A robot of a team, as the simulator needs it. */
struct SceneRobot
{
  int object = -1;
  std::string name; /**< e.g. "robot21" */
  int number = 0; /**< From the name. */
  int team = 0; /**< 0 first team, 1 second team. */
  int playerNumber = 0; /**< 1-based within its team. */
  Pose3f startPose;
  std::string teamColor; /**< The value of TeamColor (or NaoColor) in the robot's scope; empty if unset. */
};

/** The ball, as the simulator needs it. */
struct SceneBall
{
  int object = -1;
  float radius = 0.f; /**< m, of its first sphere geometry */
  float mass = 0.f; /**< kg */
  float friction = 1.f; /**< Against the field carpet material. */
  float rollingFriction = 0.f;
  Pose3f startPose;
};

/** What a dotted path names. */
struct ScenePathTarget
{
  enum Kind
  {
    object,
    joint,
    geometry,
    appearance,
    sensor,
  };
  Kind kind = object;
  int index = -1;
};
