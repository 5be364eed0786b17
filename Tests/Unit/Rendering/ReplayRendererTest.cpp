/**
 * @file ReplayRendererTest.cpp
 *
 * Tests that the replay renderer survives frames with non-finite values (a log the reader would
 * refuse, or frames made by hand): the broadcast camera keeps its last state through a ball at
 * infinity and shows the field again afterwards, and a robot's camera keeps its last pose.
 */

#include "Rendering/ReplayRenderer.h"
#include "Simulation/Scene/SceneLoader.h"
#include "Simulation/World/SimModel.h"
#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <limits>

namespace
{
  const std::string configDirectory = std::string(MCSDA_SOURCE_DIR) + "/Config";

  bool finite(const Matrix4f& matrix) { return matrix.allFinite(); }

  /** The share of pixels that are clearly green (the field). */
  double greenShare(const cv::Mat& image)
  {
    int green = 0;
    for(int y = 0; y < image.rows; ++y)
      for(int x = 0; x < image.cols; ++x)
      {
        const cv::Vec3b bgr = image.at<cv::Vec3b>(y, x);
        green += bgr[1] > bgr[2] + 30 && bgr[1] > bgr[0] + 30;
      }
    return static_cast<double>(green) / (image.rows * image.cols);
  }

  MatchLogFrame ballAt(float x, float y)
  {
    MatchLogFrame frame;
    frame.state = 3;
    frame.ballX = x;
    frame.ballY = y;
    return frame;
  }
}

TEST(ReplayRendererTest, ABallAtInfinityLeavesTheBroadcastCameraAsItWas)
{
  const SceneModel sceneModel = SceneLoader::load(configDirectory + "/Scenes/Game5vs5.ros2");
  const SimModel model = SimModel::build(sceneModel, configDirectory);
  const MatchLogHeader header; // no robots: the field and the ball only
  ReplayRenderer::Options options;
  options.width = 160;
  options.height = 96;
  options.overlay = false;
  ReplayRenderer renderer(sceneModel, model.field, header, options);
  for(int i = 0; i < 30; ++i)
    renderer.render(ballAt(1000.f, 500.f), 1.f / 30.f);
  const double before = greenShare(renderer.render(ballAt(1000.f, 500.f), 1.f / 30.f));
  ASSERT_GT(before, 0.2) << "the broadcast camera shows the field";
  const CameraView kept = renderer.camera();

  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  for(int i = 0; i < 90; ++i)
    renderer.render(ballAt(i % 2 ? inf : nan, i % 3 ? 0.f : -inf), 1.f / 30.f); // as interpolating between infinite balls gives
  EXPECT_TRUE(finite(renderer.camera().view) && finite(renderer.camera().projection));
  EXPECT_TRUE(renderer.camera().view.isApprox(kept.view, 1e-3f)) << "the camera stays where it followed the ball last";

  const double after = greenShare(renderer.render(ballAt(1000.f, 500.f), 1.f / 30.f));
  EXPECT_NEAR(after, before, 0.05) << "the field is seen again, not a grey picture";
}

TEST(ReplayRendererTest, ARobotsCameraKeepsItsLastFinitePose)
{
  const SceneModel sceneModel = SceneLoader::load(configDirectory + "/Scenes/Game5vs5.ros2");
  const SimModel model = SimModel::build(sceneModel, configDirectory);
  MatchLogHeader header;
  MatchLogRobot robot;
  robot.name = "robot2";
  robot.team = 0;
  robot.number = 2;
  header.robots.push_back(robot);
  ReplayRenderer::Options options;
  options.camera = "robot2";
  options.width = 96;
  options.height = 64;
  options.overlay = false;
  ReplayRenderer renderer(sceneModel, model.field, header, options);
  MatchLogFrame frame = ballAt(0.f, 0.f);
  frame.robots.resize(1);
  frame.robots[0].x = -2000.f;
  renderer.render(frame, 1.f / 30.f);
  const CameraView kept = renderer.camera();
  frame.robots[0].x = std::numeric_limits<float>::quiet_NaN();
  frame.robots[0].headPan = std::numeric_limits<float>::infinity();
  renderer.render(frame, 1.f / 30.f);
  EXPECT_TRUE(finite(renderer.camera().view));
  EXPECT_TRUE(renderer.camera().view.isApprox(kept.view, 1e-5f));
}
