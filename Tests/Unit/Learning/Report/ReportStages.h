/**
 * @file ReportStages.h
 *
 * A small synthetic pipeline folder for the tests of mcsda report: the stage outputs in the shapes
 * the pipeline's stages write (Docs/Report.md), with hand-chosen numbers.
 */

#pragma once

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace ReportStages
{
  using Json = nlohmann::json;

  inline Json interval(double mean, double spread) { return {{"mean", mean}, {"low", mean - spread}, {"high", mean + spread}, {"clipped", false}, {"count", 4}}; }

  inline Json side(double reward, const std::vector<double>& trace)
  {
    Json json = {{"reward", reward}, {"interceptions", 3}, {"teamInterceptions", 5}, {"goals", 1}, {"shots", 2}, {"possession", 0.5}};
    if(!trace.empty())
      json["trace"] = trace;
    return json;
  }

  /** One configuration of a head-to-head stage for the policy of that iteration; traces for the perMatch sides if given. */
  inline Json configuration(const std::string& policy, int iteration, const std::vector<std::vector<double>>& traces = {})
  {
    Json perMatch = Json::array();
    for(std::size_t m = 0; m < std::max<std::size_t>(2, traces.size() / 2); ++m)
      perMatch.push_back({{"seed", 5001}, {"learnerTeam", m % 2}, {"learner", side(0.9, traces.empty() ? std::vector<double>() : traces[2 * m])},
        {"baseline", side(0.8, traces.empty() ? std::vector<double>() : traces[2 * m + 1])}});
    return {{"policy", policy}, {"pairs", 1}, {"matches", 2},
      {"reward", {{"learner", interval(0.8 + iteration / 10000., 0.02)}, {"baseline", interval(0.75, 0.02)}, {"difference", {{"mean", 0.05}, {"low", nullptr}, {"high", nullptr}, {"clipped", false}, {"count", 1}}}}},
      {"interceptions", {{"learner", interval(20, 2)}, {"baseline", interval(9, 2)}, {"difference", interval(11, 3)}, {"learnerSum", 40}, {"baselineSum", 18}, {"ratio", {{"value", 40. / 18.}, {"low", 1.5}, {"high", 3.25}, {"method", "bootstrap"}}}}},
      {"teamInterceptions", {{"learner", interval(30, 3)}, {"baseline", interval(28, 3)}}},
      {"goals", {{"learnerSum", 3}, {"baselineSum", 2}, {"learner", interval(1.5, 1)}, {"baseline", interval(1, 1)}, {"difference", interval(0.5, 1.25)}, {"wins", 1}, {"draws", 1}, {"losses", 0}}},
      {"shots", {{"learner", interval(4, 1)}, {"baseline", interval(3, 1)}}}, {"possession", {{"learner", interval(0.55, 0.1)}, {"baseline", interval(0.45, 0.1)}}},
      {"perMatch", perMatch}};
  }

  inline Json headToHead(const Json& configurations)
  {
    return {{"mode", "headToHead"}, {"seeds", Json::array({5001})}, {"matchesPerPolicy", 2}, {"scenarios", {{"learner", "MCSDA"}, {"baseline", "MCSDA"}}}, {"baseline", "Config/Policies/mcsdaImitation.cfg"},
      {"intervals", "Student t"}, {"configurations", configurations}, {"wallSeconds", 1.5}};
  }

  inline Json train(int iterations)
  {
    Json perIteration = Json::array();
    for(int i = 1; i <= iterations; ++i)
      perIteration.push_back({{"iteration", i}, {"meanValue", 0.5 + 0.01 * i}});
    return {{"iterations", iterations}, {"iterationsThisRun", iterations}, {"seed", 1}, {"samples", 100}, {"policy", "p.cfg"}, {"wallSeconds", 2.5}, {"timings", Json::object()},
      {"written", Json::array()}, {"rollInLogs", 0}, {"perIteration", perIteration}};
  }

  /**
   * A defender's diagnosis on a 2 x 2 grid of 1000 mm cells: on the field 1 sample in each cell but
   * the last policy's 3 in cell (1, 0); relative to the ball all 4 samples in cell (0, 1).
   */
  inline Json diagnosis(bool last)
  {
    return {{"cellSize", 1000}, {"columns", 2}, {"rows", 2}, {"onField", Json::array({Json::array({1, last ? 3 : 1}), Json::array({1, 1})})},
      {"fromBall", Json::array({Json::array({0, 0}), Json::array({4, 0})})}, {"concededGoals", Json::array()}};
  }

  /** An evaluate stage (normal mode) of the policies, the first the baseline. */
  inline Json evaluation(const std::vector<std::string>& files)
  {
    Json policies = Json::array();
    for(std::size_t p = 0; p < files.size(); ++p)
      policies.push_back({{"file", files[p]}, {"baseline", p == 0}, {"reward", interval(0.7 + 0.01 * p, 0.02)}, {"defenderInterceptions", 7.5}, {"teamInterceptions", 20.25},
        {"goalsScored", 1}, {"goalsConceded", 2}, {"difference", p == 0 ? Json() : interval(0.01 * p, 0.02)}, {"diagnosis", diagnosis(p + 1 == files.size())}});
    return {{"matches", 2}, {"seeds", Json::array({1, 2})}, {"scenarios", Json::array({"MCSDA", "DirectAttack"})}, {"policies", policies}, {"wallSeconds", 1}};
  }

  inline void write(const std::filesystem::path& file, const Json& json)
  {
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file) << json.dump(2);
  }

  /**
   * Writes the required stages (collect, train with 3 iterations, headToHead of iterations 100 and 200)
   * and the initialisation stage (two matches, traces of 3 and 2 seconds) into DIR/stages.
   */
  inline void writeFolder(const std::filesystem::path& directory)
  {
    write(directory / "stages/collect.json", {{"demonstrations", 50}, {"matches", 2}, {"accuracy", 0.9}});
    write(directory / "stages/train.json", train(3));
    write(directory / "stages/headToHead.json", headToHead(Json::array({configuration("out/mcsdaIteration200.cfg", 200), configuration("out/mcsdaIteration100.cfg", 100)})));
    write(directory / "stages/initialisation.json", headToHead(Json::array({configuration("init/mcsdaIteration300.cfg", 300, {{1, 2, 3}, {0, 0, 0}, {3, 4}, {1, 1}})})));
  }

  /**
   * The optional stages writeFolder leaves out: trainNone (2 iterations), expert, otherOpponent,
   * curveInitialised, curveNone, and the goalSide preset's trainGoalSide, headToHeadGoalSide (iteration
   * 100), expertGoalSide, otherOpponentGoalSide.
   */
  inline void writeOptionalStages(const std::filesystem::path& directory)
  {
    write(directory / "stages/trainNone.json", train(2));
    for(const char* stage : {"expert", "otherOpponent"})
      write(directory / "stages" / (std::string(stage) + ".json"), evaluation({"Config/Policies/mcsdaImitation.cfg", "out/mcsdaIteration100.cfg"}));
    write(directory / "stages/curveInitialised.json", evaluation({"init/mcsdaImitation.cfg", "init/mcsdaIteration50.cfg"}));
    write(directory / "stages/curveNone.json", evaluation({"none/mcsdaIteration0.cfg", "none/mcsdaIteration100.cfg"}));
    // The second preset's stages (goalSide).
    write(directory / "stages/trainGoalSide.json", train(3));
    write(directory / "stages/headToHeadGoalSide.json", headToHead(Json::array({configuration("goal/mcsdaIteration100.cfg", 100)})));
    for(const char* stage : {"expertGoalSide", "otherOpponentGoalSide"})
      write(directory / "stages" / (std::string(stage) + ".json"), evaluation({"goal/mcsdaImitation.cfg", "goal/mcsdaIteration100.cfg"}));
  }
}
