/**
 * @file SceneRenderingTest.cpp
 *
 * Pixel tests of the off-screen renderer on the shipped 5 vs 5 scene, for a known WorldState: the
 * context renders, the field is green, each team's jerseys show their colour where the robots
 * project, the ball is where it should be, and the top view's field lines lie within 2 px of
 * where FieldDimensions puts them.
 */

#include "Rendering/OffscreenContext.h"
#include "Rendering/RenderScene.h"
#include "Rendering/SceneRenderer.h"
#include "Rendering/ScenePosing.h"
#include "Simulation/Scene/SceneLoader.h"
#include "Simulation/World/SimWorld.h"
#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <memory>

namespace
{
  const std::string configDirectory = std::string(MCSDA_SOURCE_DIR) + "/Config";

  struct Fixture
  {
    SceneModel sceneModel = SceneLoader::load(configDirectory + "/Scenes/Game5vs5.ros2");
    SimModel model = SimModel::build(sceneModel, configDirectory);
    RenderScene scene = RenderScene::build(sceneModel);
    OffscreenContext context{960, 640, 4};
    SceneRenderer renderer{context, scene};
    WorldState state = SimWorld::initialState(model, 1);

    /** Every robot off the field except the first team's player 2 at (-1000, 800) and the second team's player 2 at (1500, -900); the ball at (2000, 1500). */
    Fixture()
    {
      for(int i = 0; i < state.robotCount; ++i)
        state.robots[i].phase = SimRobotState::offField;
      place(0, 2, Vector2f(-1000.f, 800.f), 0.f);
      place(1, 2, Vector2f(1500.f, -900.f), 3.14159265f);
      state.ball.position = Vector2f(2000.f, 1500.f);
    }

    void place(int team, int number, const Vector2f& position, float rotation)
    {
      const int i = model.robotIndex(team, number);
      state.robots[i].phase = SimRobotState::standing;
      state.robots[i].pose = Pose2f(rotation, position);
    }

    const cv::Mat& render(const CameraView& camera)
    {
      renderer.draw(camera, ScenePosing::fromWorld(scene, model, state));
      return context.image();
    }
  };

  Fixture& fixture()
  {
    static std::unique_ptr<Fixture> instance = std::make_unique<Fixture>();
    return *instance;
  }

  cv::Vec3b at(const cv::Mat& image, const Vector2f& pixel)
  {
    return image.at<cv::Vec3b>(static_cast<int>(pixel.y()), static_cast<int>(pixel.x()));
  }

  bool green(const cv::Vec3b& bgr) { return bgr[1] > bgr[2] + 30 && bgr[1] > bgr[0] + 30; }
  bool white(const cv::Vec3b& bgr) { return bgr[0] > 170 && bgr[1] > 170 && bgr[2] > 170; }
  bool red(const cv::Vec3b& bgr) { return bgr[2] > bgr[1] + 60 && bgr[2] > bgr[0] + 60; }
  bool blue(const cv::Vec3b& bgr) { return bgr[0] > bgr[1] + 60 && bgr[0] > bgr[2] + 60; }
}

TEST(SceneRenderingTest, TheContextIsACoreProfileThatRenders)
{
  Fixture& f = fixture();
  EXPECT_NE(f.context.description().find("Core Profile"), std::string::npos) << f.context.description();
  EXPECT_EQ(f.context.image().cols, 960);
  EXPECT_EQ(f.context.image().rows, 640);
  EXPECT_THROW(OffscreenContext(0, 10), std::runtime_error);
}

TEST(SceneRenderingTest, TheFieldIsGreenAndTheBallIsWhereItShouldBe)
{
  Fixture& f = fixture();
  const CameraView top = CameraView::topDown(5.2f, 3.7f, 960, 640);
  const cv::Mat& image = f.render(top);
  Vector2f pixel;
  ASSERT_TRUE(top.project(Vector3f(1.f, 1.f, 0.f), pixel));
  EXPECT_TRUE(green(at(image, pixel))) << at(image, pixel);
  ASSERT_TRUE(top.project(Vector3f(0.3f, -0.3f, 0.f), pixel)); // inside the centre circle, off the lines
  EXPECT_TRUE(green(at(image, pixel))) << at(image, pixel);
  ASSERT_TRUE(top.project(Vector3f(2.f, 1.5f, 0.05f), pixel));
  EXPECT_TRUE(white(at(image, pixel))) << "the ball: " << at(image, pixel);
  // Moved, it is no longer there.
  f.state.ball.position = Vector2f(2500.f, 1500.f);
  const cv::Mat& moved = f.render(top);
  EXPECT_TRUE(green(at(moved, pixel))) << at(moved, pixel);
  f.state.ball.position = Vector2f(2000.f, 1500.f);
}

TEST(SceneRenderingTest, EachTeamsJerseysShowTheirColourWhereTheRobotsAre)
{
  Fixture& f = fixture();
  // Looking at each robot's chest from 1.5 m in front of it.
  for(const auto& [team, position, facing] : {std::make_tuple(0, Vector3f(-1.f, 0.8f, 0.f), 1.f), std::make_tuple(1, Vector3f(1.5f, -0.9f, 0.f), -1.f)})
  {
    const Vector3f jersey = position + Vector3f(0.f, 0.f, 0.32f + 0.075f);
    const CameraView camera = CameraView::lookAt(jersey + Vector3f(1.5f * facing, 0.f, 0.3f), jersey, Vector3f::UnitZ(), 0.6f, 960, 640);
    const cv::Mat& image = f.render(camera);
    Vector2f pixel;
    ASSERT_TRUE(camera.project(jersey + Vector3f(0.f, 0.f, -0.02f), pixel));
    const cv::Vec3b colour = at(image, pixel);
    if(team == 0)
      EXPECT_TRUE(red(colour)) << "first team (red): " << colour;
    else
      EXPECT_TRUE(blue(colour)) << "second team (blue): " << colour;
  }
}

TEST(SceneRenderingTest, WithoutMultisamplingTheImageIsTheSame)
{
  // Drawn straight into the context's buffer, upside down: the same picture, not a mirrored one.
  Fixture& f = fixture();
  const CameraView top = CameraView::topDown(5.2f, 3.7f, 960, 640);
  const cv::Mat multisampled = f.render(top).clone();
  OffscreenContext single(960, 640, 1);
  EXPECT_EQ(single.samples(), 1);
  SceneRenderer renderer(single, f.scene);
  renderer.draw(top, ScenePosing::fromWorld(f.scene, f.model, f.state));
  const cv::Mat& image = single.image();
  cv::Mat difference;
  cv::absdiff(image, multisampled, difference);
  EXPECT_LT(cv::mean(difference)[1], 3.0) << "mean difference in green";
  Vector2f pixel;
  ASSERT_TRUE(top.project(Vector3f(2.f, 1.5f, 0.05f), pixel));
  EXPECT_TRUE(white(at(image, pixel))) << "the ball: " << at(image, pixel);
}

TEST(SceneRenderingTest, TheTopViewsFieldLinesLineUpWithFieldDimensions)
{
  Fixture& f = fixture();
  const CameraView top = CameraView::topDown(5.2f, 3.7f, 960, 640);
  const cv::Mat& image = f.render(top);
  const FieldDimensions& field = f.model.field;
  // Across each line, the centre of its white run is where the projection puts the line's middle.
  const auto whiteCentre = [&](Vector2f from, const Vector2f& step, int count) {
    float sum = 0.f;
    int n = 0;
    for(int i = 0; i < count; ++i, from += step)
      if(white(at(image, from)))
      {
        sum += static_cast<float>(i);
        ++n;
      }
    return n ? sum / static_cast<float>(n) : -1000.f;
  };
  // Scanning 21 px across a line through its projected middle (across: the image's x for lines along the field's y).
  const auto checkLine = [&](float x, float y, const Vector2f& across, const char* name) {
    Vector2f centre;
    ASSERT_TRUE(top.project(Vector3f(x / 1000.f, y / 1000.f, 0.f), centre));
    const float offset = whiteCentre(centre - across * 10.f, across, 21) - 10.f;
    EXPECT_LE(std::abs(offset), 2.f) << name;
  };
  const auto checkVerticalLine = [&](float x, float y, const char* name) { checkLine(x, y, Vector2f(1.f, 0.f), name); };
  const auto checkHorizontalLine = [&](float x, float y, const char* name) { checkLine(x, y, Vector2f(0.f, 1.f), name); };
  checkVerticalLine(field.xPosHalfWayLine, 1200.f, "halfway line");
  checkVerticalLine(field.xPosOwnGroundLine, 1500.f, "own ground line");
  checkVerticalLine(field.xPosOpponentGroundLine, -1500.f, "opponent ground line");
  checkVerticalLine(field.xPosOwnPenaltyArea, 500.f, "own penalty area");
  checkVerticalLine(field.xPosOpponentPenaltyArea, -500.f, "opponent penalty area");
  checkHorizontalLine(-2000.f, field.yPosLeftSideline, "left sideline");
  checkHorizontalLine(2000.f, field.yPosRightSideline, "right sideline");
  checkHorizontalLine(-4000.f, field.yPosLeftPenaltyArea, "left penalty area line");
  // And a point of the centre circle.
  checkVerticalLine(field.centerCircleRadius, 0.f, "centre circle");
}
