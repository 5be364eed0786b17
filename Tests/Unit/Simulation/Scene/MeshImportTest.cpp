/**
 * @file MeshImportTest.cpp
 *
 * Tests of mcsda's <MeshAppearance> extension and of the mesh to .rsi2 conversion: the test
 * scene with OBJ, STL and PLY files, every other format assimp writes (glTF, GLB, COLLADA,
 * binary STL, PLY) read back, meshes shared between instances, units, bad mesh files with
 * their messages, and the converted ComplexAppearance loading to the same mesh bit for bit.
 */

#include "Platform/File.h"
#include "Simulation/Scene/ComplexAppearanceWriter.h"
#include "Simulation/Scene/MeshFileImporter.h"
#include "Unit/Simulation/Scene/SceneTestSupport.h"
#include "Unit/TemporaryFolder.h"
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <filesystem>
#include <fstream>

namespace
{
  const std::string meshDirectory = std::string(MCSDA_SOURCE_DIR) + "/Tests/Data/Scenes/Meshes/";

  const SceneMesh& meshAt(const SceneModel& model, const std::string& path)
  {
    const std::optional<ScenePathTarget> target = model.find(path);
    EXPECT_TRUE(target && target->kind == ScenePathTarget::appearance) << path;
    const SceneAppearance& appearance = model.appearances()[target ? target->index : 0];
    EXPECT_GE(appearance.mesh, 0) << path;
    return model.meshes()[std::max(0, appearance.mesh)];
  }

  /** The lowest and highest corner of the mesh's bounding box. */
  std::pair<Vector3f, Vector3f> bounds(const SceneMesh& mesh)
  {
    Vector3f low = mesh.vertices.front(), high = mesh.vertices.front();
    for(const Vector3f& v : mesh.vertices)
    {
      low = low.cwiseMin(v);
      high = high.cwiseMax(v);
    }
    return {low, high};
  }

  /** A scene with one body whose MeshAppearance names the file, with extra attributes. */
  std::string meshScene(const std::string& href, const std::string& attributes = "", const std::string& inner = "<Surface diffuseColor=\"#fff\"/>")
  {
    return SceneTest::scene(SceneTest::massBody("b", "<MeshAppearance name=\"m\" href=\"" + href + "\"" + attributes + ">" + inner + "</MeshAppearance>"));
  }
}

TEST(MeshImportTest, TestSceneImportsObjStlAndPly)
{
  const SceneModel model = SceneLoader::load(std::string(MCSDA_SOURCE_DIR) + "/Tests/Data/Scenes/MeshImport.ros2");
  EXPECT_TRUE(model.warnings().empty());
  ASSERT_EQ(model.meshes().size(), 3u) << "the pyramid is imported once for both bodies";

  const SceneMesh& pyramid = meshAt(model, "MeshImport.markers.left.shape");
  EXPECT_EQ(&pyramid, &meshAt(model, "MeshImport.markers.right.shape"));
  EXPECT_EQ(pyramid.vertices.size(), 5u);
  EXPECT_EQ(pyramid.triangles.size(), 6u) << "four sides and the quad base split in two";
  const auto [low, high] = bounds(pyramid);
  EXPECT_TRUE(low.isApprox(Vector3f(-0.05f, -0.05f, 0.f))) << "unit dm: " << low.transpose();
  EXPECT_TRUE(high.isApprox(Vector3f(0.05f, 0.05f, 0.1f))) << high.transpose();
  EXPECT_NE(pyramid.importedFrom.find("Meshes/pyramid.obj"), std::string::npos);

  const SceneMesh& cube = meshAt(model, "MeshImport.markers.cube.shape");
  EXPECT_EQ(cube.triangles.size(), 12u);
  const auto [cubeLow, cubeHigh] = bounds(cube);
  EXPECT_TRUE((cubeHigh - cubeLow).isApprox(Vector3f::Constant(0.1f))) << "100 mm in millimetres";

  const SceneMesh& plate = meshAt(model, "MeshImport.floor.plate");
  EXPECT_EQ(plate.triangles.size(), 2u);
  ASSERT_EQ(plate.texCoords.size(), plate.vertices.size());
  EXPECT_TRUE(plate.vertices[0].isApprox(Vector3f(-1.f, -0.5f, 0.f)));
  EXPECT_TRUE(plate.texCoords[2].isApprox(Vector2f(1.f, 1.f)));
  EXPECT_TRUE(plate.normals[0].isApprox(Vector3f::UnitZ())) << "generated: the plate faces up";

  // The appearance's pose applies as to any appearance; the mesh files are listed with the scene's files.
  const SceneAppearance& plateAppearance = model.appearances()[model.find("MeshImport.floor.plate")->index];
  EXPECT_TRUE((plateAppearance.pose.rotation * Vector3f::UnitX()).isApprox(Vector3f::UnitY(), 1e-5f));
  EXPECT_EQ(model.files().size(), 4u);
  EXPECT_EQ(model.triangleCount(), 6u + 6u + 12u + 2u);
}

TEST(MeshImportTest, EveryFormatAssimpWritesReadsBackAsTheSameCube)
{
  Assimp::Importer importer;
  const aiScene* cube = importer.ReadFile(meshDirectory + "cube.stl", 0);
  ASSERT_NE(cube, nullptr) << importer.GetErrorString();
  const TemporaryFolder folder;
  const std::filesystem::path directory = folder.path("mcsdaMeshImportTest");
  std::filesystem::create_directories(directory);
  Assimp::Exporter exporter;
  for(const auto& [format, extension] : std::vector<std::pair<std::string, std::string>>{
        {"obj", "obj"}, {"stlb", "stl"}, {"ply", "ply"}, {"gltf2", "gltf"}, {"glb2", "glb"}, {"collada", "dae"}})
  {
    const std::string file = (directory / ("cube." + extension)).string();
    ASSERT_EQ(exporter.Export(cube, format, file), AI_SUCCESS) << format << ": " << exporter.GetErrorString();
    std::ofstream(directory / "main.ros2") << meshScene("cube." + extension, " unit=\"mm\"");
    const SceneModel model = SceneLoader::load((directory / "main.ros2").string());
    const SceneMesh& mesh = meshAt(model, "S.b.m");
    EXPECT_EQ(mesh.triangles.size(), 12u) << format;
    const auto [low, high] = bounds(mesh);
    EXPECT_TRUE((high - low).isApprox(Vector3f::Constant(0.1f), 1e-5f)) << format << ": " << (high - low).transpose();
  }
  std::filesystem::remove_all(directory);
}

TEST(MeshImportTest, BadMeshFilesGiveTheirPlace)
{
  using SceneTest::errorOf;
  using Files = SceneTest::Files;
  EXPECT_EQ(errorOf(Files{{"main.ros2", meshScene("missing.obj")}}), "main.ros2:3: cannot read the mesh file 'missing.obj'");
  EXPECT_EQ(errorOf(Files{{"main.ros2", meshScene("")}}), "main.ros2:3: attribute 'href' of <MeshAppearance> is empty");
  EXPECT_EQ(errorOf(Files{{"main.ros2", meshScene("a.obj", " unit=\"furlong\"")}, {"a.obj", "v 0 0 0\n"}}),
    "main.ros2:3: attribute 'unit' of <MeshAppearance>: 'furlong' is not a length unit (mm, cm, dm, m, km)");
  EXPECT_EQ(errorOf(Files{{"main.ros2", meshScene("a.obj", "", "")}, {"a.obj", "v 0 0 0\n"}}), "main.ros2:3: <MeshAppearance> needs a <Surface>");
  EXPECT_EQ(errorOf(Files{{"main.ros2", SceneTest::scene(SceneTest::massBody("b", "<MeshAppearance name=\"m\"><Surface diffuseColor=\"#fff\"/></MeshAppearance>"))}}),
    "main.ros2:3: <MeshAppearance> needs attribute 'href'");
  EXPECT_EQ(errorOf(Files{{"main.ros2", meshScene("lines.obj")}, {"lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n"}}),
    "main.ros2:3: the mesh file 'lines.obj' has no triangles");
  const std::string broken = errorOf(Files{{"main.ros2", meshScene("broken.stl")}, {"broken.stl", "solid x\n  facet normal 0 0 1\n    outer loop\n      vertex 0 0\n"}});
  EXPECT_EQ(broken.rfind("main.ros2:3: cannot import the mesh file 'broken.stl': ", 0), 0u) << broken;
  EXPECT_EQ(errorOf(Files{{"main.ros2", meshScene("main.ros2")}}), "main.ros2:3: 'main.ros2' is not a mesh file mcsda reads (.obj, .stl, .ply, .gltf, .glb, .dae)");
  const std::string notObj = errorOf(Files{{"main.ros2", meshScene("data.OBJ")}, {"data.OBJ", "this is not a mesh\n"}});
  EXPECT_EQ(notObj.rfind("main.ros2:3: cannot import the mesh file 'data.OBJ': ", 0), 0u) << notObj;
}

TEST(MeshImportTest, MeshFilesAreFoundRelativeToTheFileThatNamesThem)
{
  const SceneModel model = SceneTest::load(SceneTest::Files{
    {"main.ros2", "<Simulation>\n<Include href=\"parts/shapes.rsi2\"/>\n<Scene name=\"S\">" + SceneTest::massBody("b", "<MeshAppearance ref=\"Tri\" name=\"m\"/>") + "</Scene>\n</Simulation>\n"},
    {"parts/shapes.rsi2", "<Simulation>\n<MeshAppearance name=\"Tri\" href=\"meshes/tri.obj\"><Surface diffuseColor=\"#fff\"/></MeshAppearance>\n</Simulation>\n"},
    {"parts/meshes/tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"}});
  EXPECT_EQ(meshAt(model, "S.b.m").triangles.size(), 1u);
  EXPECT_EQ(model.files().back(), "parts/meshes/tri.obj");
}

TEST(MeshImportTest, ConvertedComplexAppearanceLoadsToTheSameMesh)
{
  for(const std::string name : {"pyramid.obj", "cube.stl", "plate.ply"})
  {
    const MeshFileImporter::Result imported = MeshFileImporter::import(meshDirectory + name, 1.f);
    const std::string include = ComplexAppearanceWriter::write(imported.mesh, "Converted", "cm", SceneColor{1.f, 0.f, 0.f, 1.f}, name);
    const SceneModel converted = SceneTest::load(SceneTest::Files{
      {"main.ros2", "<Simulation>\n<Include href=\"converted.rsi2\"/>\n<Scene name=\"S\">" + SceneTest::massBody("b", "<ComplexAppearance ref=\"Converted\" name=\"m\"/>") + "</Scene>\n</Simulation>\n"},
      {"converted.rsi2", include}});
    std::string original;
    ASSERT_TRUE(File::readText(meshDirectory + name, original));
    const SceneModel direct = SceneTest::load(SceneTest::Files{{"main.ros2", meshScene("m." + name.substr(name.find('.') + 1), " unit=\"cm\"")},
      {"m." + name.substr(name.find('.') + 1), original}, {"pyramid.mtl", ""}});
    const SceneMesh& a = meshAt(converted, "S.b.m");
    const SceneMesh& b = meshAt(direct, "S.b.m");
    ASSERT_EQ(a.vertices.size(), b.vertices.size()) << name;
    ASSERT_EQ(a.triangles.size(), b.triangles.size()) << name;
    EXPECT_EQ(a.texCoords.size(), b.texCoords.size()) << name;
    for(std::size_t i = 0; i < a.vertices.size(); ++i)
    {
      EXPECT_EQ(a.vertices[i], b.vertices[i]) << name << " vertex " << i;
      EXPECT_TRUE(a.normals[i].isApprox(b.normals[i], 1e-6f)) << name << " normal " << i;
    }
    for(std::size_t i = 0; i < a.triangles.size(); ++i)
      EXPECT_EQ(a.triangles[i].vertices, b.triangles[i].vertices) << name << " triangle " << i;
    EXPECT_EQ(converted.appearances()[0].surface.diffuseColor, (SceneColor{1.f, 0.f, 0.f, 1.f}));
  }
}
