/**
 * @file Apps/Commands/CollectCommand.cpp
 *
 * mcsda collect: demonstrations of the opponent defender from simulated matches, with the
 * recogniser's accuracy against the simulator's ground truth.
 */

#include "CommandLine.h"
#include "CommonOptions.h"
#include "Progress.h"
#include "Results.h"
#include "Learning/Demonstrations/DemonstrationCollector.h"
#include "Simulation/Match/MatchSeries.h"
#include <chrono>
#include <iostream>
#include <memory>
#include <mutex>

namespace
{
  const char* const description =
    "Plays N matches (seeds S, S+1, ...) of the learner team (team 1) against the expert team (team 2);\n"
    "the learner's robots watch the expert's defender (OpponentDefenderObserver, with simulated\n"
    "perception noise) and every decision period they recognise with confidence gives one\n"
    "demonstration. Writes the dataset (atomically) and prints the recogniser's accuracy and\n"
    "confusion matrix against the simulator's ground truth, and its coverage (demonstrations per\n"
    "period in which the expert was within a learner robot's obstacle range).\n";

  struct Options
  {
    MatchSetup setup;
    std::string config, out = "demonstrations.dat", json;
    int matches = 20, threads = 2;
    bool quiet = false;
  };

  struct Job
  {
    std::vector<DefenderSample> samples;
    RecognitionScore score;
  };

  nlohmann::json confusionJson(const RecognitionScore& score)
  {
    nlohmann::json rows = nlohmann::json::array();
    for(const auto& row : score.confusion)
      rows.push_back(row);
    return rows;
  }

  void print(Results& results, const Options& options, std::size_t samples, const RecognitionScore& score, double seconds)
  {
    results.print("%s from %s of %s against %s, written to %s\n", Figures::count(static_cast<long long>(samples), "demonstration", "demonstrations").c_str(),
      Figures::count(options.matches, "match", "matches").c_str(), options.setup.scenarios[0].c_str(), options.setup.scenarios[1].c_str(), options.out.c_str());
    results.print("recogniser accuracy against ground truth: %.2f %% (%d of %d); %d of another robot than the expert\n", 100.0 * score.accuracy(), score.correct(), score.total(),
      score.misidentified);
    if(score.misidentified)
    {
      results.print("  of these, the robot truly nearest to the start position: a learner robot %d", score.misidentifiedAs[0]);
      for(std::size_t n = 1; n < score.misidentifiedAs.size(); ++n)
        results.print(", expert #%zu %d", n, score.misidentifiedAs[n]);
      results.print("\n");
    }
    results.print("coverage: %d demonstrations of %d periods of play with the expert within a learner robot's obstacle range (%.1f %%; %d periods of play)\n\n", score.total(),
      score.periodsInRange, score.periodsInRange ? 100.0 * score.total() / score.periodsInRange : 0.0, score.periodsPlaying);
    results.print("truth \\ recognised  %9s %9s %9s %9s %9s\n", "stand", "moveUp", "moveDown", "moveLeft", "moveRight");
    for(int a = 0; a < DefenderAction::numOfActions; ++a)
    {
      results.print("%-18s", TypeRegistry::getEnumName(static_cast<DefenderAction::Action>(a)));
      for(int b = 0; b < DefenderAction::numOfActions; ++b)
        results.print(" %9d", score.confusion[a][b]);
      results.print("\n");
    }
    results.text() << "\n"
                   << Figures::seconds(seconds) << " wall on " << Figures::count(options.threads, "thread", "threads") << "\n";
  }

  int collect(const Options& options)
  {
    const auto start = std::chrono::steady_clock::now();
    std::vector<Job> jobs(static_cast<std::size_t>(options.matches));
    int done = 0;
    std::mutex mutex;
    Progress progress(options.quiet);
    MatchSeries::runInParallel(jobs.size(), options.threads, [&](std::size_t j) {
      MatchSetup one = options.setup;
      one.seed = options.setup.seed + j;
      Match match(one);
      DemonstrationCollector collector(match, 0);
      while(match.step())
        collector.afterStep(match);
      jobs[j].samples = collector.samples();
      jobs[j].score = collector.score();
      std::lock_guard<std::mutex> lock(mutex);
      ++done;
      progress.show(Figures::format("match %d of %d: %zu demonstrations", done, options.matches, jobs[j].samples.size()));
    });
    progress.finish();

    std::vector<DefenderSample> samples;
    RecognitionScore score;
    for(const Job& job : jobs)
    {
      samples.insert(samples.end(), job.samples.begin(), job.samples.end());
      score.add(job.score);
    }
    DefenderDataset::write(options.out, samples);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    Results results(options.json);
    print(results, options, samples.size(), score, seconds);
    results.write({{"demonstrations", samples.size()}, {"matches", options.matches}, {"seed", options.setup.seed}, {"scenarios", options.setup.scenarios}, {"dataset", options.out},
      {"recognised", score.total()}, {"correct", score.correct()}, {"accuracy", score.accuracy()}, {"misidentified", score.misidentified},
      {"misidentifiedAs", score.misidentifiedAs}, {"periodsPlaying", score.periodsPlaying}, {"periodsInRange", score.periodsInRange}, {"confusion", confusionJson(score)},
      {"wallSeconds", seconds}});
    return CommandLine::done;
  }

  int run(Options options)
  {
    if(!CommonOptions::completeMatchSetup("mcsda collect", options.config, options.setup))
      return CommandLine::badInput;
    return CommandLine::runLoading("mcsda collect", [&] { return collect(options); });
  }

  CommandLine::Run declare(CLI::App& app)
  {
    auto options = std::make_shared<Options>();
    options->setup.scenarios = {"Default", "DirectAttack"};
    CommandLine::describe(app, description);
    CommonOptions::addMatches(app, options->matches);
    CommonOptions::addSeed(app, options->setup.seed);
    CommonOptions::addMatchSetup(app, options->setup);
    CommonOptions::addScene(app, options->setup.scene);
    app.add_option("--out", options->out, "the dataset")->capture_default_str()->type_name("FILE");
    CommonOptions::addJson(app, options->json);
    CommonOptions::addThreads(app, options->threads);
    CommonOptions::addConfig(app, options->config);
    CommonOptions::addQuiet(app, options->quiet);
    return [options](const std::vector<std::string>&) { return run(*options); };
  }
}

MCSDA_COMMAND(collect, "collect", "collect demonstrations of the opponent defender and score the recogniser", declare);
