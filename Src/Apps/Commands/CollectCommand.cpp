/**
 * @file Apps/Commands/CollectCommand.cpp
 *
 * mcsda collect: demonstrations of the opponent defender from simulated matches, with the
 * recogniser's accuracy against the simulator's ground truth.
 */

#include "CommandLine.h"
#include "Learning/Demonstrations/DemonstrationCollector.h"
#include "Simulation/Match/MatchSeries.h"
#include <chrono>
#include <cstdio>
#include <iostream>
#include <mutex>

namespace
{
  const char* const usage =
    "Usage: mcsda collect [--matches N] [--seed S] [--learner SCENARIO] [--opponent SCENARIO]\n"
    "                     [--duration S] [--out FILE] [--threads T] [--config DIR] [--oracle] [--quiet]\n\n"
    "Plays N matches (seeds S, S+1, ...) of the learner team (first team, default scenario Default)\n"
    "against the expert team (second team, default DirectAttack); the learner's robots watch the\n"
    "expert's defender (OpponentDefenderObserver, with simulated perception noise) and every decision\n"
    "period they recognise with confidence gives one demonstration. Writes the dataset (atomically) and\n"
    "prints the recogniser's accuracy and confusion matrix against the simulator's ground truth, and its\n"
    "coverage (demonstrations per period in which the expert was within a learner robot's obstacle range).\n"
    "  --matches N   default 20          --seed S     default 1\n"
    "  --duration S  playing time per match in seconds (default referee.cfg's, 1200)\n"
    "  --out FILE    default demonstrations.dat\n"
    "  --threads T   matches at once (default 2); the dataset does not depend on it\n"
    "  --oracle      ground-truth perception (the recogniser's accuracy without noise)\n";

  struct Job
  {
    std::vector<DefenderSample> samples;
    RecognitionScore score;
  };

  int run(const std::vector<std::string>& arguments)
  {
    if(CommandLine::wantsHelp(arguments))
    {
      std::cout << usage;
      return 0;
    }
    MatchSetup setup;
    setup.scenarios = {"Default", "DirectAttack"};
    long long matches = 20, seed = 1, threads = 2, duration = -1;
    std::string out = "demonstrations.dat", config;
    bool quiet = false;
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
      const std::string value = i + 1 < arguments.size() ? arguments[++i] : std::string();
      long long n = 0;
      if(option == "--matches" && CommandLine::parseInteger(value, n) && n >= 1)
        matches = n;
      else if(option == "--seed" && CommandLine::parseInteger(value, n) && n >= 0)
        seed = n;
      else if(option == "--threads" && CommandLine::parseInteger(value, n) && n >= 1 && n <= 64)
        threads = n;
      else if(option == "--duration" && CommandLine::parseInteger(value, n) && n > 0)
        duration = n;
      else if(option == "--learner" && !value.empty())
        setup.scenarios[0] = value;
      else if(option == "--opponent" && !value.empty())
        setup.scenarios[1] = value;
      else if(option == "--out" && !value.empty())
        out = value;
      else if(option == "--config" && !value.empty())
        config = value;
      else
      {
        std::cerr << "mcsda collect: bad option '" << option << (value.empty() ? "" : " " + value) << "' (see mcsda collect --help)\n";
        return CommandLine::badInput;
      }
    }
    setup.configDirectory = CommandLine::configDirectory(config);
    setup.scene = setup.configDirectory + "/Scenes/Game5vs5.ros2";
    if(duration > 0)
      setup.halfDuration = static_cast<int>(duration * 1000 / 2);
    const std::string missing = CommandLine::missingScenario(setup.configDirectory, {setup.scenarios[0], setup.scenarios[1]});
    if(!missing.empty())
    {
      std::cerr << "mcsda collect: no scenario '" << missing << "' in " << setup.configDirectory << "/Scenarios\n";
      return CommandLine::badInput;
    }
    return CommandLine::runLoading("mcsda collect", [&]() -> int {
      const auto start = std::chrono::steady_clock::now();
      std::vector<Job> jobs(static_cast<std::size_t>(matches));
      int done = 0;
      std::mutex mutex;
      MatchSeries::runInParallel(jobs.size(), static_cast<int>(threads), [&](std::size_t j) {
        MatchSetup one = setup;
        one.seed = static_cast<std::uint64_t>(seed) + j;
        Match match(one);
        DemonstrationCollector collector(match, 0);
        while(match.step())
          collector.afterStep(match);
        jobs[j].samples = collector.samples();
        jobs[j].score = collector.score();
        std::lock_guard<std::mutex> lock(mutex);
        ++done;
        if(!quiet)
          std::fprintf(stderr, "\rmatch %d of %lld: %zu demonstrations", done, matches, jobs[j].samples.size());
      });
      if(!quiet)
        std::fprintf(stderr, "\n");

      std::vector<DefenderSample> samples;
      RecognitionScore score;
      for(const Job& job : jobs)
      {
        samples.insert(samples.end(), job.samples.begin(), job.samples.end());
        score.add(job.score);
      }
      DefenderDataset::write(out, samples);
      std::printf("%zu demonstrations from %lld matches of %s against %s, written to %s\n", samples.size(), matches, setup.scenarios[0].c_str(), setup.scenarios[1].c_str(), out.c_str());
      std::printf("recogniser accuracy against ground truth: %.2f %% (%d of %d); %d of another robot than the expert\n", 100.0 * score.accuracy(), score.correct(), score.total(),
        score.misidentified);
      if(score.misidentified)
      {
        std::printf("  of these, the robot truly nearest to the start position: a learner robot %d", score.misidentifiedAs[0]);
        for(std::size_t n = 1; n < score.misidentifiedAs.size(); ++n)
          std::printf(", expert #%zu %d", n, score.misidentifiedAs[n]);
        std::printf("\n");
      }
      std::printf("coverage: %d demonstrations of %d periods of play with the expert within a learner robot's obstacle range (%.1f %%; %d periods of play)\n\n", score.total(),
        score.periodsInRange, score.periodsInRange ? 100.0 * score.total() / score.periodsInRange : 0.0, score.periodsPlaying);
      std::printf("truth \\ recognised  %9s %9s %9s %9s %9s\n", "stand", "moveUp", "moveDown", "moveLeft", "moveRight");
      for(int a = 0; a < DefenderAction::numOfActions; ++a)
      {
        std::printf("%-18s", TypeRegistry::getEnumName(static_cast<DefenderAction::Action>(a)));
        for(int b = 0; b < DefenderAction::numOfActions; ++b)
          std::printf(" %9d", score.confusion[a][b]);
        std::printf("\n");
      }
      std::printf("\n%.1f s wall on %lld threads\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), threads);
      return 0;
    });
  }
}

MCSDA_COMMAND(collect, "collect", "collect demonstrations of the opponent defender and score the recogniser", usage, run);
