/**
 * @file Learning/Report/ReportData.cpp
 */

#include "ReportData.h"
#include <algorithm>
#include <set>

namespace
{
  using Json = nlohmann::json;

  /** mean, low, high of a {"mean", "low", "high"} interval (null for a bound without interval). */
  std::vector<Json> interval(const Json& value)
  {
    return {value.at("mean").get<double>(), value.at("low").is_null() ? Json() : Json(value.at("low").get<double>()),
      value.at("high").is_null() ? Json() : Json(value.at("high").get<double>())};
  }

  Json table(const std::vector<std::string>& columns) { return {{"columns", columns}, {"rows", Json::array()}}; }

  void append(std::vector<Json>& row, const std::vector<Json>& values) { row.insert(row.end(), values.begin(), values.end()); }

  /** A stage's rows sorted by iteration: (iteration, element), the iteration from the element's file name under `key`. */
  std::vector<std::pair<int, const Json*>> byIteration(const std::string& file, const Json& elements, const char* key)
  {
    std::vector<std::pair<int, const Json*>> rows;
    for(const Json& element : elements)
    {
      const std::string policy = element.at(key).get<std::string>();
      const int iteration = ReportInputs::iterationOf(policy);
      if(iteration < 0)
        throw ReportInputError(file, "policy " + policy + ": no iteration in its name (mcsdaImitation.cfg is 0, mcsdaIteration<i>.cfg is i)");
      if(std::any_of(rows.begin(), rows.end(), [&](const auto& row) { return row.first == iteration; }))
        throw ReportInputError(file, "policy " + policy + ": a second policy of iteration " + std::to_string(iteration));
      rows.emplace_back(iteration, &element);
    }
    std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    return rows;
  }

  /** Fig. 3, Fig. 4, Table 1 and the other head-to-head figures, as tables named NAME + suffix. */
  void headToHeadTables(const std::string& file, const Json& stage, Json& tables, const std::string& suffix)
  {
    Json fig3 = table({"iteration", "learnerMean", "learnerLow", "learnerHigh", "baselineMean", "baselineLow", "baselineHigh", "differenceMean", "differenceLow", "differenceHigh"});
    Json fig4 = table({"iteration", "learnerSum", "baselineSum", "learnerMean", "learnerLow", "learnerHigh", "baselineMean", "baselineLow", "baselineHigh", "ratio", "ratioLow", "ratioHigh"});
    Json table1 = table({"iteration", "learnerGoals", "baselineGoals", "wins", "draws", "losses", "differenceMean", "differenceLow", "differenceHigh"});
    Json other = table({"iteration", "pairs", "matches", "learnerShots", "baselineShots", "learnerPossession", "baselinePossession", "learnerTeamInterceptions", "baselineTeamInterceptions"});
    for(const auto& [iteration, configuration] : byIteration(file, stage.at("configurations"), "policy"))
    {
      const Json& c = *configuration;
      std::vector<Json> row = {iteration};
      for(const char* side : {"learner", "baseline", "difference"})
        append(row, interval(c.at("reward").at(side)));
      fig3["rows"].push_back(row);
      const Json& interceptions = c.at("interceptions");
      const Json& ratio = interceptions.at("ratio");
      row = {iteration, interceptions.at("learnerSum").get<long long>(), interceptions.at("baselineSum").get<long long>()};
      append(row, interval(interceptions.at("learner")));
      append(row, interval(interceptions.at("baseline")));
      append(row, {ratio.at("value"), ratio.at("low"), ratio.at("high")});
      fig4["rows"].push_back(row);
      const Json& goals = c.at("goals");
      row = {iteration, goals.at("learnerSum").get<long long>(), goals.at("baselineSum").get<long long>(), goals.at("wins").get<long long>(), goals.at("draws").get<long long>(),
        goals.at("losses").get<long long>()};
      append(row, interval(goals.at("difference")));
      table1["rows"].push_back(row);
      other["rows"].push_back(Json::array({iteration, c.at("pairs").get<long long>(), c.at("matches").get<long long>(), c.at("shots").at("learner").at("mean").get<double>(),
        c.at("shots").at("baseline").at("mean").get<double>(), c.at("possession").at("learner").at("mean").get<double>(),
        c.at("possession").at("baseline").at("mean").get<double>(), c.at("teamInterceptions").at("learner").at("mean").get<double>(),
        c.at("teamInterceptions").at("baseline").at("mean").get<double>()}));
    }
    tables["fig3Reward" + suffix] = fig3;
    tables["fig4Interceptions" + suffix] = fig4;
    tables["table1Scores" + suffix] = table1;
    tables["headToHead" + suffix] = other;
  }

  void initialisationTables(const std::string& file, const Json& stage, Json& tables)
  {
    const Json& configurations = stage.at("configurations");
    if(configurations.size() != 1)
      throw ReportInputError(file, "configurations: " + std::to_string(configurations.size()) + " instead of 1 (initialised against non-initialised)");
    const Json& c = configurations.at(0);
    std::vector<std::vector<double>> initialised, none;
    for(const Json& match : c.at("perMatch"))
    {
      initialised.push_back(match.at("learner").at("trace").get<std::vector<double>>());
      none.push_back(match.at("baseline").at("trace").get<std::vector<double>>());
    }
    const std::vector<double> a = ReportData::centredMovingAverage(ReportData::meanPerSecond(initialised), ReportData::movingAverageSeconds);
    const std::vector<double> b = ReportData::centredMovingAverage(ReportData::meanPerSecond(none), ReportData::movingAverageSeconds);
    Json fig5 = table({"second", "initialised", "nonInitialised"});
    for(std::size_t k = 0; k < std::max(a.size(), b.size()); ++k)
      fig5["rows"].push_back(Json::array({k, k < a.size() ? Json(a[k]) : Json(), k < b.size() ? Json(b[k]) : Json()}));
    tables["fig5Initialisation"] = fig5;

    Json summary = table({"learner", "matches", "rewardMean", "rewardLow", "rewardHigh", "interceptionsMean", "interceptionsLow", "interceptionsHigh", "goalsMean", "goalsLow", "goalsHigh"});
    const std::pair<const char*, const char*> sides[] = {{"initialised", "learner"}, {"nonInitialised", "baseline"}, {"difference", "difference"}};
    for(const auto& [name, side] : sides)
    {
      std::vector<Json> row = {name, c.at("matches").get<long long>()};
      for(const char* quantity : {"reward", "interceptions", "goals"})
        append(row, interval(c.at(quantity).at(side)));
      summary["rows"].push_back(row);
    }
    tables["fig5Summary"] = summary;
  }

  /** iteration, meanValue of a train stage's perIteration. */
  std::map<int, double> meanValues(const Json& stage)
  {
    std::map<int, double> values;
    for(const Json& entry : stage.at("perIteration"))
      values[entry.at("iteration").get<int>()] = entry.at("meanValue").get<double>();
    return values;
  }

  /** Rows of an evaluate stage (normal mode) by iteration: reward and difference with CIs, interceptions, goals. */
  Json evaluationTable(const std::string& file, const Json& stage)
  {
    Json result = table({"iteration", "rewardMean", "rewardLow", "rewardHigh", "differenceMean", "differenceLow", "differenceHigh", "defenderInterceptions", "teamInterceptions",
      "goalsScored", "goalsConceded"});
    for(const auto& [iteration, policy] : byIteration(file, stage.at("policies"), "file"))
    {
      std::vector<Json> row = {iteration};
      append(row, interval(policy->at("reward")));
      append(row, policy->at("difference").is_null() ? std::vector<Json>(3) : interval(policy->at("difference")));
      append(row, {policy->at("defenderInterceptions").get<double>(), policy->at("teamInterceptions").get<double>(), policy->at("goalsScored").get<long long>(), policy->at("goalsConceded").get<long long>()});
      result["rows"].push_back(row);
    }
    return result;
  }

  /**
   * The heat maps of where the defender stood (DefenderDiagnosis) with the baseline policy and the
   * last iteration of an evaluate stage: per cell its centre and each one's share of the samples, %.
   */
  Json heatMapTable(const std::string& file, const Json& stage)
  {
    const auto ordered = byIteration(file, stage.at("policies"), "file");
    Json result = table({"x", "y", "baselineOnField", "lastOnField", "baselineFromBall", "lastFromBall"});
    const Json& first = ordered.front().second->at("diagnosis");
    const Json& last = ordered.back().second->at("diagnosis");
    const int columns = first.at("columns").get<int>(), rows = first.at("rows").get<int>();
    const double cell = first.at("cellSize").get<double>();
    const auto share = [&](const Json& diagnosis, const char* map, int row, int column) {
      const Json& grid = diagnosis.at(map);
      double total = 0.;
      for(const Json& cells : grid)
        for(const Json& count : cells)
          total += count.get<double>();
      return total > 0. ? Json(100. * grid.at(row).at(column).get<double>() / total) : Json(0.);
    };
    for(int row = 0; row < rows; ++row)
      for(int column = 0; column < columns; ++column)
        result["rows"].push_back(Json::array({(column + 0.5 - columns / 2.) * cell, (row + 0.5 - rows / 2.) * cell, share(first, "onField", row, column), share(last, "onField", row, column),
          share(first, "fromBall", row, column), share(last, "fromBall", row, column)}));
    return result;
  }

  /** Runs a table's computation; nlohmann's errors (a key missing, a wrong type) name the file. */
  template<typename Job>
  void fromStage(const ReportInput& input, const std::string& stage, Job job)
  {
    try
    {
      job(input.stages.at(stage));
    }
    catch(const nlohmann::json::exception& error)
    {
      throw ReportInputError(input.files.at(stage), ReportInputs::plainMessage(error));
    }
  }
}

const char* const ReportData::presetSuffix = "GoalSide";

const char* const ReportData::tableNames[18] = {"fig3Reward", "fig4Interceptions", "table1Scores", "headToHead", "fig5Initialisation", "fig5Summary", "learningCurves",
  "learningCurveEvaluations", "expert", "otherOpponent", "defenderHeatMaps", "fig3RewardGoalSide", "fig4InterceptionsGoalSide", "table1ScoresGoalSide", "headToHeadGoalSide",
  "expertGoalSide", "otherOpponentGoalSide", "defenderHeatMapsGoalSide"};

std::vector<double> ReportData::meanPerSecond(const std::vector<std::vector<double>>& traces)
{
  std::vector<double> sums, counts;
  for(const std::vector<double>& trace : traces)
    for(std::size_t k = 0; k < trace.size(); ++k)
    {
      if(k >= sums.size())
      {
        sums.resize(k + 1);
        counts.resize(k + 1);
      }
      sums[k] += trace[k];
      ++counts[k];
    }
  for(std::size_t k = 0; k < sums.size(); ++k)
    sums[k] /= counts[k];
  return sums;
}

std::vector<double> ReportData::centredMovingAverage(const std::vector<double>& values, int window)
{
  const long long n = static_cast<long long>(values.size());
  std::vector<double> averages;
  for(long long k = 0; k < n; ++k)
  {
    const long long first = std::max(0LL, k - window / 2), last = std::min(n - 1, k + window / 2 - 1);
    double sum = 0.;
    for(long long i = first; i <= last; ++i)
      sum += values[i];
    averages.push_back(last >= first ? sum / static_cast<double>(last - first + 1) : values[k]);
  }
  return averages;
}

nlohmann::json ReportData::tables(const ReportInput& input)
{
  Json tables = Json::object();
  fromStage(input, "headToHead", [&](const Json& stage) { headToHeadTables(input.files.at("headToHead"), stage, tables, ""); });
  const std::string preset = presetSuffix, presetHeadToHead = "headToHead" + preset;
  if(input.has(presetHeadToHead))
    fromStage(input, presetHeadToHead, [&](const Json& stage) { headToHeadTables(input.files.at(presetHeadToHead), stage, tables, preset); });
  if(input.has("initialisation"))
    fromStage(input, "initialisation", [&](const Json& stage) { initialisationTables(input.files.at("initialisation"), stage, tables); });

  std::map<int, double> initialised, none;
  fromStage(input, "train", [&](const Json& stage) { initialised = meanValues(stage); });
  if(input.has("trainNone"))
    fromStage(input, "trainNone", [&](const Json& stage) { none = meanValues(stage); });
  std::set<int> iterations;
  for(const auto& [iteration, value] : initialised)
    iterations.insert(iteration);
  for(const auto& [iteration, value] : none)
    iterations.insert(iteration);
  // Each learner's values in the order of its iterations, and their moving average, by iteration.
  const auto smoothed = [](const std::map<int, double>& values) {
    std::vector<double> ordered;
    for(const auto& [iteration, value] : values)
      ordered.push_back(value);
    const std::vector<double> average = ReportData::centredMovingAverage(ordered, ReportData::movingAverageIterations);
    std::map<int, double> result;
    std::size_t i = 0;
    for(const auto& [iteration, value] : values)
      result[iteration] = average[i++];
    return result;
  };
  std::map<int, double> initialisedAverage = smoothed(initialised), noneAverage = smoothed(none);
  const auto cell = [](std::map<int, double>& values, int iteration) { return values.count(iteration) ? Json(values[iteration]) : Json(); };
  Json curves = table({"iteration", "initialisedMeanValue", "nonInitialisedMeanValue", "initialisedMovingAverage", "nonInitialisedMovingAverage"});
  for(int iteration : iterations)
    curves["rows"].push_back(Json::array({iteration, cell(initialised, iteration), cell(none, iteration), cell(initialisedAverage, iteration), cell(noneAverage, iteration)}));
  tables["learningCurves"] = curves;

  if(input.has("curveInitialised") && input.has("curveNone"))
  {
    Json a, b;
    fromStage(input, "curveInitialised", [&](const Json& stage) { a = evaluationTable(input.files.at("curveInitialised"), stage); });
    fromStage(input, "curveNone", [&](const Json& stage) { b = evaluationTable(input.files.at("curveNone"), stage); });
    std::map<int, std::vector<Json>> rewards[2];
    for(int s = 0; s < 2; ++s)
      for(const Json& row : (s == 0 ? a : b).at("rows"))
        rewards[s][row.at(0).get<int>()] = {row.at(1), row.at(2), row.at(3)};
    std::set<int> evaluated;
    for(const auto& side : rewards)
      for(const auto& [iteration, reward] : side)
        evaluated.insert(iteration);
    Json evaluations = table({"iteration", "initialisedMean", "initialisedLow", "initialisedHigh", "nonInitialisedMean", "nonInitialisedLow", "nonInitialisedHigh"});
    for(int iteration : evaluated)
    {
      std::vector<Json> row = {iteration};
      for(auto& side : rewards)
        append(row, side.count(iteration) ? side[iteration] : std::vector<Json>(3));
      evaluations["rows"].push_back(row);
    }
    tables["learningCurveEvaluations"] = evaluations;
  }
  for(const std::string& suffix : {std::string(), preset})
  {
    for(const std::string& stage : {"expert" + suffix, "otherOpponent" + suffix})
      if(input.has(stage))
        fromStage(input, stage, [&](const Json& json) { tables[stage] = evaluationTable(input.files.at(stage), json); });
    // Stages of an evaluate from before the diagnosis have none.
    const std::string expert = "expert" + suffix;
    if(input.has(expert))
      fromStage(input, expert, [&](const Json& json) {
        if(!json.at("policies").empty() && json.at("policies").at(0).contains("diagnosis"))
          tables["defenderHeatMaps" + suffix] = heatMapTable(input.files.at(expert), json);
      });
  }
  return tables;
}
