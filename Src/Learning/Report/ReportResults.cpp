/**
 * @file Learning/Report/ReportResults.cpp
 */

#include "ReportResults.h"
#include "ReportData.h"
#include "ReportFigures.h"
#include <algorithm>
#include <cstdio>

const ReportResults::PaperScore ReportResults::paperTable1[5] = {{100, 2, 3}, {200, 3, 2}, {300, 0, 1}, {400, 1, 1}, {500, 1, 1}};

namespace
{
  using Json = nlohmann::json;

  /** "a, b, c" of a table's column. */
  std::string column(const Json& table, std::size_t index)
  {
    std::string text;
    for(const Json& row : table.at("rows"))
      text += (text.empty() ? "" : ", ") + ReportResults::figure(row.at(index));
    return text;
  }

  /** How many rows have a number above `bound` in the column. */
  int above(const Json& table, std::size_t index, double bound)
  {
    int count = 0;
    for(const Json& row : table.at("rows"))
      count += row.at(index).is_number() && row.at(index).get<double>() > bound;
    return count;
  }

  /** How many rows rise over the row before in the column. */
  int rises(const Json& table, std::size_t index)
  {
    int count = 0;
    const Json& rows = table.at("rows");
    for(std::size_t r = 1; r < rows.size(); ++r)
      count += rows[r].at(index).get<double>() > rows[r - 1].at(index).get<double>();
    return count;
  }

  Json claim(const char* figure, const char* paper, const std::string& ours) { return {{"figure", figure}, {"paper", paper}, {"ours", ours}}; }

  Json claims(const Json& tables)
  {
    const Json& fig3 = tables.at("fig3Reward");
    const Json& fig4 = tables.at("fig4Interceptions");
    const Json& table1 = tables.at("table1Scores");
    const std::string iterations = "iterations " + column(fig3, 0) + ": ";
    const std::string steps = std::to_string(fig3.at("rows").empty() ? 0 : fig3.at("rows").size() - 1);
    const std::string count = std::to_string(fig3.at("rows").size());
    Json result = Json::array();
    result.push_back(claim("Fig. 3", "the learner's reward rises steadily with the iterations",
      iterations + "learner's reward " + column(fig3, 1) + " (rises in " + std::to_string(rises(fig3, 1)) + " of " + steps + " steps)"));
    result.push_back(claim("Fig. 3", "the learner's reward stays above the non-learner's",
      iterations + "difference " + column(fig3, 7) + "; its 95 % CI lies above 0 at " + std::to_string(above(fig3, 8, 0.)) + " of " + count + " iterations"));
    result.push_back(claim("Fig. 4", "the learner intercepts more than twice as many balls as the non-learner",
      iterations + "ratio " + column(fig4, 9) + "; its 95 % CI lies above 2 at " + std::to_string(above(fig4, 10, 2.)) + " of " + count + " iterations"));
    result.push_back(claim("Table 1", "the opponent's (the non-learning team's) goals fall with the iterations",
      iterations + "non-learning team's goals " + column(table1, 2) + " (learning team's " + column(table1, 1) + ")"));
    if(tables.contains("fig5Summary"))
    {
      const Json& difference = tables.at("fig5Summary").at("rows").at(2);
      const bool above = difference.at(3).is_number() && difference.at(3).get<double>() > 0.;
      const bool below = difference.at(4).is_number() && difference.at(4).get<double>() < 0.;
      result.push_back(claim("Fig. 5", "initialisation significantly improves learning",
        "reward difference initialised - non-initialised " + ReportResults::figure(difference.at(2)) + " [" + ReportResults::figure(difference.at(3)) + ", " +
          ReportResults::figure(difference.at(4)) + "] (paired per seed, " + ReportResults::figure(difference.at(1)) + " matches): " +
          (above      ? "above 0, the initialised learner's reward is higher (significant at 95 %)"
              : below ? "below 0, the non-initialised learner's reward is higher (significant at 95 %)"
                      : "includes 0 (no difference significant at 95 %)")));
    }
    else
      result.push_back(claim("Fig. 5", "initialisation significantly improves learning", "not run"));
    return result;
  }

  Json training(const ReportInput& input, const char* stage)
  {
    if(!input.has(stage))
      return nullptr;
    const Json& json = input.stages.at(stage);
    return {{"iterations", json.at("iterations")}, {"samples", json.at("samples")}, {"seed", json.at("seed")}, {"init", json.value("init", stage == std::string("train") ? "imitation" : "none")},
      {"wallSeconds", json.at("wallSeconds")}};
  }
}

std::string ReportResults::figure(const nlohmann::json& value)
{
  if(value.is_null())
    return "–";
  if(value.is_number_integer())
    return value.dump();
  if(value.is_number())
  {
    char text[32];
    std::snprintf(text, sizeof(text), "%.4g", value.get<double>());
    return text;
  }
  return value.is_string() ? value.get<std::string>() : value.dump();
}

nlohmann::json ReportResults::build(const ReportInput& input, const nlohmann::json& tables, const std::vector<std::string>& figures)
{
  Json stages = Json::object();
  for(const auto& [name, file] : input.files)
    stages[name] = input.has(name);
  Json drawn = Json::array();
  for(const ReportFigure& figure : ReportFigures::all())
    if(std::find(figures.begin(), figures.end(), figure.name) != figures.end())
      drawn.push_back({{"name", figure.name}, {"title", figure.title}, {"png", "figures/" + std::string(figure.name) + ".png"}, {"svg", "figures/" + std::string(figure.name) + ".svg"}});
  Json paper = {{"columns", {"iteration", "learningGoals", "nonLearningGoals"}}, {"rows", Json::array()}};
  for(const PaperScore& score : paperTable1)
    paper["rows"].push_back({score.iteration, score.learning, score.nonLearning});
  Json result;
  try
  {
    const Json& collect = input.stages.at("collect");
    result["collect"] = {{"demonstrations", collect.at("demonstrations")}, {"matches", collect.at("matches")}, {"accuracy", collect.at("accuracy")}};
  }
  catch(const nlohmann::json::exception& error)
  {
    throw ReportInputError(input.files.at("collect"), ReportInputs::plainMessage(error));
  }
  for(const char* stage : {"train", "trainNone"})
    try
    {
      result[stage == std::string("train") ? "trainInitialised" : "trainNonInitialised"] = training(input, stage);
    }
    catch(const nlohmann::json::exception& error)
    {
      throw ReportInputError(input.files.at(stage), ReportInputs::plainMessage(error));
    }
  try
  {
    const Json& headToHead = input.stages.at("headToHead");
    const std::vector<long long> seeds = headToHead.at("seeds").get<std::vector<long long>>();
    result["headToHead"] = {{"matchesPerPolicy", headToHead.at("matchesPerPolicy")}, {"baseline", headToHead.at("baseline")}, {"intervals", headToHead.at("intervals")},
      {"seeds", seeds.empty() ? std::string("none") : std::to_string(seeds.front()) + "-" + std::to_string(seeds.back())}};
  }
  catch(const nlohmann::json::exception& error)
  {
    throw ReportInputError(input.files.at("headToHead"), ReportInputs::plainMessage(error));
  }
  result["stages"] = stages;
  result["video"] = input.video ? Json(ReportInputs::videoPath) : Json();
  result["movingAverageSeconds"] = ReportData::movingAverageSeconds;
  result["tables"] = tables;
  result["paper"] = {{"table1", paper}};
  result["claims"] = claims(tables);
  result["figures"] = drawn;
  result["run"] = input.run;
  return result;
}
