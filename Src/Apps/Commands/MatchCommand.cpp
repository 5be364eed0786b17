/**
 * @file Apps/Commands/MatchCommand.cpp
 *
 * mcsda match: runs a whole game headless and prints the summary table; or a series of matches.
 */

#include "CommandLine.h"
#include "Tools/Messages.h"
#include "CommonOptions.h"
#include "Interruption.h"
#include "Progress.h"
#include "RenderingLibrary.h"
#include "Results.h"
#include "Scenarios.h"
#include "Learning/Policy/PolicyFile.h"
#include "Learning/SearchLog/SearchLog.h"
#include "Learning/SearchLog/SearchSummary.h"
#include "Learning/Training/DecisionSearch.h"
#include "Learning/Training/LearnerPolicy.h"
#include "Learning/Training/MCSDAParametersFile.h"
#include "Simulation/Match/Match.h"
#include "Simulation/Match/MatchRecorder.h"
#include "Simulation/Match/MatchReport.h"
#include "Simulation/Match/MatchSeries.h"
#include <chrono>
#include <iostream>
#include <memory>
#include <optional>

namespace
{
  const char* const description =
    "Runs a whole game headless (two halves, referee, both teams' behaviour and simulated perception)\n"
    "and prints the summary table: score, shots, possession, touches and interceptions per team and\n"
    "per player, and each defender's average reward. The same seed gives the same match. Team 1 is\n"
    "the learner's (--learner), team 2 the opponent's (--opponent), as in collect, evaluate and train.\n"
    "With --matches N, plays N matches and prints one line per match and the totals (no --log, --video\n"
    "or --search then). With --policy and --opponent-policy the defender of team 1 / team 2 plays that\n"
    "policy instead of its scenario's (the scenario must play MCSDADefenderCard, as MCSDA does).\n"
    "Ctrl-C or SIGTERM stops the match and writes nothing (exit code 130 or 143).\n";

  /** The policies of --policy and --opponent-policy, by team (none where not given). */
  using TeamPolicies = std::array<std::optional<DefenderPolicy>, 2>;

  struct Options
  {
    MatchSetup setup;
    std::array<std::string, 2> policyFiles; /**< --policy, --opponent-policy */
    std::string config, log, json, video;
    std::string camera = "broadcast";
    int width = 1280, height = 720;
    VideoEncoding encoding;
    bool search = false, quiet = false, heldOut = false;
    int matches = 1, threads = 2;
  };

  double secondsSince(std::chrono::steady_clock::time_point start)
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  std::string progressLine(const Match& match, double seconds)
  {
    const SimGameState& game = match.state().game;
    const int half = match.model().referee.halfDuration;
    const int played = (game.firstHalf ? 0 : half) + (half - game.timeRemaining);
    const double fraction = half > 0 ? static_cast<double>(played) / (2.0 * half) : 1.0;
    const int bar = std::clamp(static_cast<int>(fraction * 30.0), 0, 30);
    return Figures::format("[%-30s] %3d%%  %2d:%02d played  score %d:%d  %.1f s", std::string(static_cast<std::size_t>(bar), '#').c_str(), static_cast<int>(fraction * 100.0),
      played / 60000, played / 1000 % 60, game.score[0], game.score[1], seconds);
  }

  nlohmann::json seriesJson(const std::vector<MatchResult>& results, const MatchSetup& setup)
  {
    nlohmann::json matches = nlohmann::json::array();
    for(const MatchResult& result : results)
    {
      nlohmann::json players = nlohmann::json::array();
      for(std::size_t i = 0; i < result.players.size(); ++i)
        players.push_back(MatchReport::json(result.players[i], result.names[i]));
      matches.push_back({{"seed", result.seed}, {"score", result.score}, {"playingTime", result.playingTime}, {"teams", {MatchReport::json(result.teams[0]), MatchReport::json(result.teams[1])}},
        {"players", players}});
    }
    return {{"scene", setup.scene}, {"scenarios", setup.scenarios}, {"matches", matches}};
  }

  /** Gives each team's defender its policy (playing the first step if there is one). */
  void installPolicies(Match& match, const TeamPolicies& policies)
  {
    for(int team = 0; team < 2; ++team)
      if(policies[team])
        installDefenderPolicy(match, team, *policies[team]);
  }

  int playSeries(const Options& options, const TeamPolicies& policies)
  {
    const std::vector<std::uint64_t> seeds = CommonOptions::seriesSeeds(options.setup.seed, options.matches);
    const auto start = std::chrono::steady_clock::now();
    Progress progress(options.quiet);
    const auto done = [&](const MatchResult& result, std::size_t finished) {
      progress.show(Figures::format("match %zu of %d done (seed %llu: %d : %d)", finished, options.matches, static_cast<unsigned long long>(result.seed), result.score[0], result.score[1]));
    };
    const std::vector<MatchResult> results = MatchSeries::play(options.setup, seeds, options.threads, done, [&policies](Match& match) { installPolicies(match, policies); });
    progress.finish();
    Results out(options.json);
    out.text() << MatchSeries::table(options.setup, results) << "\n"
               << Figures::count(options.matches, "match", "matches") << " in " << Figures::seconds(secondsSince(start)) << " wall on "
               << Figures::count(options.threads, "thread", "threads") << "\n";
    out.write(seriesJson(results, options.setup));
    return CommandLine::done;
  }

  /** What a match writes while it is played: its log, its video and the searches of its MCSDA decisions. */
  class Outputs
  {
  public:
    /** Throws std::invalid_argument for an unknown camera or unreadable search parameters. */
    Outputs(const Options& options, const Match& match, const std::string& commandLine)
    {
      if(!options.log.empty())
        recorder = std::make_unique<MatchRecorder>(options.log, match, commandLine);
      if(!options.video.empty())
        video = RenderingLibrary::entries().createMatchVideo({options.video, options.setup.scene, options.camera, options.width, options.height, options.encoding}, match);
      if(options.search)
      {
        const std::string file = options.setup.configDirectory + "/Learning/mcsda.cfg";
        MCSDAParameters parameters;
        if(!readMCSDAParameters(options.setup.configDirectory, file, parameters))
          throw std::invalid_argument(Messages::unreadable(file));
        searcher = std::make_unique<DecisionSearch>(match, parameters);
      }
    }

    /** Call before every step (the searcher may need the match as it was before a decision). */
    void beforeStep(const Match& match)
    {
      if(searcher)
        searcher->beforeStep(match);
    }

    /** Records what the last step did. */
    void afterStep(Match& match)
    {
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
      if(video && match.thoughtInLastStep())
        video->push(match, latest ? &*latest : nullptr);
    }

    /** Leaves no unfinished log or video behind. */
    void abandon()
    {
      recorder.reset();
      video.reset();
    }

    void finish(const Match& match)
    {
      if(recorder)
        recorder->close(match);
      if(video)
        video->finish();
    }

    bool searched() const { return searcher != nullptr; }
    SearchSummary searches;

  private:
    std::unique_ptr<MatchRecorder> recorder;
    std::unique_ptr<RenderingLibrary::MatchVideo> video;
    std::unique_ptr<DecisionSearch> searcher;
    std::optional<MatchLogSearch> latest; // for the video
  };

  void report(const Options& options, const Match& match, const Outputs& outputs, double seconds)
  {
    Results out(options.json);
    out.text() << MatchReport::table(match);
    nlohmann::json json = MatchReport::json(match);
    if(outputs.searched())
    {
      const SearchSummary& searches = outputs.searches;
      out.print("\nMCSDA searches: %s; the policy chose the search's best action in %zu (%.1f %%)\n", Figures::count(static_cast<long long>(searches.decisions), "decision", "decisions").c_str(),
        searches.followed, 100.0 * searches.followedShare());
      json["searches"] = {{"decisions", searches.decisions}, {"followed", searches.followed}};
    }
    const double simulated = match.state().time / 1000.0;
    out.text() << "\nsimulated " << Figures::seconds(simulated) << " in " << Figures::seconds(seconds) << " wall (" << Figures::times(simulated / std::max(seconds, 1e-9))
               << " real time)\n";
    json["wallSeconds"] = seconds;
    out.write(json);
  }

  int playOne(const Options& options, const TeamPolicies& policies, const std::vector<std::string>& arguments)
  {
    const auto start = std::chrono::steady_clock::now();
    Match match(options.setup);
    std::string commandLine = "mcsda match";
    for(const std::string& argument : arguments)
      commandLine += " " + argument;
    const Interruption interruption;
    std::unique_ptr<Outputs> outputs;
    try
    {
      outputs = std::make_unique<Outputs>(options, match, commandLine);
    }
    catch(const std::invalid_argument& error)
    {
      std::cerr << "mcsda match: " << error.what() << "\n";
      return CommandLine::badInput;
    }
    bool goesOn = true;
    if(policies[0] || policies[1])
    {
      // The scenarios' policies decide in the first frame (before play); the given ones from then on.
      outputs->beforeStep(match);
      goesOn = match.step();
      outputs->afterStep(match);
      installPolicies(match, policies);
    }
    Progress progress(options.quiet);
    unsigned nextProgress = 0;
    while(goesOn && !interruption.requested())
    {
      outputs->beforeStep(match);
      goesOn = match.step();
      outputs->afterStep(match);
      if(match.state().time >= nextProgress)
      {
        nextProgress = match.state().time + 30000;
        progress.show(progressLine(match, secondsSince(start)));
      }
    }
    const double seconds = secondsSince(start);
    progress.show(progressLine(match, seconds));
    progress.finish();
    if(interruption.requested())
    {
      outputs->abandon();
      std::cerr << "mcsda match: interrupted at " << Figures::seconds(match.state().time / 1000.0) << " of match time; nothing written (" << interruption.signalName() << ")\n";
      return interruption.exitCode();
    }
    outputs->finish(match);
    report(options, match, *outputs, seconds);
    return CommandLine::done;
  }

  /** The policies of --policy and --opponent-policy; false (and the message printed) if one cannot be read or would have no effect. */
  bool readPolicies(const Options& options, TeamPolicies& policies)
  {
    const char* const names[2] = {"--policy", "--opponent-policy"};
    for(int team = 0; team < 2; ++team)
    {
      if(options.policyFiles[team].empty())
        continue;
      if(!Scenarios::playsMCSDADefender(options.setup.configDirectory, options.setup.scenarios[team]))
      {
        std::cerr << "mcsda match: " << names[team] << ": team " << team + 1 << "'s scenario '" << options.setup.scenarios[team]
                  << "' does not play MCSDADefenderCard (its gameplayCard.cfg), so its defender would not use the policy (the scenario MCSDA does)\n";
        return false;
      }
      try
      {
        policies[team] = PolicyFile::read(options.policyFiles[team]);
      }
      catch(const std::runtime_error& error) // ConfigError or UnreadableFileError
      {
        std::cerr << "mcsda match: " << names[team] << ": " << error.what() << "\n";
        return false;
      }
    }
    return true;
  }

  int run(Options options, const std::vector<std::string>& arguments)
  {
    if(!CommonOptions::completeMatchSetup("mcsda match", options.config, options.setup))
      return CommandLine::badInput;
    if(!CommonOptions::checkHeldOut("mcsda match", options.heldOut, options.setup.configDirectory, CommonOptions::seriesSeeds(options.setup.seed, options.matches)))
      return CommandLine::badInput;
    TeamPolicies policies;
    if(!readPolicies(options, policies))
      return CommandLine::badInput;
    if(options.search && options.log.empty() && options.video.empty())
    {
      std::cerr << "mcsda match: --search needs --log or --video to put the searches into\n";
      return CommandLine::badInput;
    }
    if(!options.video.empty() && (options.width % 2 || options.height % 2))
    {
      std::cerr << "mcsda match: --size: the video size must be even for H.264 (" << options.width << "x" << options.height << ")\n";
      return CommandLine::badInput;
    }
    return CommandLine::runLoading("mcsda match", [&] { return options.matches > 1 ? playSeries(options, policies) : playOne(options, policies, arguments); });
  }

  CommandLine::Run declare(CLI::App& app)
  {
    auto options = std::make_shared<Options>();
    CommandLine::describe(app, description);
    CommonOptions::addScene(app, options->setup.scene);
    CommonOptions::addSeed(app, options->setup.seed);
    CommonOptions::addMatchSetup(app, options->setup);
    app.add_option("--policy", options->policyFiles[0], "team 1's defender plays this policy (a file of mcsda train; its scenario must play MCSDADefenderCard)")->type_name("FILE");
    app.add_option("--opponent-policy", options->policyFiles[1], "team 2's defender plays this policy")->type_name("FILE");
    CLI::Option* log = app.add_option("--log", options->log, "write the match log (a file as FILE.part, renamed when complete; a device or FIFO directly; Docs/MatchLog.md)")->type_name("FILE");
    CommonOptions::addJson(app, options->json);
    CLI::Option* video = app.add_option("--video", options->video, "render the match while it is played into an H.264 MP4 replay (as mcsda render does, one video frame per behaviour frame)")
                           ->type_name("FILE");
    CommonOptions::addPicture(app, options->camera, options->width, options->height);
    for(CLI::Option* encoding : CommonOptions::addEncoding(app, options->encoding))
      encoding->needs(video);
    CLI::Option* search = app.add_flag("--search", options->search,
      "evaluate every decision of an MCSDA defender as the trainer does (each feasible action by K rollouts of H steps, CONFIG/Learning/mcsda.cfg) "
      "and put the searches into the log and the video; the match stays the same");
    CommonOptions::addConfig(app, options->config);
    CommonOptions::addQuiet(app, options->quiet);
    CLI::Option* matches = CommonOptions::addMatches(app, options->matches);
    CommonOptions::addThreads(app, options->threads);
    CommonOptions::addHeldOut(app, options->heldOut);
    matches->excludes(log)->excludes(video)->excludes(search);
    return [options](const std::vector<std::string>& arguments) { return run(*options, arguments); };
  }
}

MCSDA_COMMAND(match, "match", "run a headless simulated match (or a series) and print its statistics", declare);
