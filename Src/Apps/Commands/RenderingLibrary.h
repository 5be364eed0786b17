/**
 * @file Apps/Commands/RenderingLibrary.h
 *
 * The off-screen rendering (OSMesa, FFmpeg, OpenCV imgcodecs: some 250 shared libraries that
 * take about 0.25 s and 100 MB to load) is a shared module of its own, mcsda-rendering.so beside
 * the program, loaded only by the commands that render (render, match --video): every other
 * command starts without it. A binary that links the rendering ring in (the rendering tests, the
 * benchmarks) is provided with it at start-up instead.
 */

#pragma once

#include "CommandLine.h"
#include "Rendering/VideoEncoding.h"
#include <memory>
#include <string>

class Match;
struct MatchLogSearch;

namespace RenderingLibrary
{
  /** The replay that match --video renders while the match is played, one frame per behaviour frame. */
  class MatchVideo
  {
  public:
    virtual ~MatchVideo() = default;

    /** After a step in which the robots thought: its frame, with the latest search (nullptr if none) while the overlay holds it. */
    virtual void push(const Match& match, const MatchLogSearch* latest) = 0;

    /** Completes the video file (without it, no file is left behind). */
    virtual void finish() = 0;
  };

  struct MatchVideoSettings
  {
    std::string file; /**< The MP4 to write. */
    std::string scene; /**< The scene file rendered. */
    std::string camera;
    int width = 0;
    int height = 0;
    VideoEncoding encoding;
  };

  /** What the rendering ring provides. */
  struct Entries
  {
    /** Declares the options of mcsda render. */
    CommandLine::Run (*declareRender)(CLI::App& app);

    /** The video of a match about to be played (its first frame is the state before the first step); throws std::invalid_argument for an unknown camera. */
    std::unique_ptr<MatchVideo> (*createMatchVideo)(const MatchVideoSettings& settings, const Match& match);
  };

  /** Called once by the rendering ring's static initialiser, linked in or loaded. */
  void provide(const Entries& entries);

  /** The entries, loading the module first if nothing has provided them; throws std::runtime_error naming the module and why it cannot be loaded. */
  const Entries& entries();

  /** Whether the rendering is loaded or linked in (the module is loaded only when needed). */
  bool loaded();
}
