/**
 * @file Rendering/SearchOverlay.cpp
 */

#include "SearchOverlay.h"
#include "Simulation/Match/MatchLogFormat.h"
#include <opencv2/imgproc.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace
{
  bool toPixel(const CameraView& camera, const MatchLogPoint& point, cv::Point& pixel)
  {
    Vector2f projected;
    if(!camera.project(Vector3f(point.x / 1000.f, point.y / 1000.f, 0.012f), projected))
      return false;
    pixel = cv::Point(static_cast<int>(std::lround(projected.x())), static_cast<int>(std::lround(projected.y())));
    return true;
  }

  void drawRollout(cv::Mat& image, const CameraView& camera, const MatchLogRollout& rollout, const cv::Scalar& colour, int bold, int thin, int ring)
  {
    for(std::size_t p = 1; p < rollout.learner.size(); ++p)
    {
      cv::Point from, to;
      if(toPixel(camera, rollout.learner[p - 1], from) && toPixel(camera, rollout.learner[p], to))
        cv::line(image, from, to, colour, p == 1 ? bold : thin, cv::LINE_AA);
    }
    cv::Point ball;
    if(ring > 0 && toPixel(camera, rollout.ball.back(), ball))
      cv::circle(image, ball, ring, cv::Scalar(0, 215, 255), std::max(1, thin), cv::LINE_AA);
  }
}

namespace
{
  /** Darkens a rectangle of the image as a panel background. */
  void shade(cv::Mat& image, const cv::Rect& rectangle)
  {
    cv::Mat region = image(rectangle);
    cv::Mat dark(region.size(), region.type(), cv::Scalar(25, 25, 25));
    cv::addWeighted(region, 0.3, dark, 0.7, 0.0, region);
  }

  /**
   * A top-down close-up of the learner's rollout paths, x to the right (a decision period's walk
   * is a few centimetres, too little to see on the field): every action's paths in its colour,
   * the first step bold, and an arrow towards where the best action's rollouts left the ball.
   */
  void drawCloseUp(cv::Mat& image, const cv::Rect& box, const MatchLogSearch& search, double scale)
  {
    shade(image, box);
    const MatchLogPoint& start = search.actions.front().rollouts.front().learner.front();
    float reach = 150.f; // mm from the start shown at least
    for(const MatchLogActionValue& action : search.actions)
      for(const MatchLogRollout& rollout : action.rollouts)
        for(const MatchLogPoint& point : rollout.learner)
          reach = std::max({reach, std::abs(point.x - start.x), std::abs(point.y - start.y)});
    const double half = box.width / 2.0 - 12.0 * scale;
    const double pixelsPerMm = half / (reach * 1.1);
    const cv::Point2d centre(box.x + box.width / 2.0, box.y + box.height / 2.0);
    const auto toBox = [&](const MatchLogPoint& point) {
      return cv::Point(static_cast<int>(std::lround(centre.x + (point.x - start.x) * pixelsPerMm)), static_cast<int>(std::lround(centre.y - (point.y - start.y) * pixelsPerMm)));
    };
    cv::Mat inside = image(box);
    const cv::Point offset(box.x, box.y);
    const auto thickness = [&](double value) { return std::max(1, static_cast<int>(std::lround(value * scale))); };

    // Where the ball went: the mean end of the best action's rollouts, as an arrow at the rim.
    for(const MatchLogActionValue& action : search.actions)
      if(action.action == search.best)
      {
        double x = 0.0, y = 0.0;
        for(const MatchLogRollout& rollout : action.rollouts)
        {
          x += rollout.ball.back().x;
          y += rollout.ball.back().y;
        }
        x = x / static_cast<double>(action.rollouts.size()) - start.x;
        y = y / static_cast<double>(action.rollouts.size()) - start.y;
        const double distance = std::sqrt(x * x + y * y);
        if(distance > 1.0)
        {
          const cv::Point2d direction(x / distance, -y / distance);
          const cv::Point2d tip = centre + direction * std::min(half * 0.95, distance * pixelsPerMm);
          cv::arrowedLine(image, centre + direction * (half * 0.6), tip, cv::Scalar(0, 215, 255), thickness(2), cv::LINE_AA, 0, 0.3);
          char text[32];
          std::snprintf(text, sizeof(text), "ball %.1f m", distance / 1000.0);
          cv::putText(image, text, cv::Point(box.x + thickness(8), box.y + box.height - thickness(8)), cv::FONT_HERSHEY_SIMPLEX, 0.42 * scale,
            cv::Scalar(0, 215, 255), thickness(1), cv::LINE_AA);
        }
      }
    for(int pass = 0; pass < 2; ++pass)
      for(const MatchLogActionValue& action : search.actions)
      {
        const bool best = action.action == search.best;
        if(best != (pass == 1))
          continue;
        for(const MatchLogRollout& rollout : action.rollouts)
          for(std::size_t p = 1; p < rollout.learner.size(); ++p)
            cv::line(inside, toBox(rollout.learner[p - 1]) - offset, toBox(rollout.learner[p]) - offset, SearchOverlay::actionColor(action.action),
              thickness(p == 1 ? (best ? 3.0 : 2.0) : 1.0), cv::LINE_AA);
      }
    cv::circle(image, cv::Point(static_cast<int>(centre.x), static_cast<int>(centre.y)), thickness(5), cv::Scalar(245, 245, 245), cv::FILLED, cv::LINE_AA);

    // A scale bar of a round length (bottom right) and the direction of +x (top left).
    const double barMm = reach > 400.f ? 200.0 : reach > 200.f ? 100.0
                                                               : 50.0;
    const int barLength = static_cast<int>(std::lround(barMm * pixelsPerMm)), barRight = box.x + box.width - thickness(8), barY = box.y + box.height - thickness(24);
    cv::line(image, cv::Point(barRight - barLength, barY), cv::Point(barRight, barY), cv::Scalar(245, 245, 245), thickness(2));
    char text[32];
    std::snprintf(text, sizeof(text), "%.0f cm", barMm / 10.0);
    int baseline = 0;
    const int textWidth = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, 0.42 * scale, thickness(1), &baseline).width;
    cv::putText(image, text, cv::Point(barRight - textWidth, barY + thickness(16)), cv::FONT_HERSHEY_SIMPLEX, 0.42 * scale, cv::Scalar(245, 245, 245), thickness(1), cv::LINE_AA);
    cv::putText(image, "+x >", cv::Point(box.x + thickness(8), box.y + thickness(18)), cv::FONT_HERSHEY_SIMPLEX, 0.42 * scale, cv::Scalar(245, 245, 245), thickness(1), cv::LINE_AA);
  }
}

const MatchLogSearch* SearchOverlay::at(const std::vector<MatchLogSearch>& searches, double time)
{
  const MatchLogSearch* current = nullptr;
  for(const MatchLogSearch& search : searches)
    if(search.time <= time && (!current || search.time >= current->time))
      current = &search;
  return current && time - current->time <= holdTime ? current : nullptr;
}

cv::Scalar SearchOverlay::actionColor(int action)
{
  static const cv::Scalar colours[] = {{235, 235, 235}, {255, 170, 40}, {60, 90, 255}, {80, 230, 80}, {255, 80, 220}};
  return action >= 0 && action < 5 ? colours[action] : cv::Scalar(128, 128, 128);
}

const char* SearchOverlay::actionName(int action)
{
  static const char* const names[] = {"stand", "move_up", "move_down", "move_left", "move_right"};
  return action >= 0 && action < 5 ? names[action] : "?";
}

void SearchOverlay::draw(cv::Mat& image, const CameraView& camera, const MatchLogSearch& search)
{
  const double scale = std::max(0.4, image.rows / 720.0);
  const auto px = [&](double value) { return std::max(1, static_cast<int>(std::lround(value * scale))); };

  // On the field: the other actions first, faint; the best action's rollouts on top.
  for(int pass = 0; pass < 2; ++pass)
    for(const MatchLogActionValue& action : search.actions)
    {
      const bool best = action.action == search.best;
      if(best != (pass == 1))
        continue;
      const cv::Scalar colour = best ? actionColor(action.action) : actionColor(action.action) * 0.75;
      for(const MatchLogRollout& rollout : action.rollouts)
        drawRollout(image, camera, rollout, colour, best ? px(4) : px(2), best ? px(2) : px(1), best ? px(6) : 0);
    }

  // The panel: one row per action, V(s, a) as a bar scaled between the smallest and largest value;
  // the policy's action is listed even where it was not feasible (and so not evaluated).
  bool policyEvaluated = search.policyAction < 0;
  float low = search.actions.front().value, high = low;
  for(const MatchLogActionValue& action : search.actions)
  {
    low = std::min(low, action.value);
    high = std::max(high, action.value);
    policyEvaluated |= action.action == search.policyAction;
  }
  const int rows = static_cast<int>(search.actions.size()) + (policyEvaluated ? 0 : 1);
  const int row = px(26), width = px(420), height = px(34) + row * rows, zoom = std::max(height, px(170));
  const int top = image.rows - px(16) - zoom, total = width + px(8) + zoom;
  if(top < 0 || px(16) + total > image.cols)
    return;
  // Bottom left, or bottom right where the panel would hide the learner.
  int left = px(16);
  cv::Point learner;
  if(toPixel(camera, search.actions.front().rollouts.front().learner.front(), learner) &&
    cv::Rect(left - px(40), top - px(60), total + px(80), zoom + px(100)).contains(learner))
    left = image.cols - px(16) - total;
  shade(image, cv::Rect(left, top + zoom - height, width, height));
  const double text = 0.5 * scale;
  const int stroke = std::max(1, px(1.2));
  const cv::Scalar white(245, 245, 245), highlight(0, 230, 255);
  const int panelTop = top + zoom - height;
  char line[96];
  std::snprintf(line, sizeof(line), "MCSDA search, iteration %d: V(s,a) of K=%zu rollouts", search.iteration, search.actions.front().rollouts.size());
  cv::putText(image, line, cv::Point(left + px(10), panelTop + px(22)), cv::FONT_HERSHEY_SIMPLEX, text, white, stroke, cv::LINE_AA);
  for(int r = 0; r < rows; ++r)
  {
    const bool evaluated = r < static_cast<int>(search.actions.size());
    const int action = evaluated ? search.actions[r].action : search.policyAction;
    const int y = panelTop + px(34) + row * r;
    const cv::Scalar colour = actionColor(action);
    cv::rectangle(image, cv::Rect(left + px(10), y + px(5), px(14), row - px(10)), colour, cv::FILLED);
    cv::putText(image, actionName(action), cv::Point(left + px(32), y + row - px(8)), cv::FONT_HERSHEY_SIMPLEX, text, white, stroke, cv::LINE_AA);
    const int barLeft = left + px(140);
    if(evaluated)
    {
      const float value = search.actions[r].value;
      const float fraction = high > low ? 0.15f + 0.85f * (value - low) / (high - low) : 1.f;
      cv::rectangle(image, cv::Rect(barLeft, y + px(6), std::max(1, static_cast<int>(std::lround(px(130) * fraction))), row - px(12)), colour, cv::FILLED);
      std::snprintf(line, sizeof(line), "%.3f%s%s", value, action == search.best ? "  best" : "", action == search.policyAction ? "  policy" : "");
    }
    else
      std::snprintf(line, sizeof(line), "not feasible  policy");
    cv::putText(image, line, cv::Point(barLeft + (evaluated ? px(138) : 0), y + row - px(8)), cv::FONT_HERSHEY_SIMPLEX, text, action == search.best ? highlight : white,
      stroke, cv::LINE_AA);
  }
  drawCloseUp(image, cv::Rect(left + width + px(8), top, zoom, zoom), search, scale);
}
