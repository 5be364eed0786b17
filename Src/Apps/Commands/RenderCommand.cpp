/**
 * @file Apps/Commands/RenderCommand.cpp
 *
 * mcsda render LOG: renders a match log off-screen (OSMesa) into an H.264 MP4 replay with the
 * overlay, or one frame into a PNG.
 */

#include "CommandLine.h"
#include "Learning/SearchLog/SearchLog.h"
#include "Rendering/ReplayRenderer.h"
#include "Rendering/SearchOverlay.h"
#include "Rendering/VideoEncoder.h"
#include "Simulation/Match/MatchLogError.h"
#include "Simulation/Match/MatchLogReader.h"
#include "Simulation/Scene/SceneLoader.h"
#include "Simulation/World/SimModel.h"
#include <opencv2/imgcodecs.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <unistd.h>

namespace
{
  const char* const usage =
    "Usage: mcsda render LOG [--out FILE] [--camera broadcast|top|ROBOT] [--size WxH] [--fps F]\n"
    "                    [--from S] [--to S] [--searches] [--speed X] [--png T] [--samples N]\n"
    "                    [--no-overlay] [--scene FILE] [--config DIR] [--quiet]\n\n"
    "Renders a match log (mcsda match --log) off-screen with OSMesa into an H.264 MP4 replay\n"
    "(plays in a browser's video element): the SimRobot scene as SimRobot lights it, posed from\n"
    "every log frame, with an overlay of both teams' colours and score, the game clock and state,\n"
    "each player's number and each MCSDA defender's current action as an arrow. Where the log holds\n"
    "the Monte Carlo searches of MCSDA decisions (roll-ins recorded by mcsda train --log), each is\n"
    "shown for 2 s as in the paper's Fig. 2: every rollout's path per action, the ball at its end,\n"
    "and a panel of V(s,a) marking the best action and the policy's. Rendering and encoding run at\n"
    "the same time; a progress line shows frames done and the ETA.\n"
    "  --out FILE       the video (default replay.mp4; written under a temporary name in the same\n"
    "                   folder and renamed when complete)\n"
    "  --camera C       broadcast (default: from the side, following the ball), top (orthographic,\n"
    "                   the whole carpet) or a robot's scene name (robot1, robot21, ...): its camera\n"
    "  --size WxH       default 1280x720 (even numbers)    --fps F   default 30\n"
    "  --from S, --to S match time in seconds since the start (default: the whole log)\n"
    "  --searches       only from 2 s before the log's first search to 2 s after its last\n"
    "                   (--from and --to still narrow it)\n"
    "  --speed X        match seconds per video second (default 1; 0.25 is four times slower)\n"
    "  --png T          write the single frame at T seconds as a PNG (default name replay.png)\n"
    "  --samples N      multisampling (default 1 for videos: 60 frames/s at 1280x720 on 2 cores;\n"
    "                   4 for --png; 4 smooths edges at 2.5 times the rendering time)\n"
    "  --no-overlay     the rendered scene only\n"
    "  --scene FILE     the scene (default: the log's)    --config DIR  for its field dimensions\n"
    "Exit code 2 for bad input (a missing or corrupted log, an unknown camera or option), 1 if\n"
    "rendering or writing fails, 130 if interrupted (no video is left behind).\n";

  volatile std::sig_atomic_t interrupted = 0;

  void onInterrupt(int)
  {
    interrupted = 1;
  }

  bool parseSeconds(const std::string& text, double& seconds)
  {
    char* end = nullptr;
    seconds = std::strtod(text.c_str(), &end);
    return !text.empty() && end && *end == 0 && std::isfinite(seconds) && seconds >= 0.0;
  }

  /** The log frame at a time (ms): interpolated between the two around it. */
  MatchLogFrame frameAt(const std::vector<MatchLogFrame>& frames, double time)
  {
    const auto after = std::lower_bound(frames.begin(), frames.end(), time, [](const MatchLogFrame& frame, double t) { return frame.time < t; });
    if(after == frames.begin())
      return frames.front();
    if(after == frames.end())
      return frames.back();
    const MatchLogFrame& a = *(after - 1);
    const MatchLogFrame& b = *after;
    const double span = static_cast<double>(b.time - a.time);
    return ReplayRenderer::interpolate(a, b, span > 0.0 ? static_cast<float>((time - a.time) / span) : 0.f);
  }

  void progress(int done, int total, double seconds, bool tty)
  {
    const double fraction = total ? static_cast<double>(done) / total : 1.0;
    const double eta = done ? seconds / done * (total - done) : 0.0;
    const int bar = static_cast<int>(fraction * 30.0);
    if(tty)
      std::fprintf(stderr, "\r[%-30s] %3d%%  frame %d/%d  %.1f fps  ETA %.0f s ", std::string(static_cast<std::size_t>(bar), '#').c_str(), static_cast<int>(fraction * 100.0),
        done, total, seconds > 0.0 ? done / seconds : 0.0, eta);
    else
      std::fprintf(stderr, "frame %d/%d  %.1f fps  ETA %.0f s\n", done, total, seconds > 0.0 ? done / seconds : 0.0, eta);
    std::fflush(stderr);
  }

  int run(const std::vector<std::string>& arguments)
  {
    if(CommandLine::wantsHelp(arguments))
    {
      std::cout << usage;
      return 0;
    }
    std::string logFile, out, scene, config;
    ReplayRenderer::Options options;
    double fps = 30.0, from = -1.0, to = -1.0, pngTime = -1.0, speed = 1.0;
    bool quiet = false, samplesGiven = false, searchesOnly = false;
    for(std::size_t i = 0; i < arguments.size(); ++i)
    {
      const std::string& option = arguments[i];
      if(option == "--quiet")
      {
        quiet = true;
        continue;
      }
      if(option == "--no-overlay")
      {
        options.overlay = false;
        continue;
      }
      if(option == "--searches")
      {
        searchesOnly = true;
        continue;
      }
      if(option.rfind("--", 0) != 0)
      {
        if(!logFile.empty())
        {
          std::cerr << "mcsda render: more than one log ('" << logFile << "', '" << option << "')\n";
          return CommandLine::badInput;
        }
        logFile = option;
        continue;
      }
      static const char* const withValue[] = {"--out", "--camera", "--size", "--fps", "--from", "--to", "--png", "--samples", "--scene", "--config", "--speed"};
      if(std::find(std::begin(withValue), std::end(withValue), option) == std::end(withValue))
      {
        std::cerr << "mcsda render: unknown option '" << option << "' (see mcsda render --help)\n";
        return CommandLine::badInput;
      }
      if(i + 1 >= arguments.size())
      {
        std::cerr << "mcsda render: '" << option << "' needs a value (see mcsda render --help)\n";
        return CommandLine::badInput;
      }
      const std::string& value = arguments[++i];
      long long number = 0;
      if(option == "--out" && !value.empty())
        out = value;
      else if(option == "--camera" && !value.empty())
        options.camera = value;
      else if(option == "--size" && CommandLine::parseSize(value, options.width, options.height))
        ;
      else if(option == "--fps" && parseSeconds(value, fps) && fps >= 1.0 && fps <= 240.0)
        ;
      else if(option == "--from" && parseSeconds(value, from))
        ;
      else if(option == "--to" && parseSeconds(value, to))
        ;
      else if(option == "--speed" && parseSeconds(value, speed) && speed >= 0.05 && speed <= 10.0)
        ;
      else if(option == "--png" && parseSeconds(value, pngTime))
        ;
      else if(option == "--samples" && CommandLine::parseInteger(value, number) && number >= 1 && number <= 16)
      {
        options.samples = static_cast<int>(number);
        samplesGiven = true;
      }
      else if(option == "--scene" && !value.empty())
        scene = value;
      else if(option == "--config" && !value.empty())
        config = value;
      else
      {
        std::cerr << "mcsda render: bad option '" << option << " " << value << "' (see mcsda render --help)\n";
        return CommandLine::badInput;
      }
    }
    if(logFile.empty())
    {
      std::cerr << "mcsda render: no match log given (see mcsda render --help)\n";
      return CommandLine::badInput;
    }
    const bool still = pngTime >= 0.0;
    if(!samplesGiven)
      options.samples = still ? 4 : 1;
    if(out.empty())
      out = still ? "replay.png" : "replay.mp4";
    if(!still && (options.width % 2 || options.height % 2))
    {
      std::cerr << "mcsda render: the video size must be even for H.264 (--size " << options.width << "x" << options.height << ")\n";
      return CommandLine::badInput;
    }

    MatchLog log;
    std::vector<MatchLogSearch> searches;
    try
    {
      log = SearchLog::read(logFile, searches);
    }
    catch(const MatchLogError& error)
    {
      std::cerr << error.what() << "\n";
      return CommandLine::badInput;
    }
    if(log.frames.empty())
    {
      std::cerr << logFile << ": the log has no frames to render\n";
      return CommandLine::badInput;
    }
    if(searchesOnly && searches.empty())
    {
      std::cerr << logFile << ": --searches, but the log holds no MCSDA searches (mcsda train --log records them)\n";
      return CommandLine::badInput;
    }
    return CommandLine::runLoading("mcsda render", [&]() -> int {
      const std::string configDirectory = CommandLine::configDirectory(config.empty() ? log.header.configDirectory : config);
      const SceneModel sceneModel = SceneLoader::load(scene.empty() ? log.header.scene : scene);
      const SimModel model = SimModel::build(sceneModel, configDirectory);
      const std::string cameraError = ReplayRenderer::cameraError(RenderScene::build(sceneModel), options.camera);
      if(!cameraError.empty())
      {
        std::cerr << "mcsda render: " << cameraError << "\n";
        return CommandLine::badInput;
      }
      ReplayRenderer renderer(sceneModel, model.field, log.header, options);

      const double first = log.frames.front().time, last = log.frames.back().time;
      if(still)
      {
        const double time = std::clamp(pngTime * 1000.0, first, last);
        const cv::Mat& image = renderer.render(frameAt(log.frames, time), 0.f, SearchOverlay::at(searches, time));
        const std::string temporary = out + ".part.png";
        if(!cv::imwrite(temporary, image))
          throw std::runtime_error(out + ": cannot write the image there");
        std::filesystem::rename(temporary, out);
        std::cout << "wrote " << out << " (" << options.width << "x" << options.height << ", " << options.camera << " camera, t = " << pngTime << " s)\n";
        return 0;
      }
      double start = first, end = last;
      if(searchesOnly)
      {
        const auto [earliest, latest] = std::minmax_element(searches.begin(), searches.end(), [](const MatchLogSearch& a, const MatchLogSearch& b) { return a.time < b.time; });
        start = std::max(first, earliest->time - 2000.0);
        end = std::min(last, latest->time + static_cast<double>(SearchOverlay::holdTime));
      }
      if(from >= 0.0)
        start = std::max(start, from * 1000.0);
      if(to >= 0.0)
        end = std::min(end, to * 1000.0);
      if(end < start)
        throw std::runtime_error("the time span to render is empty (--from after --to or after the end of the log or its searches)");
      const double step = 1000.0 / fps * speed; // match ms per video frame
      const int frames = static_cast<int>(std::floor((end - start) / 1000.0 * fps / speed + 1e-9)) + 1;
      VideoEncoder encoder(out, fps, options.width, options.height);
      std::signal(SIGINT, onInterrupt);
      std::signal(SIGTERM, onInterrupt);
      const bool tty = isatty(fileno(stderr));
      const auto began = std::chrono::steady_clock::now();
      int lastReported = -1;
      for(int f = 0; f < frames; ++f)
      {
        if(interrupted)
        {
          encoder.abandon();
          std::cerr << "\nmcsda render: interrupted; no video written\n";
          return 130;
        }
        const double time = start + f * step;
        encoder.push(renderer.render(frameAt(log.frames, time), f ? static_cast<float>(step / 1000.0) : 0.f, SearchOverlay::at(searches, time)));
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
        const int percent = (f + 1) * 10 / frames;
        if(!quiet && ((tty && (f % 10 == 0 || f + 1 == frames)) || (!tty && percent != lastReported)))
        {
          progress(f + 1, frames, seconds, tty);
          lastReported = percent;
        }
      }
      encoder.finish();
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
      if(!quiet && tty)
        std::fprintf(stderr, "\n");
      std::cout << "wrote " << out << ": " << frames << " frames, " << options.width << "x" << options.height << " at " << fps << " fps ("
                << (frames / fps * speed) << " s of match time from " << start / 1000.0 << " s";
      if(speed != 1.0)
        std::cout << " at speed " << speed;
      if(!searches.empty())
        std::cout << ", " << searches.size() << " MCSDA searches in the log";
      std::cout << "), " << options.camera << " camera; " << seconds << " s, "
                << frames / std::max(seconds, 1e-9) << " frames/s\n";
      return 0;
    });
  }
}

MCSDA_COMMAND(render, "render", "render a match log into an H.264 MP4 replay (or a PNG frame) off-screen", usage, run);
