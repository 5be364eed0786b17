/**
 * @file Apps/Commands/EvaluateCommand.cpp
 *
 * mcsda evaluate: the paper's evaluation of learned policies against a baseline policy in
 * matches with the same seeds (paired), with 95 % confidence intervals.
 */

#include "CommandLine.h"
#include "Learning/Evaluation/PolicyEvaluation.h"
#include "Learning/Training/MCSDAParametersFile.h"
#include "Learning/Policy/PolicyFile.h"
#include "Simulation/Scene/SceneLoader.h"
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <unistd.h>

namespace
{
  const char* const usage =
    "Usage: mcsda evaluate POLICY... [--baseline FILE] [--matches N] [--seed S] [--learner SCENARIO]\n"
    "                      [--opponent SCENARIO] [--duration S] [--threads T] [--search] [--config DIR]\n"
    "                      [--quiet]\n\n"
    "Plays N matches (seeds S, S+1, ...) of the learner team (default MCSDA) against the expert team\n"
    "(default DirectAttack) for the baseline policy and for each POLICY, the defender of the learner\n"
    "team playing with that policy, and compares each POLICY with the baseline match by match:\n"
    "the defender's average normalised reward (Eq. 2) with the 95 % confidence interval of the\n"
    "difference, the defender's and the team's interceptions, goals scored and conceded.\n"
    "  --baseline FILE  default CONFIG/Policies/mcsdaImitation.cfg (the imitation policy)\n"
    "  --matches N      default 20            --seed S     default 1\n"
    "  --duration S     playing time per match in seconds (default referee.cfg's, 1200)\n"
    "  --threads T      matches at once (default 2); results do not depend on it\n"
    "  --search         also search every decision of the defender as the trainer does (K rollouts\n"
    "                   per feasible action, CONFIG/Learning/mcsda.cfg) and show how often the\n"
    "                   policy chose the search's best action (column 'follows'); the matches stay\n"
    "                   the same\n";

  struct Summary
  {
    MeanInterval reward, difference;
    double defenderInterceptions = 0.0, teamInterceptions = 0.0;
    int scored = 0, conceded = 0;
    int decisions = 0, followed = 0;
  };

  Summary summarise(const std::vector<PolicyMatchResult>& results, const std::vector<PolicyMatchResult>& baseline)
  {
    Summary summary;
    std::vector<double> rewards, differences;
    for(std::size_t s = 0; s < results.size(); ++s)
    {
      rewards.push_back(results[s].reward);
      differences.push_back(results[s].reward - baseline[s].reward);
      summary.defenderInterceptions += results[s].defenderInterceptions / static_cast<double>(results.size());
      summary.teamInterceptions += results[s].teamInterceptions / static_cast<double>(results.size());
      summary.scored += results[s].goalsScored;
      summary.conceded += results[s].goalsConceded;
      summary.decisions += results[s].decisions;
      summary.followed += results[s].followed;
    }
    summary.reward = PolicyEvaluation::interval(rewards);
    summary.difference = PolicyEvaluation::interval(differences);
    return summary;
  }

  int run(const std::vector<std::string>& arguments)
  {
    if(CommandLine::wantsHelp(arguments))
    {
      std::cout << usage;
      return 0;
    }
    MatchSetup setup;
    setup.scenarios = {"MCSDA", "DirectAttack"};
    long long matches = 20, seed = 1, threads = 2, duration = -1;
    std::string baselineFile, config;
    std::vector<std::string> policyFiles;
    bool quiet = false, search = false;
    for(std::size_t i = 0; i < arguments.size(); ++i)
    {
      const std::string& option = arguments[i];
      if(option == "--quiet" || option == "--search")
      {
        (option == "--quiet" ? quiet : search) = true;
        continue;
      }
      if(option.rfind("--", 0) != 0)
      {
        policyFiles.push_back(option);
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
      else if(option == "--baseline" && !value.empty())
        baselineFile = value;
      else if(option == "--config" && !value.empty())
        config = value;
      else
      {
        std::cerr << "mcsda evaluate: bad option '" << option << (value.empty() ? "" : " " + value) << "' (see mcsda evaluate --help)\n";
        return CommandLine::badInput;
      }
    }
    if(policyFiles.empty())
    {
      std::cerr << "mcsda evaluate: no POLICY given (see mcsda evaluate --help)\n";
      return CommandLine::badInput;
    }
    setup.configDirectory = CommandLine::configDirectory(config);
    setup.scene = setup.configDirectory + "/Scenes/Game5vs5.ros2";
    if(duration > 0)
      setup.halfDuration = static_cast<int>(duration * 1000 / 2);
    if(baselineFile.empty())
      baselineFile = setup.configDirectory + "/Policies/mcsdaImitation.cfg";
    const std::string missing = CommandLine::missingScenario(setup.configDirectory, {setup.scenarios[0], setup.scenarios[1]});
    if(!missing.empty())
    {
      std::cerr << "mcsda evaluate: no scenario '" << missing << "' in " << setup.configDirectory << "/Scenarios\n";
      return CommandLine::badInput;
    }
    return CommandLine::runLoading("mcsda evaluate", [&]() -> int {
      std::vector<DefenderPolicy> policies = {PolicyFile::read(baselineFile)};
      for(const std::string& file : policyFiles)
        policies.push_back(PolicyFile::read(file));
      const SimModel model = SimModel::build(SceneLoader::load(setup.scene), setup.configDirectory);
      MCSDAParameters searchParameters;
      if(search)
      {
        const std::string file = setup.configDirectory + "/Learning/mcsda.cfg";
        if(!readMCSDAParameters(setup.configDirectory, file, searchParameters))
        {
          std::cerr << file << ": cannot read the search parameters\n";
          return CommandLine::badInput;
        }
      }
      std::vector<std::uint64_t> seeds;
      for(long long s = 0; s < matches; ++s)
        seeds.push_back(static_cast<std::uint64_t>(seed + s));
      const auto start = std::chrono::steady_clock::now();
      const bool terminal = isatty(STDERR_FILENO);
      const auto results = PolicyEvaluation::play(
        setup, model, policies, seeds, static_cast<int>(threads), [&](std::size_t done, std::size_t total) {
          if(!quiet && (terminal || done % 20 == 0 || done == total))
            std::fprintf(stderr, terminal ? "\rmatch %zu of %zu" : "match %zu of %zu\n", done, total);
        },
        search ? &searchParameters : nullptr);
      if(!quiet && terminal)
        std::fprintf(stderr, "\n");

      std::printf("%lld matches per policy (seeds %lld-%lld) of %s against %s; the defender's average normalised reward\n", matches, seed, seed + matches - 1, setup.scenarios[0].c_str(),
        setup.scenarios[1].c_str());
      std::printf("%-40s %8s %19s %24s %9s %9s %6s %6s%s\n", "policy", "reward", "95 % CI", "difference to baseline", "def.int.", "team int.", "scored", "conc.",
        search ? "  follows" : "");
      for(std::size_t p = 0; p < policies.size(); ++p)
      {
        const Summary summary = summarise(results[p], results[0]);
        const std::string name = p == 0 ? baselineFile + " (baseline)" : policyFiles[p - 1];
        char difference[64] = "";
        if(p > 0)
          std::snprintf(difference, sizeof(difference), "%+.4f [%+.4f, %+.4f]", summary.difference.mean, summary.difference.low, summary.difference.high);
        std::printf("%-40s %8.4f [%.4f, %.4f] %24s %9.1f %9.1f %6d %6d", name.c_str(), summary.reward.mean, summary.reward.low, summary.reward.high, difference,
          summary.defenderInterceptions, summary.teamInterceptions, summary.scored, summary.conceded);
        if(search)
          std::printf("  %6.1f %%", 100.0 * summary.followed / std::max(1, summary.decisions));
        std::printf("\n");
      }
      for(std::size_t p = 1; p < policies.size(); ++p)
      {
        const Summary summary = summarise(results[p], results[0]);
        std::printf("%s: the reward is %s the baseline's (95 %% CI of the difference %s zero)\n", policyFiles[p - 1].c_str(),
          summary.difference.low > 0.0 ? "higher than" : summary.difference.high < 0.0 ? "lower than"
                                                                                       : "not different from",
          summary.difference.low > 0.0 ? "above" : summary.difference.high < 0.0 ? "below"
                                                                                 : "includes");
      }
      if(search)
        std::printf("follows: of the defender's decisions searched (each feasible action by K rollouts), the share in which it chose the best action\n");
      std::printf("%.1f s wall on %lld threads\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), threads);
      return 0;
    });
  }
}

MCSDA_COMMAND(evaluate, "evaluate", "compare policies in paired matches: reward with confidence intervals, interceptions, goals", usage, run);
