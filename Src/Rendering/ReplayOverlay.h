/**
 * @file Rendering/ReplayOverlay.h
 *
 * What is drawn over a rendered frame of a replay (OpenCV imgproc): a scoreboard with both
 * teams' colours and score, the half, game clock, game state and set play; each player's number
 * in its team's colour above its head; the current action of each MCSDA defender as an arrow on
 * the ground (a ring for stand); and, where given, the Monte Carlo search of its current
 * decision (SearchOverlay, as in the paper's Fig. 2).
 */

#pragma once

#include "CameraView.h"
#include "Simulation/Match/MatchLogData.h"
#include "Simulation/Match/MatchLogSearch.h"
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace ReplayOverlay
{
  /** The BGR colour of a SimRobot team colour name (red, blue, yellow, black, white, green, orange, purple, brown, gray); gray if unknown. */
  cv::Scalar teamColor(const std::string& name);

  /**
   * Draws the overlay of a log frame onto image (BGR, as the camera sees it).
   * @param teamColors The two teams' colour names.
   * @param search The search of the current MCSDA decision to show, if any.
   */
  void draw(cv::Mat& image, const CameraView& camera, const MatchLogHeader& header, const MatchLogFrame& frame, const std::string teamColors[2],
    const MatchLogSearch* search = nullptr);

  /** Darkens a rectangle of the image (clipped to it) as the background of a panel. */
  void shade(cv::Mat& image, const cv::Rect& rectangle);

  /** "1st half 07:23" style clock text of a frame. */
  std::string clock(const MatchLogFrame& frame);

  /** "PLAYING", "SET", ..., with the set play ("PLAYING, corner kick"). */
  std::string state(const MatchLogFrame& frame);
}
