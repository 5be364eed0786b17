/**
 * @file Apps/Commands/EvaluateCommand.cpp
 *
 * mcsda evaluate: the paper's evaluation of learned policies against a baseline policy in
 * matches with the same seeds (paired), with 95 % confidence intervals; with --head-to-head the
 * learner's team plays the baseline's team (HeadToHeadReport).
 */

#include "CommandLine.h"
#include "Tools/Messages.h"
#include "CommonOptions.h"
#include "DiagnosisOutput.h"
#include "IntervalOutput.h"
#include "HeadToHeadReport.h"
#include "Progress.h"
#include "Results.h"
#include "Scenarios.h"
#include "Learning/Evaluation/PolicyEvaluation.h"
#include "Learning/Policy/PolicyFile.h"
#include "Learning/Training/MCSDAParametersFile.h"
#include "Simulation/Match/MatchStatistics.h"
#include "Simulation/Scene/SceneLoader.h"
#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>

namespace
{
  const char* const description =
    "Plays N matches (seeds S, S+1, ...) of the learner team (team 1) against the expert team (team 2)\n"
    "for the baseline policy and for each POLICY, the defender of the learner team playing with that\n"
    "policy, and compares each POLICY with the baseline match by match: the defender's average\n"
    "normalised reward (Eq. 2) with the 95 % confidence interval of the difference, the defender's and\n"
    "the team's interceptions, goals scored and conceded. The intervals are Student t intervals from 2\n"
    "or more matches (n/a from 1, and no verdict), clipped to the reward's bounds (marked *).\n"
    "\n"
    "With --head-to-head, the paper's protocol instead: the learner's team (--learner, default MCSDA),\n"
    "its defender playing POLICY, against the baseline's team (--opponent, default MCSDA in this mode),\n"
    "its defender playing the baseline policy; each of the N seeds is played twice, the sides swapped\n"
    "(2N matches per POLICY). Per POLICY: both defenders' reward, interceptions (per match, sum, ratio),\n"
    "the teams' interceptions, goals (per match, sum, wins/draws/losses, paired difference), shots and\n"
    "possession, with Student t 95 % intervals (of paired per-seed differences where paired) and a\n"
    "percentile bootstrap interval over seeds for the interception ratio (Docs/MCSDA.md, Head-to-head).\n";

  struct Options
  {
    MatchSetup setup;
    std::vector<std::string> policies;
    std::string baseline, config, json;
    std::string baselineLearner; /**< The learner scenario of the baseline's matches ("" the same as the policies'). */
    int matches = 20, threads = 2;
    bool quiet = false, search = false, playSearch = false, headToHead = false, traces = false;
    std::string preset; /**< For the searches: a preset over mcsda.cfg ("" none). */
    bool heldOut = false;
  };

  struct Summary
  {
    MeanInterval reward, difference;
    MeanInterval concededDifference; /**< Goals conceded per match, paired with the baseline's match of the seed. */
    double defenderInterceptions = 0.0, teamInterceptions = 0.0, goalSideShare = 0.0, ballGoalDistance = 0.0;
    DefenderDiagnosis diagnosis; /**< Of every match. */
    int scored = 0, conceded = 0;
    int decisions = 0, followed = 0;
  };

  Summary summarise(const std::vector<PolicyMatchResult>& results, const std::vector<PolicyMatchResult>& baseline)
  {
    Summary summary;
    std::vector<double> rewards, differences, conceded;
    for(std::size_t s = 0; s < results.size(); ++s)
    {
      rewards.push_back(results[s].reward);
      differences.push_back(results[s].reward - baseline[s].reward);
      conceded.push_back(results[s].goalsConceded - baseline[s].goalsConceded);
      summary.defenderInterceptions += results[s].defenderInterceptions / static_cast<double>(results.size());
      summary.teamInterceptions += results[s].teamInterceptions / static_cast<double>(results.size());
      summary.goalSideShare += results[s].goalSideShare / static_cast<double>(results.size());
      summary.ballGoalDistance += results[s].ballGoalDistance / static_cast<double>(results.size());
      summary.diagnosis.merge(results[s].diagnosis);
      summary.scored += results[s].goalsScored;
      summary.conceded += results[s].goalsConceded;
      summary.decisions += results[s].decisions;
      summary.followed += results[s].followed;
    }
    summary.reward = PolicyEvaluation::interval(rewards, PolicyEvaluation::rewardBounds);
    summary.difference = PolicyEvaluation::interval(differences, PolicyEvaluation::rewardDifferenceBounds);
    summary.concededDifference = PolicyEvaluation::interval(conceded);
    return summary;
  }

  /** "[low, high]" (with * if clipped to the quantity's bounds) or "n/a (1 match)". */
  std::string interval(const MeanInterval& interval, const char* format)
  {
    if(!interval.hasInterval)
      return "n/a (" + Figures::count(interval.count, "match", "matches") + ")";
    return Figures::format(format, interval.low, interval.high) + (interval.clipped ? "*" : "");
  }

  void printRow(Results& results, const std::string& name, const Summary& summary, bool baseline, bool search)
  {
    const std::string difference = baseline ? "" : Figures::format("%+.4f ", summary.difference.mean) + interval(summary.difference, "[%+.4f, %+.4f]");
    results.print("%-40s %8.4f %-19s %26s %9.1f %9.1f %6d %6d", name.c_str(), summary.reward.mean, interval(summary.reward, "[%.4f, %.4f]").c_str(), difference.c_str(),
      summary.defenderInterceptions, summary.teamInterceptions, summary.scored, summary.conceded);
    if(search)
      results.print("  %6.1f %%", 100.0 * summary.followed / std::max(1, summary.decisions));
    results.print("\n");
  }

  int evaluate(const Options& options)
  {
    const std::string baselineFile = options.baseline.empty() ? options.setup.configDirectory + "/Policies/mcsdaImitation.cfg" : options.baseline;
    std::vector<DefenderPolicy> policies = {PolicyFile::read(baselineFile)};
    for(const std::string& file : options.policies)
      policies.push_back(PolicyFile::read(file));
    const SimModel model = SimModel::build(SceneLoader::load(options.setup.scene), options.setup.configDirectory);
    MCSDAParameters searchParameters;
    const std::string parametersFile = options.setup.configDirectory + "/Learning/mcsda.cfg";
    if(options.search && !readMCSDAParameters(options.setup.configDirectory, parametersFile, searchParameters))
    {
      std::cerr << Messages::unreadable(parametersFile) << "\n";
      return CommandLine::badInput;
    }
    const std::string presetProblem = options.search && !options.preset.empty() ? applyPreset(options.setup.configDirectory, options.preset, searchParameters) : "";
    if(!presetProblem.empty())
    {
      std::cerr << "mcsda evaluate: " << presetProblem << "\n";
      return CommandLine::badInput;
    }
    std::vector<std::uint64_t> seeds;
    for(int s = 0; s < options.matches; ++s)
      seeds.push_back(options.setup.seed + static_cast<std::uint64_t>(s));
    const auto start = std::chrono::steady_clock::now();
    Progress progress(options.quiet);
    const auto show = [&](std::size_t done, std::size_t total) { progress.show(Figures::format("match %zu of %zu", done, total)); };
    std::vector<std::vector<PolicyMatchResult>> results;
    if(options.baselineLearner.empty())
      results = PolicyEvaluation::play(options.setup, model, policies, seeds, options.threads, show, options.search ? &searchParameters : nullptr, options.playSearch);
    else
    {
      // The baseline's matches in the other learner scenario, the same seeds: still paired per seed.
      MatchSetup baselineSetup = options.setup;
      baselineSetup.scenarios[0] = options.baselineLearner;
      results = PolicyEvaluation::play(baselineSetup, model, {policies[0]}, seeds, options.threads, show, options.search ? &searchParameters : nullptr, options.playSearch);
      const std::vector<DefenderPolicy> others(policies.begin() + 1, policies.end());
      for(auto& policyResults : PolicyEvaluation::play(options.setup, model, others, seeds, options.threads, show, options.search ? &searchParameters : nullptr, options.playSearch))
        results.push_back(std::move(policyResults));
    }
    progress.finish();

    Results out(options.json);
    const unsigned long long first = options.setup.seed, last = first + static_cast<unsigned long long>(options.matches) - 1;
    out.print("%s per policy (seeds %llu-%llu) of %s against %s; the defender's average normalised reward\n", Figures::count(options.matches, "match", "matches").c_str(), first, last,
      options.setup.scenarios[0].c_str(), options.setup.scenarios[1].c_str());
    out.print("%-40s %8s %-19s %26s %9s %9s %6s %6s%s\n", "policy", "reward", "95 % CI", "difference to baseline", "def.int.", "team int.", "scored", "conc.", options.search ? "  follows" : "");
    nlohmann::json rows = nlohmann::json::array();
    for(std::size_t p = 0; p < policies.size(); ++p)
    {
      const Summary summary = summarise(results[p], results[0]);
      const std::string file = p == 0 ? baselineFile : options.policies[p - 1];
      printRow(out, p == 0 ? file + (options.baselineLearner.empty() ? " (baseline)" : " (baseline, " + options.baselineLearner + ")") : file, summary, p == 0, options.search);
      nlohmann::json row = {{"file", file}, {"baseline", p == 0}, {"reward", IntervalOutput::json(summary.reward)}, {"defenderInterceptions", summary.defenderInterceptions},
        {"teamInterceptions", summary.teamInterceptions}, {"goalsScored", summary.scored}, {"goalsConceded", summary.conceded},
        {"difference", p == 0 ? nlohmann::json(nullptr) : IntervalOutput::json(summary.difference)},
        {"concededDifference", p == 0 ? nlohmann::json(nullptr) : IntervalOutput::json(summary.concededDifference)}, {"goalSideShare", summary.goalSideShare},
        {"ballGoalDistance", summary.ballGoalDistance}, {"diagnosis", DiagnosisOutput::json(summary.diagnosis)}};
      if(options.search)
        row["searches"] = {{"decisions", summary.decisions}, {"followed", summary.followed}};
      rows.push_back(row);
    }
    bool clipped = false;
    for(std::size_t p = 0; p < policies.size(); ++p)
    {
      const Summary where = summarise(results[p], results[0]);
      const std::string& file = p == 0 ? baselineFile : options.policies[p - 1];
      out.print("%s: goal-side of the ball %.1f %% of the time (within %.0f mm of the segment from the ball to its goal), %.0f mm from it on average\n", file.c_str(),
        100.0 * where.goalSideShare, MatchStatistics::goalSideWidth, where.ballGoalDistance);
      out.print("%s: %s\n", file.c_str(), DiagnosisOutput::concededGoals(where.diagnosis).c_str());
    }
    for(std::size_t p = 0; p < policies.size(); ++p)
    {
      const Summary summary = summarise(results[p], results[0]);
      clipped = clipped || summary.reward.clipped || (p > 0 && summary.difference.clipped);
      if(p > 0)
      {
        out.print("%s: %s\n", options.policies[p - 1].c_str(), IntervalOutput::verdict(summary.difference, "the reward", "difference", "match", "matches").c_str());
        out.print("%s: goals conceded per match minus the baseline's (paired per seed) %+.2f %s\n", options.policies[p - 1].c_str(), summary.concededDifference.mean,
          interval(summary.concededDifference, "[%+.2f, %+.2f]").c_str());
      }
    }
    if(clipped)
      out.print("*: the t-interval passes a bound of the quantity and is clipped to it (reward [%g, %g], difference [%g, %g])\n", PolicyEvaluation::rewardBounds.lowest,
        PolicyEvaluation::rewardBounds.highest, PolicyEvaluation::rewardDifferenceBounds.lowest, PolicyEvaluation::rewardDifferenceBounds.highest);
    if(options.playSearch)
      out.print("--play-search: every defender played its searches' best actions, not its policy's (online MCSDA)\n");
    if(options.search)
      out.print("follows: of the defender's decisions searched (each feasible action by K rollouts), the share in which it chose the best action\n");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.text() << Figures::seconds(seconds) << " wall on " << Figures::count(options.threads, "thread", "threads") << "\n";
    out.write({{"matches", options.matches}, {"seeds", seeds}, {"scenarios", options.setup.scenarios}, {"policies", rows}, {"wallSeconds", seconds}});
    return CommandLine::done;
  }

  /** With --head-to-head, the opponent's default is the learner's scenario, MCSDA (opponentGiven: whether --opponent was). */
  int run(Options options, bool opponentGiven)
  {
    if(options.headToHead && !opponentGiven)
      options.setup.scenarios[1] = "MCSDA";
    if(!CommonOptions::completeMatchSetup("mcsda evaluate", options.config, options.setup))
      return CommandLine::badInput;
    const std::string unknown = options.baselineLearner.empty() ? "" : Scenarios::unknown(options.setup.configDirectory, {options.baselineLearner});
    if(!unknown.empty())
    {
      std::cerr << "mcsda evaluate: --baseline-learner: " << unknown << "\n";
      return CommandLine::badInput;
    }
    if(!CommonOptions::checkHeldOut("mcsda evaluate", options.heldOut, options.setup.configDirectory, CommonOptions::seriesSeeds(options.setup.seed, options.matches)))
      return CommandLine::badInput;
    if(!options.headToHead)
      return CommandLine::runLoading("mcsda evaluate", [&] { return evaluate(options); });
    const HeadToHeadOptions headToHead = {options.setup, options.policies, options.baseline, options.json, options.matches, options.threads, options.quiet, options.traces};
    return CommandLine::runLoading("mcsda evaluate", [&] { return HeadToHeadReport::evaluate(headToHead); });
  }

  CommandLine::Run declare(CLI::App& app)
  {
    auto options = std::make_shared<Options>();
    options->setup.scenarios = {"MCSDA", "DirectAttack"};
    CommandLine::describe(app, description);
    app.add_option("POLICY", options->policies, "the policy files to compare with the baseline")->required();
    app.add_option("--baseline", options->baseline, "the baseline policy (default CONFIG/Policies/mcsdaImitation.cfg, the imitation policy)")->type_name("FILE");
    CLI::Option* const baselineLearner = app.add_option("--baseline-learner", options->baselineLearner,
                                              "play the baseline's matches with this learner scenario instead, on the same seeds (e.g. Default: its defender plays "
                                              "BaselineDefenderCard, and the baseline policy is loaded but not played)")
                                           ->type_name("SCENARIO");
    CommonOptions::addMatches(app, options->matches);
    CommonOptions::addSeed(app, options->setup.seed);
    CommonOptions::addHeldOut(app, options->heldOut);
    CommonOptions::addMatchSetup(app, options->setup);
    CommonOptions::addScene(app, options->setup.scene);
    CommonOptions::addThreads(app, options->threads);
    CLI::Option* const opponent = app.get_option("--opponent");
    CLI::Option* const headToHead = app.add_flag("--head-to-head", options->headToHead,
      "the paper's protocol: the learner's team (defender: POLICY) against the baseline's team (defender: the baseline policy), each seed played with the sides "
      "swapped; --opponent defaults to MCSDA and --matches counts seeds (2N matches per POLICY)");
    baselineLearner->excludes(headToHead);
    app.add_flag("--traces", options->traces, "with --head-to-head: each defender's reward per second of play in the JSON (perMatch[].learner/baseline.trace)")->needs(headToHead);
    app.add_flag("--search", options->search,
         "also search every decision of the defender as the trainer does (K rollouts per feasible action, CONFIG/Learning/mcsda.cfg) and show how often the policy chose "
         "the search's best action (column 'follows'); the matches stay the same")
      ->excludes(headToHead);
    CLI::Option* const search = app.get_option("--search");
    app.add_flag("--play-search", options->playSearch,
         "with --search: the defender plays each search's best action instead of its policy's (online MCSDA: what the labels would give if the policy learned them "
         "perfectly; the policy still plays the rollouts after their first step)")
      ->needs(search);
    app.add_option("--preset", options->preset, "with --search: the trainer's preset the searches use (as mcsda train --preset), e.g. goalSide for its reward")
      ->needs(search)
      ->type_name("NAME");
    CommonOptions::addJson(app, options->json);
    CommonOptions::addConfig(app, options->config);
    CommonOptions::addQuiet(app, options->quiet);
    return [options, opponent](const std::vector<std::string>&) { return run(*options, opponent->count() > 0); };
  }
}

MCSDA_COMMAND(evaluate, "evaluate", "compare policies in paired matches: reward with confidence intervals, interceptions, goals", declare);
