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

TEST(SearchOverlayTest, ThePanelAndTheCloseUpFitEveryFrameApart)
{
  // Five actions and the policy's infeasible one: six rows; the longest texts (a 3-digit
  // iteration, K=16, a value of five digits marked best and policy).
  MatchLogSearch wide = search(1500.f, 1000.f);
  wide.iteration = 500;
  wide.policyAction = DefenderAction::moveLeft;
  wide.best = DefenderAction::moveLeft;
  wide.actions[2].value = 12.345f;
  for(MatchLogActionValue& action : wide.actions)
    action.rollouts.resize(16, action.rollouts.front());
  MatchLogActionValue down = wide.actions[1];
  down.action = DefenderAction::moveDown;
  wide.actions.push_back(down);
  MatchLogSearch withInfeasible = wide;
  withInfeasible.policyAction = DefenderAction::moveRight;
  for(const MatchLogSearch& shown : {wide, withInfeasible})
    for(const cv::Size size : {cv::Size(1280, 720), cv::Size(1920, 1080), cv::Size(640, 480), cv::Size(480, 640), cv::Size(320, 180)})
    {
      const CameraView camera = CameraView::topDown(5.2f, 3.7f, size.width, size.height);
      cv::Mat image(size, CV_8UC3, cv::Scalar(grass[0], grass[1], grass[2]));
      SearchOverlay::draw(image, camera, shown);
      const auto darkened = [&](int x, int y) { return image.at<cv::Vec3b>(y, x)[1] < grass[1] / 2; };
      // Nothing shaded on the frame's edges: neither box is cut off.
      for(int x = 0; x < size.width; ++x)
        ASSERT_FALSE(darkened(x, size.height - 1) || darkened(x, 0)) << size << ": at x " << x;
      for(int y = 0; y < size.height; ++y)
        ASSERT_FALSE(darkened(0, y) || darkened(size.width - 1, y)) << size << ": at y " << y;
      // Along a line through both boxes near the bottom: two shaded runs with grass between them.
      const auto overlaid = [&](int x, int y) { return darkened(x, y) || image.at<cv::Vec3b>(y, x) != grass; };
      const auto shadedRow = [&](int row) {
        for(int x = 0; x < size.width; ++x)
          if(darkened(x, row))
            return true;
        return false;
      };
      int y = size.height - 1;
      while(y > 0 && !shadedRow(y))
        --y;
      y -= 3; // the lowest shaded row, a little inside
      std::vector<std::pair<int, int>> runs;
      for(int x = 0; x < size.width; ++x)
        if(overlaid(x, y))
        {
          if(runs.empty() || runs.back().second < x - 1)
            runs.emplace_back(x, x);
          runs.back().second = x;
        }
      ASSERT_EQ(runs.size(), 2u) << size << ": the panel and the close-up, apart";
      int top = y;
      while(top > 0 && darkened(runs[0].first + 1, top - 1))
        --top;
      // No text of the panel spills over into the gap or the close-up.
      for(int row = top; row <= y; ++row)
        for(int x = runs[0].second + 1; x < runs[1].first; ++x)
          ASSERT_EQ(image.at<cv::Vec3b>(row, x), grass) << size << ": between the panel and the close-up at (" << x << ", " << row << ")";
      // Every row's swatch shows inside the panel (the left run).
      const cv::Mat panel = image(cv::Rect(runs[0].first, top, runs[0].second - runs[0].first + 1, y - top + 1));
      const std::vector<int> rows = {DefenderAction::stand, DefenderAction::moveUp, DefenderAction::moveLeft, DefenderAction::moveDown};
      for(const int action : rows)
      {
        cv::Mat same;
        cv::inRange(panel, SearchOverlay::actionColor(action), SearchOverlay::actionColor(action), same);
        EXPECT_GT(cv::countNonZero(same), 8) << size << ": the row of " << SearchOverlay::actionName(action);
      }
      if(shown.policyAction == DefenderAction::moveRight)
      {
        cv::Mat same;
        cv::inRange(panel, SearchOverlay::actionColor(DefenderAction::moveRight), SearchOverlay::actionColor(DefenderAction::moveRight), same);
        EXPECT_GT(cv::countNonZero(same), 8) << size << ": the policy's infeasible row";
      }
    }
}
