/**
 * @file Rendering/SearchOverlay.cpp
 */

#include "SearchOverlay.h"
#include "ReplayOverlay.h"
#include "Representations/BehaviorControl/DefenderAction.h"
#include <opencv2/imgproc.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace
{
  const cv::Scalar white(245, 245, 245), yellow(0, 215, 255), highlight(0, 230, 255);

  /** Pixels of a length at this image scale, at least 1. */
  int pixels(double value, double scale)
  {
    return std::max(1, static_cast<int>(std::lround(value * scale)));
  }

  bool toPixel(const CameraView& camera, const MatchLogPoint& point, cv::Point& pixel)
  {
    Vector2f projected;
    if(!camera.project(Vector3f(point.x / 1000.f, point.y / 1000.f, 0.012f), projected))
      return false;
    pixel = cv::Point(static_cast<int>(std::lround(projected.x())), static_cast<int>(std::lround(projected.y())));
    return true;
  }

  /** The actions as they are drawn: the others first, the best one last (on top). */
  std::vector<const MatchLogActionValue*> drawingOrder(const MatchLogSearch& search)
  {
    std::vector<const MatchLogActionValue*> order;
    for(const MatchLogActionValue& action : search.actions)
      order.push_back(&action);
    std::stable_partition(order.begin(), order.end(), [&](const MatchLogActionValue* action) { return action->action != search.best; });
    return order;
  }

  const MatchLogActionValue* find(const MatchLogSearch& search, int action)
  {
    for(const MatchLogActionValue& entry : search.actions)
      if(entry.action == action)
        return &entry;
    return nullptr;
  }

  /** A rollout on the field: the action's own step bold, the policy's steps thin, and a ring at the ball's end if ring > 0. */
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
      cv::circle(image, ball, ring, yellow, std::max(1, thin), cv::LINE_AA);
  }

  const double panelText = 0.5; /**< The value panel's font scale at 720 rows. */

  /** The panel's rows: the evaluated actions, then the policy's action where it was not evaluated. */
  std::vector<int> panelRows(const MatchLogSearch& search)
  {
    std::vector<int> rows;
    for(const MatchLogActionValue& action : search.actions)
      rows.push_back(action.action);
    if(search.policyAction >= 0 && !find(search, search.policyAction))
      rows.push_back(search.policyAction);
    return rows;
  }

  std::string panelTitle(const MatchLogSearch& search)
  {
    char line[96];
    std::snprintf(line, sizeof(line), "MCSDA search, iteration %d: V(s,a) of K=%zu rollouts", search.iteration, search.actions.front().rollouts.size());
    return line;
  }

  /** What a row says right of its bar: the value and whether it is the best and the policy's action. */
  std::string rowText(const MatchLogSearch& search, int action)
  {
    const MatchLogActionValue* evaluated = find(search, action);
    if(!evaluated)
      return "not feasible  policy";
    char line[96];
    std::snprintf(line, sizeof(line), "%.3f%s%s", evaluated->value, action == search.best ? "  best" : "", action == search.policyAction ? "  policy" : "");
    return line;
  }

  /** Where a row's value text starts, from the panel's left edge, at scale 1. */
  constexpr double barLeft = 140.0, barLength = 130.0, valueLeft = barLeft + 138.0;

  /** The value panel's width at scale 1: 420, or what its widest text needs. */
  double panelWidth(const MatchLogSearch& search)
  {
    const auto width = [](const std::string& text) {
      int baseline = 0;
      return cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, panelText, 1, &baseline).width;
    };
    double widest = 10.0 + width(panelTitle(search));
    for(const int action : panelRows(search))
      widest = std::max(widest, (find(search, action) ? valueLeft : barLeft) + width(rowText(search, action)));
    return std::max(420.0, widest + 12.0);
  }

  /** The panel of V(s, a): a row per action with a bar scaled between the lowest and highest value, the policy's action listed even where it was not evaluated. */
  void drawValues(cv::Mat& image, const cv::Rect& box, const MatchLogSearch& search, double scale)
  {
    const auto px = [&](double value) { return pixels(value, scale); };
    ReplayOverlay::shade(image, box);
    float low = search.actions.front().value, high = low;
    for(const MatchLogActionValue& action : search.actions)
    {
      low = std::min(low, action.value);
      high = std::max(high, action.value);
    }
    const double text = panelText * scale;
    const int stroke = px(1.2), row = px(26);
    cv::putText(image, panelTitle(search), cv::Point(box.x + px(10), box.y + px(22)), cv::FONT_HERSHEY_SIMPLEX, text, white, stroke, cv::LINE_AA);
    const std::vector<int> rows = panelRows(search);
    for(std::size_t r = 0; r < rows.size(); ++r)
    {
      const int action = rows[r], y = box.y + px(34) + row * static_cast<int>(r), bar = box.x + px(barLeft);
      const MatchLogActionValue* evaluated = find(search, action);
      const cv::Scalar colour = SearchOverlay::actionColor(action);
      cv::rectangle(image, cv::Rect(box.x + px(10), y + px(5), px(14), row - px(10)), colour, cv::FILLED);
      cv::putText(image, SearchOverlay::actionName(action), cv::Point(box.x + px(32), y + row - px(8)), cv::FONT_HERSHEY_SIMPLEX, text, white, stroke, cv::LINE_AA);
      if(evaluated)
      {
        const float fraction = high > low ? 0.15f + 0.85f * (evaluated->value - low) / (high - low) : 1.f;
        cv::rectangle(image, cv::Rect(bar, y + px(6), std::max(1, static_cast<int>(std::lround(px(barLength) * fraction))), row - px(12)), colour, cv::FILLED);
      }
      cv::putText(image, rowText(search, action), cv::Point(evaluated ? box.x + px(valueLeft) : bar, y + row - px(8)), cv::FONT_HERSHEY_SIMPLEX, text, action == search.best ? highlight : white,
        stroke, cv::LINE_AA);
    }
  }

  /**
   * A top-down close-up of the learner's rollout paths, x to the right (a decision period's walk
   * is a few centimetres, too little to see on the field): every action's paths in its colour,
   * the first step bold, an arrow towards where the best action's rollouts left the ball, a
   * scale bar of a round length and the direction of +x.
   */
  void drawCloseUp(cv::Mat& image, const cv::Rect& box, const MatchLogSearch& search, double scale)
  {
    const auto px = [&](double value) { return pixels(value, scale); };
    const double textScale = 0.42 * scale;
    ReplayOverlay::shade(image, box);
    const MatchLogPoint& start = search.actions.front().rollouts.front().learner.front();
    float reach = 150.f; // mm from the start shown at least
    for(const MatchLogActionValue& action : search.actions)
      for(const MatchLogRollout& rollout : action.rollouts)
        for(const MatchLogPoint& point : rollout.learner)
          reach = std::max({reach, std::abs(point.x - start.x), std::abs(point.y - start.y)});
    const double half = box.width / 2.0 - 12.0 * scale, pixelsPerMm = half / (reach * 1.1);
    const cv::Point2d centre(box.width / 2.0, box.height / 2.0); // in the box
    const auto toBox = [&](const MatchLogPoint& point) {
      return cv::Point(static_cast<int>(std::lround(centre.x + (point.x - start.x) * pixelsPerMm)), static_cast<int>(std::lround(centre.y - (point.y - start.y) * pixelsPerMm)));
    };
    cv::Mat inside = image(box); // drawing into it clips to the box

    const MatchLogActionValue& best = *find(search, search.best);
    cv::Point2d ball(0.0, 0.0);
    for(const MatchLogRollout& rollout : best.rollouts)
      ball += cv::Point2d(rollout.ball.back().x - start.x, rollout.ball.back().y - start.y) / static_cast<double>(best.rollouts.size());
    const double distance = std::hypot(ball.x, ball.y);
    if(distance > 1.0)
    {
      const cv::Point2d direction(ball.x / distance, -ball.y / distance);
      cv::arrowedLine(inside, centre + direction * (half * 0.6), centre + direction * std::min(half * 0.95, distance * pixelsPerMm), yellow, px(2), cv::LINE_AA, 0, 0.3);
      char text[32];
      std::snprintf(text, sizeof(text), "ball %.1f m", distance / 1000.0);
      cv::putText(inside, text, cv::Point(px(8), box.height - px(8)), cv::FONT_HERSHEY_SIMPLEX, textScale, yellow, px(1), cv::LINE_AA);
    }
    for(const MatchLogActionValue* action : drawingOrder(search))
      for(const MatchLogRollout& rollout : action->rollouts)
        for(std::size_t p = 1; p < rollout.learner.size(); ++p)
          cv::line(inside, toBox(rollout.learner[p - 1]), toBox(rollout.learner[p]), SearchOverlay::actionColor(action->action),
            px(p > 1 ? 1.0 : action == &best ? 3.0
                                             : 2.0),
            cv::LINE_AA);
    cv::circle(inside, cv::Point(static_cast<int>(centre.x), static_cast<int>(centre.y)), px(5), white, cv::FILLED, cv::LINE_AA);

    const double barMm = reach > 400.f ? 200.0 : reach > 200.f ? 100.0
                                                               : 50.0;
    const int barLength = static_cast<int>(std::lround(barMm * pixelsPerMm)), barRight = box.width - px(8), barY = box.height - px(24);
    cv::line(inside, cv::Point(barRight - barLength, barY), cv::Point(barRight, barY), white, px(2));
    char text[32];
    std::snprintf(text, sizeof(text), "%.0f cm", barMm / 10.0);
    int baseline = 0;
    const int textWidth = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, textScale, px(1), &baseline).width;
    cv::putText(inside, text, cv::Point(barRight - textWidth, barY + px(16)), cv::FONT_HERSHEY_SIMPLEX, textScale, white, px(1), cv::LINE_AA);
    cv::putText(inside, "+x >", cv::Point(px(8), px(18)), cv::FONT_HERSHEY_SIMPLEX, textScale, white, px(1), cv::LINE_AA);
  }
}

bool SearchOverlay::shows(const MatchLogSearch& search, double time)
{
  return search.time <= time && time - search.time <= holdTime;
}

const MatchLogSearch* SearchOverlay::at(const std::vector<MatchLogSearch>& searches, double time)
{
  const MatchLogSearch* current = nullptr;
  for(const MatchLogSearch& search : searches)
    if(search.time <= time && (!current || search.time >= current->time))
      current = &search;
  return current && shows(*current, time) ? current : nullptr;
}

cv::Scalar SearchOverlay::actionColor(int action)
{
  static const cv::Scalar colours[DefenderAction::numOfActions] = {{235, 235, 235}, {255, 170, 40}, {60, 90, 255}, {80, 230, 80}, {255, 80, 220}};
  return action >= 0 && action < static_cast<int>(DefenderAction::numOfActions) ? colours[action] : cv::Scalar(128, 128, 128);
}

const char* SearchOverlay::actionName(int action)
{
  static const char* const names[DefenderAction::numOfActions] = {"stand", "move_up", "move_down", "move_left", "move_right"};
  return action >= 0 && action < static_cast<int>(DefenderAction::numOfActions) ? names[action] : "?";
}

void SearchOverlay::draw(cv::Mat& image, const CameraView& camera, const MatchLogSearch& search)
{
  const double scale = std::max(0.4, image.rows / 720.0);
  const auto px = [&](double value) { return pixels(value, scale); };

  // On the field: the other actions faint, the best action's rollouts on top with the ball's ends.
  for(const MatchLogActionValue* action : drawingOrder(search))
  {
    const bool best = action->action == search.best;
    const cv::Scalar colour = best ? actionColor(action->action) : actionColor(action->action) * 0.75;
    for(const MatchLogRollout& rollout : action->rollouts)
      drawRollout(image, camera, rollout, colour, best ? px(4) : px(2), best ? px(2) : px(1), best ? px(6) : 0);
  }

  // The values panel and the close-up beside it, bottom left, or bottom right where they would hide
  // the learner; as large as 720 rows make them, smaller where the frame is narrower, none below a
  // quarter of that size (the text would not be legible).
  const int rows = static_cast<int>(panelRows(search).size());
  const double valuesWidth = panelWidth(search), valuesHeight = 34.0 + 26.0 * rows, zoomSize = std::max(valuesHeight, 170.0);
  const double panelScale = std::min({image.rows / 720.0, image.cols / (16.0 + valuesWidth + 8.0 + zoomSize + 16.0), image.rows / (16.0 + zoomSize + 16.0)});
  if(panelScale < 0.25)
    return;
  const auto pp = [&](double value) { return pixels(value, panelScale); };
  const int width = pp(valuesWidth), height = pp(34) + pp(26) * rows, zoom = std::max(height, pp(170));
  const int margin = pp(16), top = image.rows - margin - zoom, total = width + pp(8) + zoom;
  int left = margin;
  cv::Point learner;
  if(toPixel(camera, search.actions.front().rollouts.front().learner.front(), learner) && cv::Rect(left - px(40), top - px(60), total + px(80), zoom + px(100)).contains(learner))
    left = image.cols - margin - total;
  drawValues(image, cv::Rect(left, top + zoom - height, width, height), search, panelScale);
  drawCloseUp(image, cv::Rect(left + width + pp(8), top, zoom, zoom), search, panelScale);
}
