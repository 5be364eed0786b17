/**
 * @file Rendering/ReplayOverlay.cpp
 */

#include "ReplayOverlay.h"
#include "SearchOverlay.h"
#include "Representations/BehaviorControl/DefenderAction.h"
#include "Simulation/World/SimModel.h"
#include "Simulation/World/WorldState.h"
#include "Tools/Communication/RoboCupGameControlData.h"
#include <opencv2/imgproc.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace
{
  cv::Point toPoint(const Vector2f& pixel)
  {
    return cv::Point(static_cast<int>(std::lround(pixel.x())), static_cast<int>(std::lround(pixel.y())));
  }

  /** Black or white, whichever reads better on this colour. */
  cv::Scalar textOn(const cv::Scalar& colour)
  {
    return 0.114 * colour[0] + 0.587 * colour[1] + 0.299 * colour[2] > 140.0 ? cv::Scalar(20, 20, 20) : cv::Scalar(250, 250, 250);
  }

  void label(cv::Mat& image, const std::string& text, const cv::Point& centre, double scale, const cv::Scalar& background)
  {
    int baseline = 0;
    const int thickness = std::max(1, static_cast<int>(std::lround(scale * 2.0)));
    const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, thickness, &baseline);
    const cv::Point origin(centre.x - size.width / 2, centre.y + size.height / 2);
    cv::putText(image, text, origin, cv::FONT_HERSHEY_SIMPLEX, scale, textOn(background), thickness, cv::LINE_AA);
  }
}

cv::Scalar ReplayOverlay::teamColor(const std::string& name)
{
  static const std::pair<const char*, cv::Scalar> colours[] = {{"red", {40, 40, 210}}, {"blue", {210, 70, 30}}, {"yellow", {30, 210, 235}},
    {"black", {30, 30, 30}}, {"white", {245, 245, 245}}, {"green", {60, 170, 40}}, {"orange", {30, 130, 240}}, {"purple", {190, 50, 130}},
    {"brown", {40, 80, 130}}, {"gray", {128, 128, 128}}};
  for(const auto& [colourName, colour] : colours)
    if(name == colourName)
      return colour;
  return {128, 128, 128};
}

void ReplayOverlay::shade(cv::Mat& image, const cv::Rect& rectangle)
{
  cv::Mat region = image(rectangle & cv::Rect(0, 0, image.cols, image.rows));
  const cv::Mat dark(region.size(), region.type(), cv::Scalar(25, 25, 25));
  cv::addWeighted(region, 0.3, dark, 0.7, 0.0, region);
}

std::string ReplayOverlay::clock(const MatchLogFrame& frame)
{
  const int seconds = std::max(0, frame.timeRemaining / 1000);
  char text[48];
  std::snprintf(text, sizeof(text), "%s half  %02d:%02d", frame.firstHalf ? "1st" : "2nd", seconds / 60, seconds % 60);
  return text;
}

std::string ReplayOverlay::state(const MatchLogFrame& frame)
{
  static const char* const states[] = {"INITIAL", "READY", "SET", "PLAYING", "FINISHED"};
  static const char* const setPlays[] = {"", "goal kick", "pushing free kick", "corner kick", "kick-in", "penalty kick"};
  std::string text = frame.state < 5 ? states[frame.state] : "?";
  if(frame.setPlay > 0 && frame.setPlay < 6)
    text += std::string(", ") + setPlays[frame.setPlay];
  return text;
}

void ReplayOverlay::draw(cv::Mat& image, const CameraView& camera, const MatchLogHeader& header, const MatchLogFrame& frame, const std::string teamColors[2],
  const MatchLogSearch* search)
{
  const double scale = std::max(0.4, image.rows / 720.0);
  const auto px = [&](double value) { return static_cast<int>(std::lround(value * scale)); };

  // The search below everything else.
  if(search)
    SearchOverlay::draw(image, camera, *search);

  // Each robot: the MCSDA defender's action on the ground, the player number above the head.
  for(std::size_t i = 0; i < header.robots.size() && i < frame.robots.size(); ++i)
  {
    const MatchLogRobotFrame& robot = frame.robots[i];
    if(robot.phase == SimRobotState::offField)
      continue;
    const int team = header.robots[i].team;
    const cv::Scalar colour = teamColor(teamColors[team]);
    const Vector3f ground(robot.x / 1000.f, robot.y / 1000.f, 0.005f);
    Vector2f base, head;
    if(robot.action >= 0 && robot.action < DefenderAction::numOfActions && camera.project(ground, base))
    {
      const cv::Scalar arrow(0, 230, 255);
      const Vector2f direction = DefenderAction::direction(static_cast<DefenderAction::Action>(robot.action));
      if(direction.isZero())
      {
        Vector2f rim;
        if(camera.project(ground + Vector3f(0.25f, 0.f, 0.f), rim))
          cv::circle(image, toPoint(base), std::max(4, static_cast<int>((rim - base).norm())), arrow, px(3), cv::LINE_AA);
      }
      else
      {
        // The action is in the team's own frame; the second team's is turned by half a turn.
        const Vector2f world = team == 0 ? direction : Vector2f(-direction);
        Vector2f tip;
        if(camera.project(ground + Vector3f(world.x(), world.y(), 0.f) * 0.6f, tip))
          cv::arrowedLine(image, toPoint(base), toPoint(tip), arrow, px(4), cv::LINE_AA, 0, 0.3);
      }
    }
    if(camera.project(Vector3f(robot.x / 1000.f, robot.y / 1000.f, 0.78f), head))
    {
      const int radius = px(13);
      // Seen from above, the label would cover the robot: it goes beside it.
      Vector2f foot;
      if(camera.project(ground, foot) && (head - foot).norm() < 2.f * static_cast<float>(radius))
        head = foot + Vector2f(0.f, -1.8f * static_cast<float>(radius));
      cv::circle(image, toPoint(head), radius, colour, cv::FILLED, cv::LINE_AA);
      cv::circle(image, toPoint(head), radius, cv::Scalar(20, 20, 20), 1, cv::LINE_AA);
      label(image, std::to_string(header.robots[i].number), toPoint(head), 0.55 * scale, colour);
    }
  }

  // The scoreboard, top left: [colour] 1 : 0 [colour], clock, state.
  const int height = px(40), left = px(16), top = px(14), swatch = px(34), number = px(44);
  const int width = 2 * swatch + 2 * number + px(30) + px(360);
  shade(image, cv::Rect(left, top, width, height));
  int x = left;
  for(int team = 0; team < 2; ++team)
  {
    const cv::Scalar colour = teamColor(teamColors[team]);
    if(team == 1)
    {
      label(image, ":", cv::Point(x + px(15), top + height / 2), 0.9 * scale, cv::Scalar(25, 25, 25));
      x += px(30);
      label(image, std::to_string(frame.score[1]), cv::Point(x + number / 2, top + height / 2), 0.9 * scale, cv::Scalar(25, 25, 25));
      x += number;
    }
    cv::rectangle(image, cv::Rect(x + px(4), top + px(4), swatch - px(8), height - px(8)), colour, cv::FILLED);
    x += swatch;
    if(team == 0)
    {
      label(image, std::to_string(frame.score[0]), cv::Point(x + number / 2, top + height / 2), 0.9 * scale, cv::Scalar(25, 25, 25));
      x += number;
    }
  }
  const std::string text = clock(frame) + "   " + state(frame);
  cv::putText(image, text, cv::Point(x + px(14), top + height / 2 + px(7)), cv::FONT_HERSHEY_SIMPLEX, 0.6 * scale, cv::Scalar(245, 245, 245), std::max(1, px(1.5)),
    cv::LINE_AA);
}
