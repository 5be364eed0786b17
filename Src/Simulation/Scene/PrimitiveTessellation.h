/**
 * @file Simulation/Scene/PrimitiveTessellation.h
 *
 * Triangle meshes of the primitive appearances, tessellated as SimRobot's renderer does:
 * spheres with 16 slices and 16 stacks, cylinders with 16 slices, capsules as a 16-slice
 * cylinder between two 8-stack hemispheres, boxes with one quad (two triangles) per side.
 * Shapes are in their own frame: a box has depth along x, width along y, height along z;
 * cylinders and capsules stand along z (a capsule's height includes its caps).
 */

#pragma once

#include "SceneNodes.h"
#include <cstddef>

namespace PrimitiveTessellation
{
  constexpr int slices = 16;
  constexpr int sphereStacks = 16;
  constexpr int hemisphereStacks = sphereStacks / 2;

  SceneMesh box(float depth, float width, float height);
  SceneMesh sphere(float radius);
  SceneMesh cylinder(float radius, float height);
  SceneMesh capsule(float radius, float height);

  /** The mesh of a primitive appearance (box, sphere, cylinder or capsule). */
  SceneMesh tessellate(const SceneAppearance& appearance);

  /** The number of triangles that tessellate() produces for a kind; 0 for groups and complex appearances. */
  std::size_t triangleCount(SceneAppearance::Kind kind);
}
