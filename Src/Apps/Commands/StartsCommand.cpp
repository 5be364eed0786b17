/**
 * @file Apps/Commands/StartsCommand.cpp
 *
 * mcsda starts: the initial state distribution of the roll-ins, with each iteration's own warm-up
 * and with the bank of snapshots, for one fixed policy: the first labelled state of each of N
 * roll-ins (playing time, ball, score difference), as a CSV file and as means with 95 % intervals.
 */

#include "CommandLine.h"
#include "CommonOptions.h"
#include "IntervalOutput.h"
#include "PolicyStudyInputs.h"
#include "Results.h"
#include "Learning/Training/RollInStarts.h"
#include "Platform/File.h"
#include <iostream>
#include <memory>

namespace
{
  struct Options
  {
    std::string config, parameters, policy, csv, json;
    int count = 100, threads = 2;
    std::uint64_t seed = 1;
    bool quiet = false;
  };

  const char* const ways[] = {RollInStarts::warmUp, RollInStarts::snapshotBank};

  int run(const Options& options)
  {
    PolicyStudyInputs inputs;
    if(!inputs.read("mcsda starts", options.config, options.parameters, options.policy))
      return CommandLine::badInput;
    const std::string& configDirectory = inputs.configDirectory;
    MCSDAParameters& parameters = inputs.parameters;
    const std::string& policyFile = inputs.policyFile;
    const DefenderPolicy& policy = inputs.policy;
    const SimModel& model = *inputs.model;

    std::string csv = "start,iteration,playingTime,ballX,ballY,scoreDifference\n";
    Results results(options.json);
    results.print("the first labelled state of %d roll-ins (seed %llu, policy %s):\n", options.count, static_cast<unsigned long long>(options.seed), policyFile.c_str());
    nlohmann::json starts = nlohmann::json::object();
    for(const char* way : ways)
    {
      parameters.rollInStart = way;
      if(!options.quiet)
        std::cerr << "mcsda starts: " << way << " ...\n";
      const std::vector<RollInStartSample> samples = RollInStarts::sample(model, configDirectory, parameters, policy, options.seed, options.count, options.threads);
      std::vector<double> times, ballX, ballY, scores;
      for(const RollInStartSample& sample : samples)
      {
        csv += std::string(way) + "," + std::to_string(sample.iteration) + "," + std::to_string(sample.playingTime) + "," + std::to_string(sample.ball.x()) + "," +
          std::to_string(sample.ball.y()) + "," + std::to_string(sample.scoreDifference) + "\n";
        times.push_back(sample.playingTime / 1000.0);
        ballX.push_back(sample.ball.x());
        ballY.push_back(sample.ball.y());
        scores.push_back(sample.scoreDifference);
      }
      const MeanInterval time = PolicyEvaluation::interval(times), x = PolicyEvaluation::interval(ballX), y = PolicyEvaluation::interval(ballY),
                         score = PolicyEvaluation::interval(scores);
      results.print("  %-12s %3zu states: playing time %.1f s [%.1f, %.1f], ball x %.0f mm [%.0f, %.0f], ball y %.0f mm [%.0f, %.0f], score difference %+.2f [%+.2f, %+.2f]\n", way,
        samples.size(), time.mean, time.low, time.high, x.mean, x.low, x.high, y.mean, y.low, y.high, score.mean, score.low, score.high);
      starts[way] = {{"states", samples.size()}, {"playingTimeSeconds", IntervalOutput::json(time)}, {"ballX", IntervalOutput::json(x)}, {"ballY", IntervalOutput::json(y)},
        {"scoreDifference", IntervalOutput::json(score)}};
    }
    if(!options.csv.empty())
      File::writeAtomically(options.csv, csv);
    results.write({{"seed", options.seed}, {"roll-ins", options.count}, {"policy", policyFile}, {"starts", starts}, {"csv", options.csv}});
    return CommandLine::done;
  }

  CommandLine::Run declare(CLI::App& app)
  {
    auto options = std::make_shared<Options>();
    CommandLine::describe(app, "The initial state distribution of MCSDA's roll-ins, both ways a training can start them\n"
                               "(mcsda.cfg's rollInStart): each iteration's own warm-up of 0..maxWarmUp ms (the paper), and a\n"
                               "copy of a snapshot from the bank (refilled every bankRefresh iterations). For N roll-ins of a\n"
                               "training with the seed, the learner playing one fixed policy, it gives the first labelled\n"
                               "state's playing time, ball position and score difference: means with 95 % intervals, and every\n"
                               "state in a CSV file for histograms (Docs/MCSDA.md, \"Roll-in from a bank of snapshots\").\n");
    PolicyStudyInputs::addOptions(app, options->config, options->parameters, options->policy);
    app.add_option("--count", options->count, "N, the roll-ins of each kind")->check(CommonOptions::range(2, 100000))->capture_default_str()->type_name("N");
    app.add_option("--csv", options->csv, "every first state: start, iteration, playingTime (ms), ballX, ballY (mm, the learner team's frame), scoreDifference")->type_name("FILE");
    CommonOptions::addSeed(app, options->seed);
    CommonOptions::addThreads(app, options->threads);
    CommonOptions::addQuiet(app, options->quiet);
    CommonOptions::addJson(app, options->json);
    return [options](const std::vector<std::string>&) { return CommandLine::runLoading("mcsda starts", [&] { return run(*options); }); };
  }
}

MCSDA_COMMAND(starts, "starts", "the initial state distribution of the roll-ins: each one's own warm-up against the bank of snapshots", declare);
