/**
 * @file Apps/Commands/MatchCommand.cpp
 *
 * mcsda match: runs a whole game headless and prints the summary table.
 */

#include "CommandLine.h"
#include "Learning/SearchLog/SearchLog.h"
#include "Learning/SearchLog/SearchSummary.h"
#include "Learning/Training/DecisionSearch.h"
#include "Learning/Training/MCSDAParametersFile.h"
#include "Platform/File.h"
#include "Rendering/ReplayRenderer.h"
#include "Rendering/SearchOverlay.h"
#include "Rendering/VideoEncoder.h"
#include "Simulation/Scene/SceneLoader.h"
#include "Simulation/Match/Match.h"
#include "Simulation/Match/MatchRecorder.h"
#include "Simulation/Match/MatchReport.h"
#include "Simulation/Match/MatchSeries.h"
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

namespace
{
  const char* const usage =
    "Usage: mcsda match [--scene FILE] [--seed N] [--duration S] [--home SCENARIO] [--away SCENARIO]\n"
    "                   [--log FILE] [--json FILE] [--video FILE [--camera C] [--video-size WxH]]\n"
    "                   [--search] [--config DIR]\n"
    "                   [--oracle] [--quiet]\n"
    "                   [--matches N [--threads T]]\n\n"
    "Runs a whole game headless (two halves, referee, both teams' behaviour and simulated\n"
    "perception) and prints the summary table: score, shots, possession, touches and\n"
    "interceptions per team and per player, and each defender's average reward.\n"
    "  --scene FILE       the SimRobot scene (default Config/Scenes/Game5vs5.ros2)\n"
    "  --seed N           the random seed (default 1); the same seed gives the same match\n"
    "  --duration S       playing time of the whole game in seconds, split into two halves\n"
    "                     (default: 2 x halfDuration of Config/Simulation/referee.cfg = 1200)\n"
    "  --home SCENARIO    the first team's scenario, Config/Scenarios/SCENARIO (default Default)\n"
    "  --away SCENARIO    the second team's scenario (default Default)\n"
    "  --log FILE         write the match log (written as FILE.part, renamed when complete)\n"
    "  --json FILE        write the statistics as JSON (atomically)\n"
    "  --video FILE       render the match while it is played into an H.264 MP4 replay (as\n"
    "                     mcsda render does, one video frame per behaviour frame)\n"
    "  --camera C         its camera: broadcast (default), top or a robot's scene name\n"
    "  --video-size WxH   default 1280x720 (even numbers)\n"
    "  --search           evaluate every decision of an MCSDA defender as the trainer does (each\n"
    "                     feasible action by K rollouts of H steps, Config/Learning/mcsda.cfg) and\n"
    "                     put the searches into the log and the video; the match stays the same\n"
    "  --config DIR       configuration folder (default ./Config, else the source tree's)\n"
    "  --oracle           ground-truth perception for every robot\n"
    "  --quiet            no progress line on stderr\n"
    "  --matches N        play N matches with the seeds N, N+1, ... (from --seed) and print one line\n"
    "                     per match and the totals per team and player (no --log, --json)\n"
    "  --threads T        matches played at once (default 2); results do not depend on it\n"
    "Exit code 0; 2 for bad input (with file:line messages); 130 when interrupted (Ctrl-C:\n"
    "nothing is written).\n";

  volatile std::sig_atomic_t interrupted = 0;

  void onInterrupt(int)
  {
    interrupted = 1;
  }

  void printProgress(const Match& match, double seconds)
  {
    const SimGameState& game = match.state().game;
    const int half = match.model().referee.halfDuration;
    const int played = (game.firstHalf ? 0 : half) + (half - game.timeRemaining);
    const double fraction = half > 0 ? static_cast<double>(played) / (2.0 * half) : 1.0;
    const int bar = static_cast<int>(fraction * 30.0);
    std::fprintf(stderr, "\r[%-30s] %3d%%  %2d:%02d played  score %d:%d  %.1f s", std::string(static_cast<std::size_t>(std::max(0, bar)), '#').c_str(),
      static_cast<int>(fraction * 100.0), played / 60000, played / 1000 % 60, game.score[0], game.score[1], seconds);
    std::fflush(stderr);
  }

  int run(const std::vector<std::string>& arguments)
  {
    if(CommandLine::wantsHelp(arguments))
    {
      std::cout << usage;
      return 0;
    }
    MatchSetup setup;
    std::string config, logFile, jsonFile, videoFile, camera = "broadcast";
    int videoWidth = 1280, videoHeight = 720;
    bool quiet = false, search = false;
    long long duration = -1, matches = 1, threads = 2;
    for(std::size_t i = 0; i < arguments.size(); ++i)
    {
      const std::string& option = arguments[i];
      if(option == "--quiet")
      {
        quiet = true;
        continue;
      }
      if(option == "--oracle")
      {
        setup.oracle = 1;
        continue;
      }
      if(option == "--search")
      {
        search = true;
        continue;
      }
      static const char* const withValue[] = {"--scene", "--seed", "--duration", "--matches", "--threads", "--home", "--away", "--log", "--json", "--video", "--camera", "--video-size", "--config"};
      if(std::find(std::begin(withValue), std::end(withValue), option) == std::end(withValue))
      {
        std::cerr << "mcsda match: unknown option '" << option << "' (see mcsda match --help)\n";
        return CommandLine::badInput;
      }
      if(i + 1 >= arguments.size())
      {
        std::cerr << "mcsda match: '" << option << "' needs a value (see mcsda match --help)\n";
        return CommandLine::badInput;
      }
      const std::string& value = arguments[++i];
      long long number = 0;
      if(option == "--scene")
        setup.scene = value;
      else if(option == "--seed" && CommandLine::parseInteger(value, number) && number >= 0)
        setup.seed = static_cast<std::uint64_t>(number);
      else if(option == "--duration" && CommandLine::parseInteger(value, number) && number > 0 && number <= 24 * 3600)
        duration = number;
      else if(option == "--matches" && CommandLine::parseInteger(value, number) && number >= 1 && number <= 100000)
        matches = number;
      else if(option == "--threads" && CommandLine::parseInteger(value, number) && number >= 1 && number <= 64)
        threads = number;
      else if(option == "--home" && !value.empty())
        setup.scenarios[0] = value;
      else if(option == "--away" && !value.empty())
        setup.scenarios[1] = value;
      else if(option == "--log" && !value.empty())
        logFile = value;
      else if(option == "--json" && !value.empty())
        jsonFile = value;
      else if(option == "--video" && !value.empty())
        videoFile = value;
      else if(option == "--camera" && !value.empty())
        camera = value;
      else if(option == "--video-size" && CommandLine::parseSize(value, videoWidth, videoHeight) && videoWidth % 2 == 0 && videoHeight % 2 == 0)
        ;
      else if(option == "--config" && !value.empty())
        config = value;
      else
      {
        std::cerr << "mcsda match: bad option '" << option << " " << value << "' (see mcsda match --help)\n";
        return CommandLine::badInput;
      }
    }
    setup.configDirectory = CommandLine::configDirectory(config);
    if(setup.scene.empty())
      setup.scene = setup.configDirectory + "/Scenes/Game5vs5.ros2";
    if(duration > 0)
      setup.halfDuration = static_cast<int>(duration * 1000 / 2);
    const std::string missing = CommandLine::missingScenario(setup.configDirectory, {setup.scenarios[0], setup.scenarios[1]});
    if(!missing.empty())
    {
      std::cerr << "mcsda match: no scenario '" << missing << "' in " << setup.configDirectory << "/Scenarios\n";
      return CommandLine::badInput;
    }
    if(matches > 1 && (!logFile.empty() || !jsonFile.empty() || !videoFile.empty() || search))
    {
      std::cerr << "mcsda match: --log, --json, --video and --search are for a single match, not with --matches\n";
      return CommandLine::badInput;
    }
    if(search && logFile.empty() && videoFile.empty())
    {
      std::cerr << "mcsda match: --search needs --log or --video to put the searches into\n";
      return CommandLine::badInput;
    }
    return CommandLine::runLoading("mcsda match", [&]() -> int {
      if(matches > 1)
      {
        std::vector<std::uint64_t> seeds;
        for(long long i = 0; i < matches; ++i)
          seeds.push_back(setup.seed + static_cast<std::uint64_t>(i));
        const auto start = std::chrono::steady_clock::now();
        const std::vector<MatchResult> results = MatchSeries::play(setup, seeds, static_cast<int>(threads), [&](const MatchResult& result, std::size_t done) {
          if(!quiet)
            std::fprintf(stderr, "\rmatch %zu of %lld done (seed %llu: %d : %d)", done, matches, static_cast<unsigned long long>(result.seed), result.score[0], result.score[1]);
        });
        if(!quiet)
          std::fprintf(stderr, "\n");
        std::cout << MatchSeries::table(setup, results) << "\n"
                  << matches << " matches in " << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
                  << " s wall on " << threads << " threads\n";
        return 0;
      }
      const auto start = std::chrono::steady_clock::now();
      Match match(setup);
      std::unique_ptr<MatchRecorder> recorder;
      if(!logFile.empty())
      {
        std::string commandLine = "mcsda match";
        for(const std::string& argument : arguments)
          commandLine += " " + argument;
        recorder = std::make_unique<MatchRecorder>(logFile, match, commandLine);
      }
      // The replay: each behaviour frame, as the log records it, rendered and queued for the encoder.
      MatchLogHeader videoHeader;
      std::unique_ptr<ReplayRenderer> renderer;
      std::unique_ptr<VideoEncoder> encoder;
      if(!videoFile.empty())
      {
        videoHeader = MatchRecorder::header(match, "mcsda match --video");
        const SceneModel scene = SceneLoader::load(setup.scene);
        const std::string cameraError = ReplayRenderer::cameraError(RenderScene::build(scene), camera);
        if(!cameraError.empty())
        {
          std::cerr << "mcsda match: " << cameraError << "\n";
          return CommandLine::badInput;
        }
        ReplayRenderer::Options options;
        options.camera = camera;
        options.width = videoWidth;
        options.height = videoHeight;
        renderer = std::make_unique<ReplayRenderer>(scene, match.model().field, videoHeader, options);
        encoder = std::make_unique<VideoEncoder>(videoFile, match.model().match.behaviorRate, options.width, options.height);
        encoder->push(renderer->render(MatchRecorder::frame(match), 0.f)); // the state before the first step, as the log's first frame
      }
      std::unique_ptr<DecisionSearch> searcher;
      std::optional<MatchLogSearch> latest; // for the video
      SearchSummary searches;
      if(search)
      {
        const std::string file = setup.configDirectory + "/Learning/mcsda.cfg";
        MCSDAParameters parameters;
        if(!readMCSDAParameters(setup.configDirectory, file, parameters))
        {
          std::cerr << file << ": cannot read the search parameters\n";
          return CommandLine::badInput;
        }
        searcher = std::make_unique<DecisionSearch>(match, parameters);
      }
      interrupted = 0;
      const auto previous = std::signal(SIGINT, onInterrupt);
      unsigned nextProgress = 0;
      for(bool goesOn = true; goesOn && !interrupted;)
      {
        goesOn = match.step();
        if(recorder)
          recorder->record(match);
        if(searcher)
          for(const MatchLogSearch& decision : searcher->searchLastStep(match))
          {
            searches.add(decision);
            if(recorder)
              SearchLog::write(recorder->log(), decision);
            latest = decision;
          }
        if(encoder && match.thoughtInLastStep())
          encoder->push(renderer->render(MatchRecorder::frame(match), 1.f / static_cast<float>(match.model().match.behaviorRate), latest && SearchOverlay::shows(*latest, match.state().time) ? &*latest : nullptr));
        if(!quiet && match.state().time >= nextProgress)
        {
          nextProgress = match.state().time + 30000;
          printProgress(match, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        }
      }
      std::signal(SIGINT, previous);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if(!quiet)
      {
        printProgress(match, seconds);
        std::fprintf(stderr, "\n");
      }
      if(interrupted)
      {
        recorder.reset(); // removes the unfinished log
        encoder.reset(); // and the unfinished video
        std::cerr << "mcsda match: interrupted at " << match.state().time / 1000 << " s of match time; nothing written\n";
        return 130;
      }
      if(recorder)
        recorder->close(match);
      if(encoder)
        encoder->finish();
      std::cout << MatchReport::table(match);
      if(searcher)
        std::printf("\nMCSDA searches: %zu decisions; the policy chose the search's best action in %zu (%.1f %%)\n", searches.decisions, searches.followed,
          100.0 * searches.followedShare());
      std::cout << "\nsimulated " << match.state().time / 1000.0 << " s in " << seconds << " s wall (" << match.state().time / 1000.0 / std::max(seconds, 1e-9)
                << "x real time)\n";
      if(!jsonFile.empty())
        File::writeAtomically(jsonFile, MatchReport::json(match));
      return 0;
    });
  }
}

MCSDA_COMMAND(match, "match", "run a headless simulated match and print its statistics", usage, run);
