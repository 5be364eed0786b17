/**
 * @file PrimitiveTessellationTest.cpp
 *
 * Tests of the primitive meshes: the triangle counts that SceneModel reports, the shapes'
 * extents, vertices on the surface, unit normals, and counter-clockwise (outward) faces.
 */

#include "Simulation/Scene/PrimitiveTessellation.h"
#include "Unit/Simulation/Scene/SceneTestSupport.h"
#include <cmath>

namespace
{
  /** Every face is counter-clockwise seen from outside: its normal points away from the centre (all shapes are convex around the origin). */
  void expectOutwardFaces(const SceneMesh& mesh)
  {
    for(const SceneMesh::Triangle& triangle : mesh.triangles)
    {
      const Vector3f& a = mesh.vertices[triangle.vertices[0]];
      const Vector3f& b = mesh.vertices[triangle.vertices[1]];
      const Vector3f& c = mesh.vertices[triangle.vertices[2]];
      const Vector3f normal = (b - a).cross(c - a);
      ASSERT_GT(normal.norm(), 0.f) << "degenerate triangle";
      EXPECT_GT(normal.dot((a + b + c) / 3.f), 0.f);
      // The vertex normals agree with the face.
      for(const int index : triangle.normals)
        EXPECT_GT(mesh.normals[index].dot(normal), 0.f);
    }
    for(const Vector3f& normal : mesh.normals)
      EXPECT_NEAR(normal.norm(), 1.f, 1e-5f);
  }

  Vector3f extent(const SceneMesh& mesh)
  {
    Vector3f low = mesh.vertices.front(), high = mesh.vertices.front();
    for(const Vector3f& v : mesh.vertices)
    {
      low = low.cwiseMin(v);
      high = high.cwiseMax(v);
    }
    EXPECT_TRUE(((low + high) / 2.f).isZero(1e-5f)) << "centred";
    return high - low;
  }
}

TEST(PrimitiveTessellationTest, BoxHasTwelveOutwardTrianglesWithItsDimensions)
{
  const SceneMesh mesh = PrimitiveTessellation::box(0.3f, 0.2f, 0.1f);
  EXPECT_EQ(mesh.triangles.size(), 12u);
  EXPECT_EQ(mesh.triangles.size(), PrimitiveTessellation::triangleCount(SceneAppearance::box));
  EXPECT_TRUE(extent(mesh).isApprox(Vector3f(0.3f, 0.2f, 0.1f))) << "depth along x, width along y, height along z";
  expectOutwardFaces(mesh);
}

TEST(PrimitiveTessellationTest, SphereHasSixteenSlicesAndStacks)
{
  const SceneMesh mesh = PrimitiveTessellation::sphere(0.05f);
  EXPECT_EQ(mesh.triangles.size(), 2u * 16u + 2u * 16u * 14u);
  EXPECT_EQ(mesh.triangles.size(), PrimitiveTessellation::triangleCount(SceneAppearance::sphere));
  for(const Vector3f& v : mesh.vertices)
    EXPECT_NEAR(v.norm(), 0.05f, 1e-6f);
  EXPECT_TRUE(extent(mesh).isApprox(Vector3f::Constant(0.1f), 1e-5f));
  expectOutwardFaces(mesh);
}

TEST(PrimitiveTessellationTest, CylinderStandsAlongZWithCaps)
{
  const SceneMesh mesh = PrimitiveTessellation::cylinder(0.05f, 0.8f);
  EXPECT_EQ(mesh.triangles.size(), 64u);
  EXPECT_EQ(mesh.triangles.size(), PrimitiveTessellation::triangleCount(SceneAppearance::cylinder));
  EXPECT_TRUE(extent(mesh).isApprox(Vector3f(0.1f, 0.1f, 0.8f), 1e-5f));
  for(const Vector3f& v : mesh.vertices)
    EXPECT_LE(v.head<2>().norm(), 0.05f + 1e-6f);
  expectOutwardFaces(mesh);
}

TEST(PrimitiveTessellationTest, CapsuleHeightIncludesTheCaps)
{
  const SceneMesh mesh = PrimitiveTessellation::capsule(0.1f, 0.5f);
  EXPECT_EQ(mesh.triangles.size(), PrimitiveTessellation::triangleCount(SceneAppearance::capsule));
  EXPECT_TRUE(extent(mesh).isApprox(Vector3f(0.2f, 0.2f, 0.5f), 1e-5f));
  // Every vertex is one radius away from the axis segment between the caps' centres.
  for(const Vector3f& v : mesh.vertices)
  {
    const Vector3f onAxis(0.f, 0.f, std::clamp(v.z(), -0.15f, 0.15f));
    EXPECT_NEAR((v - onAxis).norm(), 0.1f, 1e-5f);
  }
  expectOutwardFaces(mesh);
}

TEST(PrimitiveTessellationTest, SceneTriangleCountsIncludePrimitives)
{
  const SceneModel model = SceneTest::load(SceneTest::scene(SceneTest::massBody("b",
    "<BoxAppearance width=\"1\" height=\"1\" depth=\"1\"><Surface diffuseColor=\"#fff\"/>"
    "<SphereAppearance radius=\"1\"><Surface diffuseColor=\"#fff\"/></SphereAppearance></BoxAppearance>"
    "<Appearance><CylinderAppearance radius=\"1\" height=\"2\"><Surface diffuseColor=\"#fff\"/></CylinderAppearance></Appearance>")));
  const std::size_t expected = PrimitiveTessellation::triangleCount(SceneAppearance::box) +
    PrimitiveTessellation::triangleCount(SceneAppearance::sphere) +
    PrimitiveTessellation::triangleCount(SceneAppearance::cylinder);
  EXPECT_EQ(model.triangleCount(), expected);
  EXPECT_EQ(model.triangleCount(model.findObject("S.b")), expected);
  ASSERT_EQ(model.appearances().size(), 4u);
  for(const SceneAppearance& appearance : model.appearances())
    EXPECT_EQ(PrimitiveTessellation::tessellate(appearance).triangles.size(), PrimitiveTessellation::triangleCount(appearance.kind));
}
