/**
 * @file Apps/Commands/HeadToHeadReport.cpp
 */

#include "HeadToHeadReport.h"
#include "CommandLine.h"
#include "IntervalOutput.h"
#include "Progress.h"
#include "Results.h"
#include "Learning/Evaluation/HeadToHeadSummary.h"
#include "Learning/Policy/PolicyFile.h"
#include "Simulation/Scene/SceneLoader.h"
#include <chrono>
#include <cmath>

namespace
{
  const char* const intervalMethods = "95 % intervals: Student t of the per-match values and of the paired per-seed differences (learner - baseline), clipped to the "
                                      "quantity's bounds; the interception ratio: percentile bootstrap over seeds, 10000 resamples";

  nlohmann::json json(const MeanInterval& interval)
  {
    return IntervalOutput::json(interval);
  }

  nlohmann::json json(const SidesInterval& sides)
  {
    return {{"learner", json(sides.learner)}, {"baseline", json(sides.baseline)}};
  }

  /** A finite number, else null (an unbounded end, a second without a sample). */
  nlohmann::json finite(bool has, double value)
  {
    return has && std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
  }

  nlohmann::json json(const RatioInterval& ratio)
  {
    return {{"value", finite(ratio.hasValue, ratio.value)}, {"low", finite(ratio.hasInterval, ratio.low)}, {"high", finite(ratio.hasInterval, ratio.high)},
      {"method", "percentile bootstrap over seeds, " + std::to_string(RatioBootstrap::resamples) + " resamples"}};
  }

  nlohmann::json json(const HeadToHeadSide& side, bool traces)
  {
    nlohmann::json result = {{"reward", side.reward}, {"interceptions", side.interceptions}, {"teamInterceptions", side.teamInterceptions}, {"goals", side.goals},
      {"shots", side.shots}, {"possession", side.possession}};
    if(traces)
    {
      nlohmann::json trace = nlohmann::json::array();
      for(const double value : side.trace)
        trace.push_back(finite(true, value));
      result["trace"] = trace;
    }
    return result;
  }

  nlohmann::json json(const std::string& policy, const HeadToHeadSummary& s, const std::vector<HeadToHeadMatch>& matches, bool traces)
  {
    nlohmann::json perMatch = nlohmann::json::array();
    for(const HeadToHeadMatch& match : matches)
      perMatch.push_back({{"seed", match.seed}, {"learnerTeam", match.learnerTeam}, {"learner", json(match.learner, traces)}, {"baseline", json(match.baseline, traces)}});
    nlohmann::json reward = json(s.reward), interceptions = json(s.interceptions), goals = json(s.goals);
    reward["difference"] = json(s.rewardDifference);
    interceptions["difference"] = json(s.interceptionDifference);
    interceptions["learnerSum"] = s.learnerInterceptions;
    interceptions["baselineSum"] = s.baselineInterceptions;
    interceptions["ratio"] = json(s.interceptionRatio);
    goals["difference"] = json(s.goalDifference);
    goals["learnerSum"] = s.learnerGoals;
    goals["baselineSum"] = s.baselineGoals;
    goals["wins"] = s.wins;
    goals["draws"] = s.draws;
    goals["losses"] = s.losses;
    return {{"policy", policy}, {"pairs", s.pairs}, {"matches", s.matches}, {"reward", reward}, {"interceptions", interceptions},
      {"teamInterceptions", json(s.teamInterceptions)}, {"goals", goals}, {"shots", json(s.shots)}, {"possession", json(s.possession)}, {"perMatch", perMatch}};
  }

  /** "mean [low, high]" (* if clipped) or "mean n/a (1 seed)". */
  std::string text(const MeanInterval& interval, const char* value, const char* unit, const char* units)
  {
    const std::string mean = Figures::format(value, interval.mean);
    if(!interval.hasInterval)
      return mean + " n/a (" + Figures::count(interval.count, unit, units) + ")";
    return mean + " [" + Figures::format(value, interval.low) + ", " + Figures::format(value, interval.high) + "]" + (interval.clipped ? "*" : "");
  }

  std::string text(const RatioInterval& ratio)
  {
    if(!ratio.hasValue)
      return "n/a (the baseline has none)";
    const std::string value = Figures::format("%.2f", ratio.value);
    if(!ratio.hasInterval)
      return value + " n/a (1 seed)";
    return value + " [" + Figures::format("%.2f", ratio.low) + ", " + (std::isfinite(ratio.high) ? Figures::format("%.2f", ratio.high) : std::string("inf")) + "] (bootstrap)";
  }

  void row(Results& out, const char* name, const std::string& learner, const std::string& baseline, const std::string& difference = "")
  {
    out.print("  %-26s %-28s %-28s %s\n", name, learner.c_str(), baseline.c_str(), difference.c_str());
  }

  void printTable(Results& out, const std::string& policy, const HeadToHeadSummary& s)
  {
    out.print("%s against the baseline: %s, %s\n", policy.c_str(), Figures::count(s.pairs, "seed", "seeds").c_str(), Figures::count(s.matches, "match", "matches").c_str());
    row(out, "", "learner", "baseline", "learner - baseline (paired per seed)");
    const auto perMatch = [](const MeanInterval& interval, const char* value) { return text(interval, value, "match", "matches"); };
    const auto perSeed = [](const MeanInterval& interval, const char* value) { return text(interval, value, "seed", "seeds"); };
    row(out, "defender's reward", perMatch(s.reward.learner, "%.4f"), perMatch(s.reward.baseline, "%.4f"), perSeed(s.rewardDifference, "%+.4f"));
    row(out, "defender's int. / match", perMatch(s.interceptions.learner, "%.2f"), perMatch(s.interceptions.baseline, "%.2f"), perSeed(s.interceptionDifference, "%+.2f"));
    row(out, "defender's int. (sum)", std::to_string(s.learnerInterceptions), std::to_string(s.baselineInterceptions), "ratio " + text(s.interceptionRatio));
    row(out, "team's int. / match", perMatch(s.teamInterceptions.learner, "%.2f"), perMatch(s.teamInterceptions.baseline, "%.2f"));
    row(out, "goals / match", perMatch(s.goals.learner, "%.2f"), perMatch(s.goals.baseline, "%.2f"), "per seed (2 matches) " + perSeed(s.goalDifference, "%+.2f"));
    row(out, "goals (sum)", std::to_string(s.learnerGoals), std::to_string(s.baselineGoals), Figures::format("W/D/L %d/%d/%d (learner's matches)", s.wins, s.draws, s.losses));
    row(out, "shots / match", perMatch(s.shots.learner, "%.2f"), perMatch(s.shots.baseline, "%.2f"));
    row(out, "possession", perMatch(s.possession.learner, "%.3f"), perMatch(s.possession.baseline, "%.3f"));
  }

}

int HeadToHeadReport::evaluate(const HeadToHeadOptions& options)
{
  const std::string baselineFile = options.baseline.empty() ? options.setup.configDirectory + "/Policies/mcsdaImitation.cfg" : options.baseline;
  const DefenderPolicy baseline = PolicyFile::read(baselineFile);
  std::vector<DefenderPolicy> learners;
  for(const std::string& file : options.policies)
    learners.push_back(PolicyFile::read(file));
  const SimModel model = SimModel::build(SceneLoader::load(options.setup.scene), options.setup.configDirectory);
  std::vector<std::uint64_t> seeds;
  for(int s = 0; s < options.matches; ++s)
    seeds.push_back(options.setup.seed + static_cast<std::uint64_t>(s));
  const auto start = std::chrono::steady_clock::now();
  Progress progress(options.quiet);
  const auto results = HeadToHead::play(options.setup, model, learners, baseline, seeds, options.threads, options.traces,
    [&](std::size_t done, std::size_t total) { progress.show(Figures::format("match %zu of %zu", done, total)); });
  progress.finish();

  Results out(options.json);
  const unsigned long long first = options.setup.seed, last = first + static_cast<unsigned long long>(options.matches) - 1;
  out.print("Head-to-head (seeds %llu-%llu, each played with the sides swapped): the learner's team (%s, the POLICY's defender) against the baseline's team (%s, "
            "defender %s)\n\n",
    first, last, options.setup.scenarios[0].c_str(), options.setup.scenarios[1].c_str(), baselineFile.c_str());
  nlohmann::json configurations = nlohmann::json::array();
  std::vector<HeadToHeadSummary> summaries;
  bool clipped = false;
  for(std::size_t p = 0; p < learners.size(); ++p)
  {
    summaries.push_back(HeadToHeadSummaries::summarise(results[p]));
    const HeadToHeadSummary& s = summaries.back();
    printTable(out, options.policies[p], s);
    out.print("\n");
    configurations.push_back(json(options.policies[p], s, results[p], options.traces));
    clipped = clipped || s.reward.learner.clipped || s.reward.baseline.clipped || s.rewardDifference.clipped || s.possession.learner.clipped || s.possession.baseline.clipped;
  }
  for(std::size_t p = 0; p < learners.size(); ++p)
    out.print("%s: %s\n", options.policies[p].c_str(), IntervalOutput::verdict(summaries[p].rewardDifference, "the learner's reward", "paired difference", "seed", "seeds").c_str());
  out.print("%s\n", intervalMethods);
  if(clipped)
    out.print("*: the t-interval passes a bound of the quantity and is clipped to it\n");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.text() << Figures::seconds(seconds) << " wall on " << Figures::count(options.threads, "thread", "threads") << "\n";
  out.write({{"mode", "headToHead"}, {"seeds", seeds}, {"matchesPerPolicy", 2 * options.matches},
    {"scenarios", {{"learner", options.setup.scenarios[0]}, {"baseline", options.setup.scenarios[1]}}}, {"baseline", baselineFile}, {"intervals", intervalMethods},
    {"configurations", configurations}, {"wallSeconds", seconds}});
  return CommandLine::done;
}
