/**
 * @file Rendering/SearchOverlay.h
 *
 * The Monte Carlo search of an MCSDA decision drawn over a replay frame, as the paper's Fig. 2
 * shows it: every rollout of every evaluated action as the learner's path on the ground, the
 * action's own step bold in the action's colour and the steps the policy then took thin, the
 * ball at each rollout's end (the point p_b of the reward) as a yellow ring; the best action's
 * rollouts drawn last and strongest. A panel lists V(s, a) of each action with a bar and marks
 * the best action (the label) and the one the policy chose; beside it a top-down close-up of the
 * learner's paths (a decision period's walk is too short to see on the field).
 */

#pragma once

#include "CameraView.h"
#include "Simulation/Match/MatchLogSearch.h"
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace SearchOverlay
{
  /** How long after its decision a search stays on screen unless the same robot's next one comes first, ms. */
  constexpr std::uint32_t holdTime = 2000;

  /** Whether a search is shown at a match time (ms): from its decision on for holdTime. */
  bool shows(const MatchLogSearch& search, double time);

  /** The search to show at a match time (ms): the latest one at or before it that is still held; nullptr if none. */
  const MatchLogSearch* at(const std::vector<MatchLogSearch>& searches, double time);

  /** The BGR colour of an action (DefenderAction::Action). */
  cv::Scalar actionColor(int action);

  /** The paper's name of an action: stand, move_up, move_down, move_left, move_right. */
  const char* actionName(int action);

  /**
   * Draws the rollouts onto the ground under the camera, and the value panel (as wide as its texts
   * need) and the close-up apart at the bottom left, or right where they would hide the learner:
   * inside the frame at any size, scaled down where it is narrower than 16:9, left out where that
   * would make them smaller than a quarter.
   */
  void draw(cv::Mat& image, const CameraView& camera, const MatchLogSearch& search);
}
