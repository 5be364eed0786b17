/**
 * @file Apps/Commands/CommonOptions.h
 *
 * The options that several commands share, each declared here once with its help text, and the
 * range check that every numeric option states in --help.
 */

#pragma once

#include <CLI/CLI.hpp>
#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

struct MatchSetup;
struct VideoEncoding;

namespace CommonOptions
{
  /** A check that a number lies in [min, max]; its description "in [min, max]" (or ">= min") goes into --help. */
  CLI::Validator range(double min, double max = std::numeric_limits<double>::infinity());

  /** A check that a value is accepted; "VALUE is not WHAT" otherwise. */
  CLI::Validator accepts(std::function<bool(const std::string&)> accepted, const std::string& what);

  /** --config DIR: the configuration folder. */
  void addConfig(CLI::App& app, std::string& directory);

  /** The configuration folder: the given one, else ./Config, else the source tree's Config. */
  std::string configDirectory(const std::string& given);

  /** --scene FILE: the SimRobot scene; "" stands for sceneFile's default. */
  void addScene(CLI::App& app, std::string& scene);

  /** The given scene, else CONFIG/Scenes/Game5vs5.ros2. */
  std::string sceneFile(const std::string& given, const std::string& configDirectory);

  /** --seed N: the first random seed. */
  void addSeed(CLI::App& app, std::uint64_t& seed);

  /** --threads T: threads at once (1 to 64); results do not depend on it. */
  void addThreads(CLI::App& app, int& threads);

  /** --quiet: no progress line. */
  void addQuiet(CLI::App& app, bool& quiet);

  /** --json FILE: the results as JSON, written atomically; "-" writes them to stdout instead of the text. */
  void addJson(CLI::App& app, std::string& file);

  /** --learner SCENARIO and --opponent SCENARIO: the scenarios of team 1 and team 2 (their defaults as given). */
  void addTeams(CLI::App& app, std::array<std::string, 2>& scenarios);

  /** --duration S (playing time of a match, split into two halves), --oracle and --learner/--opponent of a match. */
  void addMatchSetup(CLI::App& app, MatchSetup& setup);

  /**
   * Completes a match set-up from the options: its configuration folder from --config, its scene
   * from --scene. False (the message printed after "COMMAND: ") if one of its scenarios does not exist.
   */
  bool completeMatchSetup(const std::string& command, const std::string& config, MatchSetup& setup);

  /** --matches N: matches played with the seeds S, S+1, ... */
  CLI::Option* addMatches(CLI::App& app, int& matches);

  /** The seeds of a series of matches: first, first + 1, ... (count of them). */
  std::vector<std::uint64_t> seriesSeeds(std::uint64_t first, int count);

  /** --held-out: refuse the seeds the seed registry lists as used (checkHeldOut). */
  void addHeldOut(CLI::App& app, bool& heldOut);

  /**
   * With heldOut, whether none of the seeds is used by CONFIG/Learning/seeds.cfg (SeedRegistry);
   * if one is, or the registry is bad, false and the message printed after "COMMAND: --held-out: "
   * (the command exits with CommandLine::badInput). True without heldOut.
   */
  bool checkHeldOut(const std::string& command, bool heldOut, const std::string& configDirectory, const std::vector<std::uint64_t>& seeds);

  /** --camera C and --size WxH of rendered pictures. */
  void addPicture(CLI::App& app, std::string& camera, int& width, int& height);

  /** --preset P, --tune T, --crf Q and --no-faststart: how a video is encoded (Rendering/VideoEncoding.h); returns the options. */
  std::vector<CLI::Option*> addEncoding(CLI::App& app, VideoEncoding& encoding);
}
