/**
 * @file Apps/Commands/CommonOptions.cpp
 */

#include "CommonOptions.h"
#include "Platform/File.h"
#include "Scenarios.h"
#include "Learning/Evaluation/SeedRegistry.h"
#include "Tools/Messages.h"
#include "Tools/Streams/SimpleMap.h"
#include "Simulation/Match/Match.h"
#include "Rendering/VideoEncoding.h"
#include <iostream>
#include <cmath>
#include <cstdio>

namespace
{
  std::string number(double value)
  {
    char text[32];
    std::snprintf(text, sizeof(text), value == std::floor(value) && std::abs(value) < 1e15 ? "%.0f" : "%g", value);
    return text;
  }

  /** The sides of a picture: even (H.264 needs it, and a PNG is one of a video's frames), in [minSide, maxSide]. */
  constexpr int minSide = 16, maxSide = 8192;

  bool isSide(int side)
  {
    return side >= minSide && side <= maxSide && side % 2 == 0;
  }

  const std::string sideRule = "each side even and in [" + std::to_string(minSide) + ", " + std::to_string(maxSide) + "]";

  /** Parses "WxH" with W and H sides (isSide). */
  bool parseSize(const std::string& text, int& width, int& height)
  {
    int w = 0, h = 0;
    char end = 0;
    if(std::sscanf(text.c_str(), "%dx%d%c", &w, &h, &end) != 2 || !isSide(w) || !isSide(h))
      return false;
    width = w;
    height = h;
    return true;
  }
}

CLI::Validator CommonOptions::range(double min, double max)
{
  const std::string description = std::isinf(max) ? ">= " + number(min) : "in [" + number(min) + ", " + number(max) + "]";
  return CLI::Validator(
    [min, max, description](std::string& input) {
      double value = 0.0;
      if(!CLI::detail::lexical_cast(input, value) || !(value >= min && value <= max))
        return input + " is not " + description;
      return std::string();
    },
    description);
}

CLI::Validator CommonOptions::accepts(std::function<bool(const std::string&)> accepted, const std::string& what)
{
  return CLI::Validator([accepted, what](std::string& text) { return accepted(text) ? std::string() : text + " is not " + what; }, "");
}

void CommonOptions::addConfig(CLI::App& app, std::string& directory)
{
  app.add_option("--config", directory, "configuration folder (default ./Config, else the source tree's)")->type_name("DIR");
}

std::string CommonOptions::configDirectory(const std::string& given)
{
  if(!given.empty())
    return given;
  if(File::exists("Config/settings.cfg"))
    return "Config";
  return std::string(MCSDA_SOURCE_DIR) + "/Config";
}

void CommonOptions::addScene(CLI::App& app, std::string& scene)
{
  app.add_option("--scene", scene, "the SimRobot scene (default CONFIG/Scenes/Game5vs5.ros2)")->type_name("FILE");
}

std::string CommonOptions::sceneFile(const std::string& given, const std::string& configDirectory)
{
  return given.empty() ? configDirectory + "/Scenes/Game5vs5.ros2" : given;
}

void CommonOptions::addSeed(CLI::App& app, std::uint64_t& seed)
{
  app.add_option("--seed", seed, "the random seed; the same seed and inputs give the same results")->check(range(0))->capture_default_str()->type_name("N");
}

void CommonOptions::addThreads(CLI::App& app, int& threads)
{
  app.add_option("--threads", threads, "threads at once; the results do not depend on it")->check(range(1, 64))->capture_default_str()->type_name("T");
}

void CommonOptions::addQuiet(CLI::App& app, bool& quiet)
{
  app.add_flag("--quiet", quiet, "no progress line (it is drawn only on a terminal anyway)");
}

void CommonOptions::addJson(CLI::App& app, std::string& file)
{
  app.add_option("--json", file, "also write the results as JSON (atomically; schema in Docs/Schemas); - writes them to stdout instead of the text")->type_name("FILE");
}

void CommonOptions::addTeams(CLI::App& app, std::array<std::string, 2>& scenarios)
{
  app.add_option("--learner", scenarios[0], "team 1's scenario, CONFIG/Scenarios/SCENARIO (mcsda scenarios lists them)")->capture_default_str()->type_name("SCENARIO");
  app.add_option("--opponent", scenarios[1], "team 2's scenario")->capture_default_str()->type_name("SCENARIO");
}

void CommonOptions::addMatchSetup(CLI::App& app, MatchSetup& setup)
{
  addTeams(app, setup.scenarios);
  app.add_option_function<int>(
       "--duration", [&setup](int seconds) { setup.halfDuration = seconds * 1000 / 2; },
       "playing time of a match in seconds, split into two halves (default: 2 x halfDuration of CONFIG/Simulation/referee.cfg)")
    ->check(range(1, 24 * 3600))
    ->type_name("S");
  app.add_flag_callback(
    "--oracle", [&setup] { setup.oracle = 1; }, "ground-truth perception for every robot");
}

CLI::Option* CommonOptions::addMatches(CLI::App& app, int& matches)
{
  return app.add_option("--matches", matches, "matches, played with the seeds S, S+1, ... (S from --seed)")->check(range(1, 100000))->capture_default_str()->type_name("N");
}

void CommonOptions::addPicture(CLI::App& app, std::string& camera, int& width, int& height)
{
  app.add_option("--camera", camera, "broadcast (from the side, following the ball), top (orthographic, the whole carpet) or a robot's scene name (robot1, robot21, ...): its camera")
    ->capture_default_str()
    ->type_name("C");
  app.add_option_function<std::string>(
       "--size", [&width, &height](const std::string& text) { parseSize(text, width, height); }, "picture size, " + sideRule + " (default " + std::to_string(width) + "x" + std::to_string(height) + ")")
    ->check(accepts([](const std::string& text) {
      int w = 0, h = 0;
      return parseSize(text, w, h);
    },
      "WxH with " + sideRule))
    ->type_name("WxH");
}

std::vector<CLI::Option*> CommonOptions::addEncoding(CLI::App& app, VideoEncoding& encoding)
{
  const auto names = [](const auto& list) { return std::vector<std::string>(list.begin(), list.end()); };
  return {app.add_option("--preset", encoding.preset, "x264's preset, the trade of encoding time for file size (fastest first)")
            ->check(CLI::IsMember(names(VideoEncoding::presets)))
            ->capture_default_str()
            ->type_name("P"),
    app.add_option("--tune", encoding.tune, "x264's tune (default none)")->check(CLI::IsMember(names(VideoEncoding::tunes)))->type_name("T"),
    app.add_option("--crf", encoding.crf, "x264's constant rate factor: lower is better and larger (18 looks lossless, +6 halves the size)")->check(range(0, 51))->capture_default_str()->type_name("Q"),
    app.add_flag_callback(
      "--no-faststart", [&encoding] { encoding.fastStart = false; }, "leave the MP4's index at the end (by default it comes first, so that browsers play while loading)")};
}

bool CommonOptions::completeMatchSetup(const std::string& command, const std::string& config, MatchSetup& setup)
{
  setup.configDirectory = configDirectory(config);
  setup.scene = sceneFile(setup.scene, setup.configDirectory);
  const std::string unknown = Scenarios::unknown(setup.configDirectory, {setup.scenarios[0], setup.scenarios[1]});
  if(!unknown.empty())
    std::cerr << command << ": " << unknown << "\n";
  return unknown.empty();
}

std::vector<std::uint64_t> CommonOptions::seriesSeeds(std::uint64_t first, int count)
{
  std::vector<std::uint64_t> seeds;
  for(int i = 0; i < count; ++i)
    seeds.push_back(first + static_cast<std::uint64_t>(i));
  return seeds;
}

void CommonOptions::addHeldOut(CLI::App& app, bool& heldOut)
{
  app.add_flag("--held-out", heldOut, "refuse seeds that the seed registry CONFIG/Learning/seeds.cfg lists as used for collecting, training or choosing parameters");
}

bool CommonOptions::checkHeldOut(const std::string& command, bool heldOut, const std::string& configDirectory, const std::vector<std::uint64_t>& seeds)
{
  if(!heldOut)
    return true;
  const std::string file = configDirectory + "/Learning/seeds.cfg";
  try
  {
    const SeedRegistry registry = SeedRegistry::read(file);
    const std::string used = registry.firstUsed(seeds);
    if(used.empty())
      return true;
    std::cerr << command << ": --held-out: " << used << " (" << file << "; the held-out seeds are " << registry.heldOutRange() << ")\n";
  }
  catch(const ConfigError& error)
  {
    std::cerr << command << ": --held-out: " << error.what() << "\n";
  }
  catch(const UnreadableFileError& error)
  {
    std::cerr << command << ": --held-out: " << error.what() << "\n";
  }
  return false;
}
