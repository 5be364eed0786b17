/**
 * @file Rendering/RenderScene.h
 *
 * What the renderer draws of a SceneModel, prepared on the CPU once: the triangle meshes (complex
 * appearances' meshes, one per definition; primitives tessellated as SimRobot does, one per shape
 * and size), the textures, and the drawn items. Every item belongs to an owner that moves as a
 * whole: nothing (static: the field and the goals), a robot, or the ball; its pose is kept relative
 * to its owner, so all robots share the meshes and differ only in their poses and surfaces (the
 * jersey). Items with the same mesh, surface and texture form a batch, drawn instanced.
 */

#pragma once

#include "Simulation/Scene/SceneModel.h"
#include <string>
#include <vector>

struct RenderScene
{
  /**
   * Triangles as an interleaved vertex list: position (3), normal (3), texture coordinates (2).
   * Not indexed: llvmpipe draws such lists with less work per frame (measured, Docs/Rendering.md).
   */
  struct Mesh
  {
    std::vector<float> vertices;
    bool hasTexCoords = false; /**< Otherwise the texture coordinates are the position's x and y. */
    std::size_t triangles() const { return vertices.size() / 24; }
  };

  struct Item
  {
    int mesh = -1;
    int surface = -1; /**< Index into surfaces. */
    int owner = -1; /**< -1 static, 0 .. robots.size() - 1 a robot, robots.size() the ball. */
    Pose3f local; /**< Relative to the owner's frame (the world for static items), m. */
  };

  struct Surface
  {
    SceneSurface surface;
    int texture = -1; /**< Index into textures, -1 none. */
  };

  /** Items of the same mesh and surface. */
  struct Batch
  {
    int mesh = -1;
    int surface = -1;
    std::vector<int> items;
  };

  struct Robot
  {
    std::string name; /**< The scene body, e.g. "robot21". */
    int team = 0; /**< 0 or 1, as SceneRobot. */
    int playerNumber = 0;
    int object = -1;
    float height = 0.f; /**< Of its frame above the ground at load time, m. */
    int cameraSensor = -1; /**< Its first Camera, -1 if none. */
    Pose3f cameraLocal; /**< That camera relative to the robot's frame. */
    float cameraAngleX = 0.f; /**< Its opening angles, rad. */
    float cameraAngleY = 0.f;
  };

  std::vector<Mesh> meshes;
  std::vector<std::string> textures; /**< Image files. */
  std::vector<Surface> surfaces;
  std::vector<Item> items;
  std::vector<Batch> batches;
  std::vector<Robot> robots; /**< In the scene's order (SceneModel::robots()). */
  float ballHeight = 0.f; /**< Of the ball's frame at load time, m. */
  std::vector<SceneLight> lights;
  SceneColor background;

  /** Prepares a scene. */
  static RenderScene build(const SceneModel& model);

  /** The robot with this scene name, -1 if none. */
  int findRobot(const std::string& name) const;

  /** The robot with this name, else the one of this team with this player number (scenes name the second team differently), -1 if none. */
  int findRobot(const std::string& name, int team, int playerNumber) const;

  std::size_t triangleCount() const; /**< Over all items. */
};
