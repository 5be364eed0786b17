/**
 * @file Learning/Report/ReportPage.cpp
 */

#include "ReportPage.h"
#include "ReportResults.h"
#include <cctype>

namespace
{
  using Json = nlohmann::json;

  const char* const style = "body{font-family:sans-serif;max-width:72em;margin:2em auto;padding:0 1em;color:#222;line-height:1.4}"
                            "table{border-collapse:collapse;margin:0.5em 0 1.5em}th,td{border:1px solid #bbb;padding:0.25em 0.6em;text-align:right}"
                            "th{background:#eee}td.text,th.text{text-align:left}figure{margin:1em 0}img{max-width:100%;border:1px solid #ddd}"
                            "code,pre{background:#f4f4f4;padding:0.1em 0.3em}pre{padding:0.6em;overflow-x:auto}.missing{color:#a00}";

  /** "learnerMean" -> "learner mean". */
  std::string words(const std::string& name)
  {
    std::string text;
    for(char c : name)
      text += std::isupper(static_cast<unsigned char>(c)) ? std::string(" ") + static_cast<char>(std::tolower(static_cast<unsigned char>(c))) : std::string(1, c);
    return text;
  }

  bool endsWith(const std::string& text, const std::string& end) { return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0; }

  /** A table as HTML; columns XMean, XLow, XHigh as one "mean [low, high]" column X. */
  std::string table(const Json& data)
  {
    const std::vector<std::string> columns = data.at("columns").get<std::vector<std::string>>();
    std::vector<std::pair<std::string, std::size_t>> shown; // header, first column; an interval spans three
    std::vector<bool> interval;
    for(std::size_t c = 0; c < columns.size(); ++c)
    {
      const std::string& name = columns[c];
      const bool triple = endsWith(name, "Mean") && c + 2 < columns.size() && columns[c + 1] == name.substr(0, name.size() - 4) + "Low" &&
        columns[c + 2] == name.substr(0, name.size() - 4) + "High";
      shown.emplace_back(words(triple ? name.substr(0, name.size() - 4) : name) + (triple ? " [95 % CI]" : ""), c);
      interval.push_back(triple);
      if(triple)
        c += 2;
    }
    std::string html = "<table><tr>";
    for(const auto& [header, c] : shown)
      html += "<th>" + ReportPage::escape(header) + "</th>";
    html += "</tr>\n";
    for(const Json& row : data.at("rows"))
    {
      html += "<tr>";
      for(std::size_t s = 0; s < shown.size(); ++s)
      {
        const std::size_t c = shown[s].second;
        const std::string cell = interval[s] ? ReportResults::figure(row.at(c)) + " [" + ReportResults::figure(row.at(c + 1)) + ", " + ReportResults::figure(row.at(c + 2)) + "]"
                                             : ReportResults::figure(row.at(c));
        html += std::string(row.at(c).is_string() ? "<td class=\"text\">" : "<td>") + ReportPage::escape(cell) + "</td>";
      }
      html += "</tr>\n";
    }
    return html + "</table>\n";
  }

  std::string notRun(const std::string& what) { return "<p class=\"missing\">" + ReportPage::escape(what) + ": not run.</p>\n"; }

  /** A table of results.json's tables under a heading, with a link to its CSV, or "not run". */
  std::string section(const Json& results, const std::string& name, const std::string& heading)
  {
    const Json& tables = results.at("tables");
    if(!tables.contains(name))
      return "<h3>" + ReportPage::escape(heading) + "</h3>\n" + notRun(heading);
    return "<h3>" + ReportPage::escape(heading) + "</h3>\n" + table(tables.at(name)) + "<p>Data: <a href=\"data/" + name + ".csv\">data/" + name + ".csv</a></p>\n";
  }

  std::string figures(const Json& results)
  {
    std::string html;
    for(const Json& figure : results.at("figures"))
    {
      const std::string name = figure.at("name").get<std::string>(), title = ReportPage::escape(figure.at("title").get<std::string>());
      html += "<figure><img src=\"" + figure.at("png").get<std::string>() + "\" alt=\"" + title + "\"><figcaption>" + title;
      if(name == "fig5Initialisation")
        html += " (the reward per second averaged over the matches, then a centred moving average over " + std::to_string(results.at("movingAverageSeconds").get<int>()) + " s)";
      html += ". <a href=\"" + figure.at("svg").get<std::string>() + "\">SVG</a>, script <a href=\"figures/" + name + ".gp\">figures/" + name + ".gp</a></figcaption></figure>\n";
    }
    return html.empty() ? notRun("Figures") : html;
  }

  /** The paper's Table 1 beside ours. */
  std::string table1(const Json& results)
  {
    Json joined = {{"columns", {"iteration", "oursLearningGoals", "oursNonLearningGoals", "paperLearningGoals", "paperNonLearningGoals"}}, {"rows", Json::array()}};
    for(const Json& paper : results.at("paper").at("table1").at("rows"))
    {
      Json row = {paper.at(0), nullptr, nullptr, paper.at(1), paper.at(2)};
      for(const Json& ours : results.at("tables").at("table1Scores").at("rows"))
        if(ours.at(0) == paper.at(0))
          row = {paper.at(0), ours.at(1), ours.at(2), paper.at(1), paper.at(2)};
      joined["rows"].push_back(row);
    }
    return "<h3>Table 1: the scores, ours (sums over all matches) beside the paper's (one match each)</h3>\n" + table(joined);
  }

  std::string claims(const Json& results)
  {
    std::string html = "<table><tr><th class=\"text\">figure</th><th class=\"text\">the paper</th><th class=\"text\">ours</th></tr>\n";
    for(const Json& claim : results.at("claims"))
      html += "<tr><td class=\"text\">" + ReportPage::escape(claim.at("figure").get<std::string>()) + "</td><td class=\"text\">" + ReportPage::escape(claim.at("paper").get<std::string>()) +
        "</td><td class=\"text\">" + ReportPage::escape(claim.at("ours").get<std::string>()) + "</td></tr>\n";
    return html + "</table>\n";
  }

  std::string whatRan(const Json& results)
  {
    std::string html = "<ul>";
    const Json& collect = results.at("collect");
    html += "<li>Demonstrations: " + ReportResults::figure(collect.at("demonstrations")) + " from " + ReportResults::figure(collect.at("matches")) +
      " matches of the expert team (recognition accuracy " + ReportResults::figure(collect.at("accuracy")) + ").</li>";
    for(const char* key : {"trainInitialised", "trainNonInitialised"})
    {
      const Json& training = results.at(key);
      if(training.is_null())
        html += "<li>" + std::string(key == std::string("trainInitialised") ? "Initialised" : "Non-initialised") + " training: not run.</li>";
      else
        html += "<li>Training (init " + ReportPage::escape(training.at("init").get<std::string>()) + "): " + ReportResults::figure(training.at("iterations")) + " MCSDA iterations, " +
          ReportResults::figure(training.at("samples")) + " samples, seed " + ReportResults::figure(training.at("seed")) + ", " + ReportResults::figure(training.at("wallSeconds")) + " s.</li>";
    }
    const Json& headToHead = results.at("headToHead");
    html += "<li>Head to head: " + ReportResults::figure(headToHead.at("matchesPerPolicy")) + " matches per policy (each seed with the sides swapped), seeds " +
      ReportPage::escape(headToHead.at("seeds").get<std::string>()) + ", against " + ReportPage::escape(headToHead.at("baseline").get<std::string>()) + "; intervals: " +
      ReportPage::escape(headToHead.at("intervals").get<std::string>()) + ".</li>";
    return html + "</ul>\n";
  }

  /** run.json: versions, seeds, parameters, the stages' commands and wall times. */
  std::string provenance(const Json& run)
  {
    if(run.is_null())
      return notRun("run.json (commands, parameters, seeds, versions, wall times)");
    std::string html = "<ul>";
    for(const char* key : {"commit", "version", "date", "machine"})
      html += "<li>" + std::string(key) + ": " + ReportPage::escape(run.contains(key) ? ReportResults::figure(run.at(key)) : "not recorded") + "</li>";
    html += "<li>total wall time: " + (run.contains("totalWallSeconds") ? ReportResults::figure(run.at("totalWallSeconds")) + " s" : std::string("not recorded")) + "</li></ul>\n";
    html += "<h3>Stages</h3>\n<table><tr><th class=\"text\">stage</th><th class=\"text\">command</th><th>wall (s)</th><th class=\"text\">reused</th></tr>\n";
    for(const Json& stage : run.value("stages", Json::array()))
      html += "<tr><td class=\"text\">" + ReportPage::escape(ReportResults::figure(stage.value("name", Json()))) + "</td><td class=\"text\"><code>" +
        ReportPage::escape(ReportResults::figure(stage.value("command", Json()))) + "</code></td><td>" + ReportResults::figure(stage.value("wallSeconds", Json())) +
        "</td><td class=\"text\">" + (stage.value("reused", false) ? "yes" : "no") + "</td></tr>\n";
    html += "</table>\n<h3>Seeds</h3>\n<pre>" + ReportPage::escape(run.value("seeds", Json()).dump(2)) + "</pre>\n";
    // The parameters file as it was (a string), or structured values.
    const Json parameters = run.value("parameters", Json());
    html += "<h3>Parameters</h3>\n<pre>" + ReportPage::escape(parameters.is_string() ? parameters.get<std::string>() : parameters.dump(2)) + "</pre>\n";
    html += "<h3>Sizes</h3>\n<pre>" + ReportPage::escape(run.value("sizes", Json()).dump(2)) + "</pre>\n";
    return html;
  }
}

std::string ReportPage::escape(const std::string& text)
{
  std::string html;
  for(char c : text)
    html += c == '&' ? "&amp;" : c == '<' ? "&lt;"
      : c == '>'                          ? "&gt;"
      : c == '"'                          ? "&quot;"
                                          : std::string(1, c);
  return html;
}

std::string ReportPage::write(const nlohmann::json& results)
{
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>MCSDA: the paper's evaluation</title><style>" + std::string(style) +
    "</style></head><body>\n<h1>MCSDA: the paper's evaluation (Riccio, Capobianco, Nardi 2016), as measured by mcsda</h1>\n";
  html += "<h2>What was run</h2>\n" + whatRan(results);
  html += "<h2>The paper's claims and ours</h2>\n" + claims(results);
  html += "<h2>Head to head: the learning team against the non-learning team (the paper preset)</h2>\n";
  html += section(results, "fig3Reward", "Fig. 3: normalised average reward") + section(results, "fig4Interceptions", "Fig. 4: interceptions (sums, per-match means, ratio with bootstrap CI)") +
    section(results, "table1Scores", "Table 1: scores (sums, wins/draws/losses of the learning team, paired goal difference per seed)") + table1(results) +
    section(results, "headToHead", "Shots, possession and team interceptions (per match)");
  html += "<h2>Initialised against non-initialised learner (Fig. 5)</h2>\n" + section(results, "fig5Summary", "Fig. 5: summary over the matches");
  html += "<h2>Learning curves</h2>\n" + section(results, "learningCurveEvaluations", "Quick evaluations along the trainings (reward)") +
    "<p>Mean V(s, a*) per iteration: <a href=\"data/learningCurves.csv\">data/learningCurves.csv</a></p>\n";
  html += "<h2>Figures</h2>\n" + figures(results);
  html += "<h2>Replay of a head-to-head match, with the search overlay</h2>\n";
  html += results.at("video").is_null() ? notRun("Video")
                                        : "<video controls muted preload=\"auto\" width=\"960\" src=\"" + escape(results.at("video").get<std::string>()) + "\"></video>\n";
  html += "<h2>Against the expert team and against another opponent</h2>\n" + section(results, "expert", "Against DirectAttack (the expert team, the training opponent)") +
    section(results, "otherOpponent", "Against PassingAttack (an opponent not trained on)");
  html += "<h2>The goalSide preset (the shipped policy's reward), the same protocol</h2>\n";
  if(!results.at("tables").contains("table1ScoresGoalSide"))
    html += notRun("The goalSide preset");
  else
    html += section(results, "fig3RewardGoalSide", "goalSide, Fig. 3: normalised average reward (Eq. 1, the paper's measure)") +
      section(results, "fig4InterceptionsGoalSide", "goalSide, Fig. 4: interceptions") +
      section(results, "table1ScoresGoalSide", "goalSide, Table 1: scores (paired goal difference per seed)") +
      section(results, "headToHeadGoalSide", "goalSide: shots, possession and team interceptions (per match)") +
      section(results, "expertGoalSide", "goalSide: against DirectAttack (the expert team)") + section(results, "otherOpponentGoalSide", "goalSide: against PassingAttack");
  html += "<h2>How it was produced</h2>\n" + provenance(results.at("run"));
  html += "<p>All numbers: <a href=\"results.json\">results.json</a>.</p>\n</body></html>\n";
  return html;
}
