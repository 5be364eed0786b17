/**
 * @file Simulation/Scene/PrimitiveTessellation.cpp
 */

#include "PrimitiveTessellation.h"
#include "Tools/Math/Constants.h"
#include <algorithm>
#include <cmath>

namespace
{
  void addTriangle(SceneMesh& mesh, int a, int b, int c)
  {
    mesh.triangles.push_back({{a, b, c}, {a, b, c}});
  }

  int addVertex(SceneMesh& mesh, const Vector3f& position, const Vector3f& normal)
  {
    mesh.vertices.push_back(position);
    mesh.normals.push_back(normal);
    return static_cast<int>(mesh.vertices.size()) - 1;
  }

  /**
   * Rings of latitude from polar angle `from` to `to` (0 = +z), each with slices + 1 vertices
   * (the seam is doubled), around a centre shifted by `zOffset`; triangles between rings, fans
   * at the poles.
   */
  void addSphereZone(SceneMesh& mesh, float radius, float zOffset, float from, float to, int stacks)
  {
    using namespace PrimitiveTessellation;
    const int first = static_cast<int>(mesh.vertices.size());
    for(int stack = 0; stack <= stacks; ++stack)
    {
      const float theta = from + (to - from) * static_cast<float>(stack) / static_cast<float>(stacks);
      for(int slice = 0; slice <= slices; ++slice)
      {
        const float phi = pi2 * static_cast<float>(slice) / static_cast<float>(slices);
        const Vector3f normal(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
        addVertex(mesh, radius * normal + Vector3f(0.f, 0.f, zOffset), normal);
      }
    }
    const int ring = slices + 1;
    for(int stack = 0; stack < stacks; ++stack)
    {
      const float upper = from + (to - from) * static_cast<float>(stack) / static_cast<float>(stacks);
      const float lower = from + (to - from) * static_cast<float>(stack + 1) / static_cast<float>(stacks);
      for(int slice = 0; slice < slices; ++slice)
      {
        const int a = first + stack * ring + slice;
        const int b = a + ring;
        if(std::abs(upper) > 1e-6f) // Not the north pole: the upper triangle exists.
          addTriangle(mesh, a, b, a + 1);
        if(std::abs(lower - pi) > 1e-6f) // Not the south pole.
          addTriangle(mesh, a + 1, b, b + 1);
      }
    }
  }

  /** The side of a cylinder from z0 to z1 with outward normals. */
  void addCylinderSide(SceneMesh& mesh, float radius, float z0, float z1)
  {
    using namespace PrimitiveTessellation;
    const int first = static_cast<int>(mesh.vertices.size());
    for(int slice = 0; slice <= slices; ++slice)
    {
      const float phi = pi2 * static_cast<float>(slice) / static_cast<float>(slices);
      const Vector3f normal(std::cos(phi), std::sin(phi), 0.f);
      addVertex(mesh, Vector3f(radius * normal.x(), radius * normal.y(), z1), normal);
      addVertex(mesh, Vector3f(radius * normal.x(), radius * normal.y(), z0), normal);
    }
    for(int slice = 0; slice < slices; ++slice)
    {
      const int top = first + 2 * slice;
      addTriangle(mesh, top, top + 1, top + 2);
      addTriangle(mesh, top + 2, top + 1, top + 3);
    }
  }

  /** A flat disc at height z facing up (+z) or down. */
  void addCap(SceneMesh& mesh, float radius, float z, bool up)
  {
    using namespace PrimitiveTessellation;
    const Vector3f normal(0.f, 0.f, up ? 1.f : -1.f);
    const int centre = addVertex(mesh, Vector3f(0.f, 0.f, z), normal);
    for(int slice = 0; slice <= slices; ++slice)
    {
      const float phi = pi2 * static_cast<float>(slice) / static_cast<float>(slices);
      addVertex(mesh, Vector3f(radius * std::cos(phi), radius * std::sin(phi), z), normal);
    }
    for(int slice = 0; slice < slices; ++slice)
      if(up)
        addTriangle(mesh, centre, centre + 1 + slice, centre + 2 + slice);
      else
        addTriangle(mesh, centre, centre + 2 + slice, centre + 1 + slice);
  }
}

SceneMesh PrimitiveTessellation::box(float depth, float width, float height)
{
  SceneMesh mesh;
  const Vector3f half(depth / 2.f, width / 2.f, height / 2.f);
  for(int axis = 0; axis < 3; ++axis)
    for(const float sign : {1.f, -1.f})
    {
      Vector3f normal = Vector3f::Zero();
      normal[axis] = sign;
      // Two axes spanning the side, ordered so that (u x v) points along the normal.
      Vector3f u = Vector3f::Zero(), v = Vector3f::Zero();
      u[(axis + 1) % 3] = 1.f;
      v[(axis + 2) % 3] = sign;
      const Vector3f centre = normal.cwiseProduct(half);
      const Vector3f du = u.cwiseProduct(half), dv = v.cwiseProduct(half);
      const int a = addVertex(mesh, centre - du - dv, normal);
      addVertex(mesh, centre + du - dv, normal);
      addVertex(mesh, centre + du + dv, normal);
      addVertex(mesh, centre - du + dv, normal);
      addTriangle(mesh, a, a + 1, a + 2);
      addTriangle(mesh, a + 2, a + 3, a);
    }
  return mesh;
}

SceneMesh PrimitiveTessellation::sphere(float radius)
{
  SceneMesh mesh;
  addSphereZone(mesh, radius, 0.f, 0.f, pi, sphereStacks);
  return mesh;
}

SceneMesh PrimitiveTessellation::cylinder(float radius, float height)
{
  SceneMesh mesh;
  addCylinderSide(mesh, radius, -height / 2.f, height / 2.f);
  addCap(mesh, radius, height / 2.f, true);
  addCap(mesh, radius, -height / 2.f, false);
  return mesh;
}

SceneMesh PrimitiveTessellation::capsule(float radius, float height)
{
  SceneMesh mesh;
  const float side = std::max(0.f, height - 2.f * radius);
  addSphereZone(mesh, radius, side / 2.f, 0.f, pi_2, hemisphereStacks);
  addCylinderSide(mesh, radius, -side / 2.f, side / 2.f);
  addSphereZone(mesh, radius, -side / 2.f, pi_2, pi, hemisphereStacks);
  return mesh;
}

SceneMesh PrimitiveTessellation::tessellate(const SceneAppearance& appearance)
{
  switch(appearance.kind)
  {
    case SceneAppearance::box:
      return box(appearance.depth, appearance.width, appearance.height);
    case SceneAppearance::sphere:
      return sphere(appearance.radius);
    case SceneAppearance::cylinder:
      return cylinder(appearance.radius, appearance.height);
    case SceneAppearance::capsule:
      return capsule(appearance.radius, appearance.height);
    default:
      return SceneMesh();
  }
}

std::size_t PrimitiveTessellation::triangleCount(SceneAppearance::Kind kind)
{
  const std::size_t poleFans = 2 * slices;
  switch(kind)
  {
    case SceneAppearance::box:
      return 12;
    case SceneAppearance::sphere:
      return poleFans + 2 * slices * (sphereStacks - 2);
    case SceneAppearance::cylinder:
      return 2 * slices + 2 * slices;
    case SceneAppearance::capsule:
      return poleFans + 2 * slices * (2 * hemisphereStacks - 2) + 2 * slices;
    default:
      return 0;
  }
}
