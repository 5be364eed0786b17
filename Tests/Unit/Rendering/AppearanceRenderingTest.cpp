/**
 * @file AppearanceRenderingTest.cpp
 *
 * Pixel tests of what scenes other than ours bring: meshes imported with assimp (OBJ with its
 * material, STL, PLY) render with their surfaces where they are, and a diffuse texture (a PNG
 * read with OpenCV) is mapped with the position's x and y on a primitive without texture
 * coordinates, repeating.
 */

#include "Rendering/OffscreenContext.h"
#include "Rendering/RenderScene.h"
#include "Rendering/SceneRenderer.h"
#include "Simulation/Scene/SceneLoader.h"
#include "Unit/TemporaryFolder.h"
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <unistd.h>

namespace
{
  cv::Vec3b at(const cv::Mat& image, const CameraView& camera, const Vector3f& world)
  {
    Vector2f pixel;
    EXPECT_TRUE(camera.project(world, pixel));
    return image.at<cv::Vec3b>(static_cast<int>(pixel.y()), static_cast<int>(pixel.x()));
  }

  /** The colour's dominant channel: 0 blue, 1 green, 2 red. */
  int dominant(const cv::Vec3b& bgr)
  {
    return bgr[0] >= bgr[1] && bgr[0] >= bgr[2] ? 0 : bgr[1] >= bgr[2] ? 1
                                                                       : 2;
  }
}

TEST(AppearanceRenderingTest, ImportedMeshesRenderWithTheirSurfaces)
{
  const SceneModel model = SceneLoader::load(std::string(MCSDA_SOURCE_DIR) + "/Tests/Data/Scenes/MeshImport.ros2");
  const RenderScene scene = RenderScene::build(model);
  OffscreenContext context(400, 400, 1);
  SceneRenderer renderer(context, scene);
  const CameraView top = CameraView::topDown(1.6f, 1.6f, 400, 400);
  renderer.draw(top, ScenePoses());
  const cv::Mat& image = context.image();
  EXPECT_EQ(dominant(at(image, top, Vector3f(0.05f, 0.05f, 0.5f))), 0) << "the STL cube (blue, 0 to 100 mm): " << at(image, top, Vector3f(0.05f, 0.05f, 0.5f));
  const cv::Vec3b pyramid = at(image, top, Vector3f(0.f, 1.f, 0.5f));
  EXPECT_EQ(dominant(pyramid), 2) << "an OBJ pyramid (orange) at y = 1: " << pyramid;
  EXPECT_GT(pyramid[1], pyramid[0]) << "orange, not red";
  EXPECT_EQ(dominant(at(image, top, Vector3f(0.f, -1.f, 0.5f))), 2) << "the other pyramid, the same mesh";
  EXPECT_EQ(dominant(at(image, top, Vector3f(0.3f, -0.5f, 0.f))), 1) << "the PLY plate (green) around them: " << at(image, top, Vector3f(0.3f, -0.5f, 0.f));
}

TEST(AppearanceRenderingTest, ATextureIsMappedByPositionAndRepeats)
{
  const TemporaryFolder temporary;
  const std::filesystem::path folder = temporary.root();
  // Left half red, right half blue.
  cv::Mat texture(8, 8, CV_8UC3, cv::Scalar(255, 0, 0));
  texture(cv::Rect(0, 0, 4, 8)).setTo(cv::Scalar(0, 0, 255));
  ASSERT_TRUE(cv::imwrite((folder / "halves.png").string(), texture));
  std::ofstream((folder / "textured.ros2").string()) << R"(<Simulation>
  <Scene name="Textured" color="#000000">
    <DirLight z="1" diffuseColor="#ffffff"/>
    <Compound name="floor">
      <BoxAppearance name="plate" depth="2" width="2" height="0.01">
        <Surface diffuseColor="#ffffff" ambientColor="#000000" diffuseTexture="halves.png"/>
      </BoxAppearance>
    </Compound>
  </Scene>
</Simulation>
)";
  const SceneModel model = SceneLoader::load((folder / "textured.ros2").string());
  const RenderScene scene = RenderScene::build(model);
  ASSERT_EQ(scene.textures.size(), 1u);
  OffscreenContext context(400, 400, 1);
  SceneRenderer renderer(context, scene);
  const CameraView top = CameraView::topDown(1.f, 1.f, 400, 400);
  renderer.draw(top, ScenePoses());
  const cv::Mat& image = context.image();
  // u = x: 0.25 lies in the left (red) half, 0.75 in the right (blue) one, -0.25 repeats as 0.75.
  EXPECT_EQ(dominant(at(image, top, Vector3f(0.25f, 0.3f, 0.01f))), 2) << at(image, top, Vector3f(0.25f, 0.3f, 0.01f));
  EXPECT_EQ(dominant(at(image, top, Vector3f(0.75f, 0.3f, 0.01f))), 0) << at(image, top, Vector3f(0.75f, 0.3f, 0.01f));
  EXPECT_EQ(dominant(at(image, top, Vector3f(-0.25f, -0.6f, 0.01f))), 0) << at(image, top, Vector3f(-0.25f, -0.6f, 0.01f));
  // A missing texture file is a clear error.
  std::filesystem::remove(folder / "halves.png");
  EXPECT_THROW(SceneRenderer(context, scene), std::runtime_error);
}
