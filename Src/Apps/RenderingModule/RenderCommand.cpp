/**
 * @file Apps/RenderingModule/RenderCommand.cpp
 *
 * mcsda render LOG: renders a match log off-screen (OSMesa) into an H.264 MP4 replay with the
 * overlay, or one frame into a PNG. Part of the rendering module: RenderingLibrary registers the
 * command and takes its options from here.
 */

#include "RenderCommand.h"
#include "Apps/Commands/CommonOptions.h"
#include "Apps/Commands/Interruption.h"
#include "Apps/Commands/LogRoots.h"
#include "Apps/Commands/Progress.h"
#include "Apps/Commands/Results.h"
#include "Learning/SearchLog/SearchLog.h"
#include "Platform/File.h"
#include "Rendering/ReplayRenderer.h"
#include "Rendering/SearchOverlay.h"
#include "Rendering/VideoEncoder.h"
#include "Simulation/Match/MatchLogPaths.h"
#include "Simulation/Match/MatchLogReader.h"
#include "Simulation/Scene/SceneLoader.h"
#include "Simulation/World/SimModel.h"
#include <opencv2/imgcodecs.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

namespace
{
  const char* const description =
    "Renders a match log (mcsda match --log) off-screen with OSMesa into an H.264 MP4 replay (plays in a\n"
    "browser's video element): the SimRobot scene as SimRobot lights it, posed from every log frame,\n"
    "with an overlay of both teams' colours and score, the game clock and state, each player's number\n"
    "and each MCSDA defender's current action as an arrow. Where the log holds the Monte Carlo searches\n"
    "of MCSDA decisions (roll-ins recorded by mcsda train --log, matches by mcsda match --search), each\n"
    "is shown for 2 s as in the paper's Fig. 2: every rollout's path per action, the ball at its end,\n"
    "and a panel of V(s,a) marking the best action and the policy's. Rendering and encoding run at the\n"
    "same time. Ctrl-C or SIGTERM stops and leaves no video behind (exit code 130 or 143).\n";

  struct Options
  {
    std::string log, out, scene, config;
    ReplayRenderer::Options picture;
    VideoEncoding encoding;
    double fps = 30.0, from = -1.0, to = -1.0, png = -1.0, speed = 1.0;
    bool quiet = false, searchesOnly = false;
  };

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

  std::string progressLine(int done, int total, double seconds)
  {
    const double fraction = total ? static_cast<double>(done) / total : 1.0;
    const double eta = done ? seconds / done * (total - done) : 0.0;
    const int bar = static_cast<int>(fraction * 30.0);
    return Figures::format("[%-30s] %3d%%  frame %d/%d  %.1f fps  ETA %.0f s", std::string(static_cast<std::size_t>(bar), '#').c_str(), static_cast<int>(fraction * 100.0), done, total,
      seconds > 0.0 ? done / seconds : 0.0, eta);
  }

  int still(const Options& options, const MatchLog& log, const std::vector<MatchLogSearch>& searches, ReplayRenderer& renderer)
  {
    const double time = options.png * 1000.0, first = log.frames.front().time, last = log.frames.back().time;
    if(time < first || time > last)
    {
      std::cerr << "mcsda render: --png " << Figures::format("%g", options.png) << ": must be within the log's " << Figures::count(static_cast<long long>(log.frames.size()), "frame", "frames")
                << ", " << Figures::format("%.3f", first / 1000.0) << " s to " << Figures::format("%.3f", last / 1000.0) << " s\n";
      return CommandLine::badInput;
    }
    const cv::Mat& image = renderer.render(frameAt(log.frames, time), 0.f, SearchOverlay::at(searches, time));
    std::vector<unsigned char> png;
    if(!cv::imencode(".png", image, png))
      throw std::runtime_error(options.out + ": cannot encode the image as PNG");
    File::writeAtomically(options.out, std::string(png.begin(), png.end()));
    std::cout << "wrote " << options.out << " (" << options.picture.width << "x" << options.picture.height << ", " << options.picture.camera << " camera, t = " << Figures::seconds(options.png)
              << ")\n";
    return CommandLine::done;
  }

  int video(const Options& options, const MatchLog& log, const std::vector<MatchLogSearch>& searches, ReplayRenderer& renderer)
  {
    double start = log.frames.front().time, end = log.frames.back().time;
    if(options.searchesOnly)
    {
      const auto [earliest, latest] = std::minmax_element(searches.begin(), searches.end(), [](const MatchLogSearch& a, const MatchLogSearch& b) { return a.time < b.time; });
      start = std::max(start, earliest->time - 2000.0);
      end = std::min(end, latest->time + static_cast<double>(SearchOverlay::holdTime));
    }
    if(options.from >= 0.0)
      start = std::max(start, options.from * 1000.0);
    if(options.to >= 0.0)
      end = std::min(end, options.to * 1000.0);
    if(end < start)
      throw std::runtime_error("the time span to render is empty (--from after --to or after the end of the log or its searches)");
    const double step = 1000.0 / options.fps * options.speed; // match ms per video frame
    const int frames = static_cast<int>(std::floor((end - start) / 1000.0 * options.fps / options.speed + 1e-9)) + 1;
    VideoEncoder encoder(options.out, options.fps, options.picture.width, options.picture.height, options.encoding);
    const Interruption interruption;
    Progress progress(options.quiet);
    const auto began = std::chrono::steady_clock::now();
    for(int f = 0; f < frames; ++f)
    {
      if(interruption.requested())
      {
        encoder.abandon();
        progress.finish();
        std::cerr << "mcsda render: interrupted (" << interruption.signalName() << "); no video written\n";
        return interruption.exitCode();
      }
      const double time = start + f * step;
      encoder.push(renderer.render(frameAt(log.frames, time), f ? static_cast<float>(step / 1000.0) : 0.f, SearchOverlay::at(searches, time)));
      if(f % 10 == 0 || f + 1 == frames)
        progress.show(progressLine(f + 1, frames, std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count()));
    }
    encoder.finish();
    progress.finish();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    std::cout << "wrote " << options.out << ": " << Figures::count(frames, "frame", "frames") << ", " << options.picture.width << "x" << options.picture.height << " at " << options.fps
              << " fps (" << Figures::seconds(frames / options.fps * options.speed) << " of match time from " << Figures::seconds(start / 1000.0);
    if(options.speed != 1.0)
      std::cout << " at speed " << options.speed;
    if(!searches.empty())
      std::cout << ", " << Figures::count(static_cast<long long>(searches.size()), "MCSDA search", "MCSDA searches") << " in the log";
    std::cout << "), " << options.picture.camera << " camera; " << Figures::seconds(seconds) << ", " << Figures::format("%.1f", frames / std::max(seconds, 1e-9)) << " frames/s\n";
    return CommandLine::done;
  }

  int render(const Options& options)
  {
    std::vector<MatchLogSearch> searches;
    const MatchLog log = SearchLog::read(options.log, searches);
    if(log.frames.empty())
    {
      std::cerr << options.log << ": the log has no frames to render\n";
      return CommandLine::badInput;
    }
    if(options.searchesOnly && searches.empty())
    {
      std::cerr << options.log << ": --searches, but the log holds no MCSDA searches (mcsda train --log or mcsda match --search records them)\n";
      return CommandLine::badInput;
    }
    const std::vector<std::string> roots = LogRoots::of(options.log);
    std::string warning;
    const std::string scene = MatchLogPaths::scene(options.log, log.header, roots, options.scene, warning);
    const std::string configDirectory = MatchLogPaths::configDirectory(options.log, log.header, roots, options.config);
    if(!warning.empty())
      std::cerr << "mcsda render: warning: " << warning << "\n";
    const SceneModel sceneModel = SceneLoader::load(scene);
    const SimModel model = SimModel::build(sceneModel, configDirectory);
    const std::string cameraError = ReplayRenderer::cameraError(RenderScene::build(sceneModel), options.picture.camera);
    if(!cameraError.empty())
    {
      std::cerr << "mcsda render: --camera: " << cameraError << "\n";
      return CommandLine::badInput;
    }
    ReplayRenderer renderer(sceneModel, model.field, log.header, options.picture);
    return options.png >= 0.0 ? still(options, log, searches, renderer) : video(options, log, searches, renderer);
  }

  int run(Options options, bool samplesGiven)
  {
    const bool isStill = options.png >= 0.0;
    if(!samplesGiven)
      options.picture.samples = isStill ? 4 : 1;
    if(options.out.empty())
      options.out = isStill ? "replay.png" : "replay.mp4";
    return CommandLine::runLoading("mcsda render", [&] { return render(options); });
  }

  CommandLine::Run declareOptions(CLI::App& app)
  {
    auto options = std::make_shared<Options>();
    CommandLine::describe(app, description);
    app.add_option("LOG", options->log, "the match log")->required();
    app.add_option("--out", options->out, "the video (default replay.mp4, or replay.png with --png; a file is written under a temporary name in the same folder and renamed when complete, a device or FIFO directly; Docs/CommandLine.md)")
      ->type_name("FILE");
    CommonOptions::addPicture(app, options->picture.camera, options->picture.width, options->picture.height);
    app.add_option("--fps", options->fps, "video frames per second")->check(CommonOptions::range(1, 240))->capture_default_str()->type_name("F");
    app.add_option("--from", options->from, "match time in seconds since the start to render from (default: the log's start)")->check(CommonOptions::range(0))->type_name("S");
    app.add_option("--to", options->to, "match time in seconds to render to (default: the log's end)")->check(CommonOptions::range(0))->type_name("S");
    app.add_flag("--searches", options->searchesOnly, "only from 2 s before the log's first search to 2 s after its last (--from and --to still narrow it)");
    app.add_option("--speed", options->speed, "match seconds per video second (0.25 is four times slower)")->check(CommonOptions::range(0.05, 10))->capture_default_str()->type_name("X");
    app.add_option("--png", options->png, "write the single frame at T seconds as a PNG instead")->check(CommonOptions::range(0))->type_name("T");
    CLI::Option* samples = app.add_option("--samples", options->picture.samples, "multisampling (default 1 for videos: 60 frames/s at 1280x720 on 2 cores; 4 for --png; 4 smooths edges at 2.5 times the rendering time)")
                             ->check(CommonOptions::range(1, 16))
                             ->type_name("N");
    CommonOptions::addEncoding(app, options->encoding);
    app.add_flag_callback(
      "--no-overlay", [options] { options->picture.overlay = false; }, "the rendered scene only");
    app.add_option("--scene", options->scene, "the scene (default: the log's, looked for below the log's folders, ./ and the source tree)")->type_name("FILE");
    app.add_option("--config", options->config, "configuration folder for the field dimensions (default: the log's, looked for as the scene)")->type_name("DIR");
    CommonOptions::addQuiet(app, options->quiet);
    return [options, samples](const std::vector<std::string>&) { return run(*options, samples->count() > 0); };
  }
}

CommandLine::Run RenderCommand::declare(CLI::App& app)
{
  return declareOptions(app);
}
