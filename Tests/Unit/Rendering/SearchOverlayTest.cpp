/**
 * @file SearchOverlayTest.cpp
 *
 * Tests of the Monte Carlo search overlay (the paper's Fig. 2 in a replay): the rollouts' paths
 * are drawn in their actions' colours where the camera sees them, the ball at each rollout's end
 * of the best action as a ring, the value panel where it does not hide the learner; and the
 * search shown at a time is the latest one, held for SearchOverlay::holdTime.
 */

#include "Rendering/SearchOverlay.h"
#include "Representations/BehaviorControl/DefenderAction.h"
#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace
{
  const cv::Vec3b grass(60, 160, 60);

  MatchLogRollout rollout(const std::vector<MatchLogPoint>& learner, const MatchLogPoint& ballEnd)
  {
    MatchLogRollout result;
    result.learner = learner;
    result.ball.assign(learner.size(), ballEnd);
    return result;
  }

  /** From (x, y): move_up 800 mm to +x then on, move_left 800 mm to +y, stand; move_up best. */
  MatchLogSearch search(float x, float y)
  {
    MatchLogSearch result;
    result.time = 1000;
    result.policyAction = DefenderAction::moveLeft;
    result.best = DefenderAction::moveUp;
    MatchLogActionValue stand, up, left;
    stand.action = DefenderAction::stand;
    stand.value = 1.f;
    stand.rollouts.push_back(rollout({{x, y}, {x, y}}, {-1000.f, -1000.f}));
    up.action = DefenderAction::moveUp;
    up.value = 1.2f;
    up.rollouts.push_back(rollout({{x, y}, {x + 800.f, y}, {x + 800.f, y - 400.f}}, {-1000.f, -1000.f}));
    left.action = DefenderAction::moveLeft;
    left.value = 1.1f;
    left.rollouts.push_back(rollout({{x, y}, {x, y + 800.f}}, {-1000.f, 1000.f}));
    result.actions = {stand, up, left};
    return result;
  }

  cv::Vec3b pixel(const cv::Mat& image, const CameraView& camera, float x, float y)
  {
    Vector2f p;
    EXPECT_TRUE(camera.project(Vector3f(x / 1000.f, y / 1000.f, 0.f), p));
    return image.at<cv::Vec3b>(static_cast<int>(p.y()), static_cast<int>(p.x()));
  }

  cv::Vec3b bgr(const cv::Scalar& colour) { return cv::Vec3b(static_cast<uchar>(colour[0]), static_cast<uchar>(colour[1]), static_cast<uchar>(colour[2])); }

  int distance(const cv::Vec3b& a, const cv::Vec3b& b) { return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]); }
}

TEST(SearchOverlayTest, RolloutsAreDrawnInTheirActionsColoursWhereTheCameraSeesThem)
{
  const CameraView camera = CameraView::topDown(5.2f, 3.7f, 1280, 720);
  cv::Mat image(720, 1280, CV_8UC3, cv::Scalar(grass[0], grass[1], grass[2]));
  SearchOverlay::draw(image, camera, search(1500.f, 1000.f));
  // The best action's first step at full colour, the other's faint, the policy's later steps too.
  EXPECT_EQ(pixel(image, camera, 1900.f, 1000.f), bgr(SearchOverlay::actionColor(DefenderAction::moveUp)));
  EXPECT_LT(distance(pixel(image, camera, 2300.f, 800.f), bgr(SearchOverlay::actionColor(DefenderAction::moveUp))), 40);
  EXPECT_LT(distance(pixel(image, camera, 1500.f, 1400.f), bgr(SearchOverlay::actionColor(DefenderAction::moveLeft) * 0.75)), 6);
  // The ball at the best action's end: a yellow ring around it, the grass inside; none for the others.
  Vector2f ball;
  ASSERT_TRUE(camera.project(Vector3f(-1.f, -1.f, 0.f), ball));
  EXPECT_EQ(pixel(image, camera, -1000.f, -1000.f), grass);
  int yellow = 0;
  for(int dy = -8; dy <= 8; ++dy)
    for(int dx = -8; dx <= 8; ++dx)
      yellow += distance(image.at<cv::Vec3b>(static_cast<int>(ball.y()) + dy, static_cast<int>(ball.x()) + dx), cv::Vec3b(0, 215, 255)) < 40;
  EXPECT_GT(yellow, 10);
  EXPECT_EQ(pixel(image, camera, -1000.f, 1000.f), grass);
  // Far from everything, the grass is untouched.
  EXPECT_EQ(pixel(image, camera, 0.f, -2500.f), grass);
}

TEST(SearchOverlayTest, ThePanelGoesWhereItDoesNotHideTheLearner)
{
  const CameraView camera = CameraView::topDown(5.2f, 3.7f, 1280, 720);
  const auto darkened = [](const cv::Mat& image, int x, int y) {
    const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
    return p[1] < grass[1] / 2;
  };
  cv::Mat image(720, 1280, CV_8UC3, cv::Scalar(grass[0], grass[1], grass[2]));
  SearchOverlay::draw(image, camera, search(1500.f, 1000.f));
  EXPECT_TRUE(darkened(image, 20, 700)) << "bottom left";
  EXPECT_FALSE(darkened(image, 1260, 700));

  image.setTo(cv::Scalar(grass[0], grass[1], grass[2]));
  SearchOverlay::draw(image, camera, search(-3500.f, -2800.f));
  EXPECT_FALSE(darkened(image, 20, 700));
  EXPECT_TRUE(darkened(image, 1260, 700)) << "bottom right, the learner being at the bottom left";
}

TEST(SearchOverlayTest, TheLatestSearchIsShownForTheHoldTime)
{
  std::vector<MatchLogSearch> searches(3);
  searches[0].time = 1000;
  searches[1].time = 1500;
  searches[2].time = 5000;
  EXPECT_EQ(SearchOverlay::at(searches, 999.0), nullptr);
  EXPECT_EQ(SearchOverlay::at(searches, 1000.0), &searches[0]);
  EXPECT_EQ(SearchOverlay::at(searches, 1499.9), &searches[0]);
  EXPECT_EQ(SearchOverlay::at(searches, 1500.0), &searches[1]);
  EXPECT_EQ(SearchOverlay::at(searches, 1500.0 + SearchOverlay::holdTime), &searches[1]);
  EXPECT_EQ(SearchOverlay::at(searches, 1501.0 + SearchOverlay::holdTime), nullptr);
  EXPECT_EQ(SearchOverlay::at(searches, 6000.0), &searches[2]);
  EXPECT_EQ(SearchOverlay::at({}, 6000.0), nullptr);
}
