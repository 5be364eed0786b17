/**
 * @file Rendering/ReplayRenderer.h
 *
 * Renders the frames of a match log as a replay: the scene posed from each (interpolated) log
 * frame, seen by the chosen camera, with the overlay. Owns the off-screen context, so it is used
 * on one thread.
 */

#pragma once

#include "CameraView.h"
#include "OffscreenContext.h"
#include "RenderScene.h"
#include "SceneRenderer.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Simulation/Match/MatchLogData.h"
#include "Simulation/Match/MatchLogSearch.h"
#include <memory>
#include <string>

class ReplayRenderer
{
public:
  struct Options
  {
    std::string camera = "broadcast"; /**< broadcast, top, or a robot's scene name (robot1, robot21, ...): its first Camera. */
    int width = 1280;
    int height = 720;
    int samples = 1; /**< Multisampling (1: none; 4 smooths edges at 2.5 times the rendering time). */
    bool overlay = true;
  };

  /** Throws std::runtime_error for an unknown camera or a context that cannot be created. */
  ReplayRenderer(const SceneModel& sceneModel, const FieldDimensions& field, const MatchLogHeader& header, const Options& options);

  /**
   * The composed image of a frame (valid until the next call); dt: match seconds since the previous frame rendered (moves the broadcast camera);
   * search: an MCSDA decision's search to show in the overlay. A ball or robot pose that is not
   * finite (a log the reader would refuse, or a frame made by hand) is not shown: the last finite
   * one of the frames rendered before stands in for it, so the camera keeps its previous state.
   */
  const cv::Mat& render(const MatchLogFrame& frame, float dt, const MatchLogSearch* search = nullptr);

  /** The camera of the last frame rendered. */
  const CameraView& camera() const { return lastCamera; }

  const RenderScene& scene() const { return renderScene; }

  /** The state between two frames, t in [0, 1]: positions, headings (the short way round) and the ball interpolated; the rest from the nearer one. */
  static MatchLogFrame interpolate(const MatchLogFrame& a, const MatchLogFrame& b, float t);

  /** Why a camera name does not work for this scene (broadcast, top, or a robot of the scene with a camera), empty if it does. */
  static std::string cameraError(const RenderScene& scene, const std::string& camera);

private:
  CameraView cameraFor(const MatchLogFrame& frame, float dt);

  /** The frame with each non-finite ball position or robot pose replaced by the last finite one (and those remembered). */
  MatchLogFrame finite(const MatchLogFrame& frame);

  const FieldDimensions& field;
  const MatchLogHeader& header;
  Options options;
  RenderScene renderScene;
  std::unique_ptr<OffscreenContext> context;
  std::unique_ptr<SceneRenderer> renderer;
  BroadcastCamera broadcast;
  int cameraRobot = -1; /**< In renderScene.robots. */
  int cameraLogRobot = -1; /**< In the log's robots. */
  std::string teamColors[2];
  CameraView lastCamera;
  MatchLogFrame lastFinite; /**< The last finite ball position and robot poses rendered. */
};
