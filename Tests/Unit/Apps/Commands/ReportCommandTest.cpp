/**
 * @file ReportCommandTest.cpp
 *
 * mcsda report on a synthetic pipeline folder: the CSVs hold what results.json holds, the
 * figures are drawn (PNG and SVG), the page says what was not run; a missing stage file or
 * malformed JSON names the file (and the byte) with exit code 2, a missing gnuplot gives 1.
 */

#include "Unit/CommandTestSupport.h"
#include "Unit/TemporaryFolder.h"
#include "Unit/Learning/Report/ReportStages.h"
#include <fstream>
#include <sstream>

namespace
{
  const std::string config = MCSDA_SOURCE_DIR "/Config";

  std::string contentOf(const std::string& path)
  {
    std::ifstream stream(path, std::ios::binary);
    std::stringstream content;
    content << stream.rdbuf();
    return content.str();
  }

  /** A CSV's lines split at commas (the report's CSVs quote no field of a number table). */
  std::vector<std::vector<std::string>> csv(const std::string& text)
  {
    std::vector<std::vector<std::string>> lines;
    std::stringstream stream(text);
    for(std::string line; std::getline(stream, line);)
    {
      std::vector<std::string> fields(1);
      for(char c : line)
        if(c == ',')
          fields.emplace_back();
        else
          fields.back() += c;
      lines.push_back(fields);
    }
    return lines;
  }
}

TEST(ReportCommand, CsvsMatchResultsJsonAndFiguresAreDrawn)
{
  TemporaryFolder folder;
  ReportStages::writeFolder(folder.root());
  std::string out, err;
  ASSERT_EQ(runCommand("report", {folder.root().string(), "--config", config}, out, err), 0) << err;
  const nlohmann::json results = nlohmann::json::parse(contentOf(folder / "results.json"));
  const nlohmann::json& tables = results.at("tables");
  for(const char* name : {"fig3Reward", "fig4Interceptions", "table1Scores", "headToHead", "fig5Initialisation", "fig5Summary", "learningCurves"})
    EXPECT_TRUE(tables.contains(name)) << name;
  for(const auto& [name, table] : tables.items())
  {
    const auto lines = csv(contentOf(folder / ("data/" + name + ".csv")));
    ASSERT_EQ(lines.size(), table.at("rows").size() + 1) << name;
    EXPECT_EQ(lines[0], table.at("columns").get<std::vector<std::string>>()) << name;
    for(std::size_t r = 0; r < table.at("rows").size(); ++r)
    {
      const nlohmann::json& row = table.at("rows")[r];
      ASSERT_EQ(lines[r + 1].size(), row.size()) << name << " row " << r;
      for(std::size_t c = 0; c < row.size(); ++c)
        if(row[c].is_null())
          EXPECT_EQ(lines[r + 1][c], "") << name << " row " << r << " column " << c;
        else if(row[c].is_number())
          EXPECT_EQ(std::stod(lines[r + 1][c]), row[c].get<double>()) << name << " row " << r << " column " << c;
        else
          EXPECT_EQ(lines[r + 1][c], row[c].get<std::string>()) << name << " row " << r << " column " << c;
    }
  }
  // The figures of the tables there are: PNG (its signature) and SVG; none of the learning curves' evaluations.
  const std::string pngSignature = "\x89PNG\r\n\x1a\n";
  for(const char* name : {"fig3Reward", "fig4Interceptions", "table1Scores", "fig5Initialisation", "learningCurves"})
  {
    const std::string png = contentOf(folder / ("figures/" + std::string(name) + ".png"));
    EXPECT_GT(png.size(), pngSignature.size()) << name;
    EXPECT_EQ(png.substr(0, pngSignature.size()), pngSignature) << name;
    EXPECT_NE(contentOf(folder / ("figures/" + std::string(name) + ".svg")).find("<svg"), std::string::npos) << name;
    EXPECT_NE(contentOf(folder / ("figures/" + std::string(name) + ".gp")).find("../data/"), std::string::npos) << name;
  }
  EXPECT_FALSE(std::filesystem::exists(folder / "figures/learningCurveEvaluations.png"));
  EXPECT_EQ(results.at("figures").size(), 5u);
  EXPECT_NE(contentOf(folder / "figures/fig5Initialisation.gp").find("moving average of 30 s"), std::string::npos);
  // The page: what was not run says so, no link leaves the folder.
  const std::string page = contentOf(folder / "index.html");
  EXPECT_NE(page.find("Video: not run."), std::string::npos);
  EXPECT_NE(page.find("Against DirectAttack (the expert team, the training opponent): not run."), std::string::npos);
  EXPECT_EQ(page.find("http"), std::string::npos);
  EXPECT_EQ(page.find("<script"), std::string::npos);
  EXPECT_EQ(results.at("paper").at("table1").at("rows").size(), 5u);
  EXPECT_NE(out.find("not run: curveInitialised, curveNone, expert, expertGoalSide, headToHeadGoalSide, otherOpponent, otherOpponentGoalSide, trainGoalSide, trainNone, video"), std::string::npos) << out;
}

TEST(ReportCommand, MissingStageFileNamesItWithExitCode2)
{
  TemporaryFolder folder;
  ReportStages::writeFolder(folder.root());
  std::filesystem::remove(folder / "stages/train.json");
  std::string out, err;
  EXPECT_EQ(runCommand("report", {folder.root().string(), "--config", config}, out, err), 2);
  EXPECT_EQ(err, "mcsda report: " + folder.path("stages/train.json") + ": cannot read the file (No such file or directory)\n");
  EXPECT_FALSE(std::filesystem::exists(folder / "index.html"));
}

TEST(ReportCommand, MalformedJsonNamesTheFileAndTheByte)
{
  TemporaryFolder folder;
  ReportStages::writeFolder(folder.root());
  std::ofstream(folder / "stages/headToHead.json") << "{\"mode\": \"headToHead\",, }";
  std::string out, err;
  EXPECT_EQ(runCommand("report", {folder.root().string(), "--config", config}, out, err), 2);
  // nlohmann's byte: the characters read up to the offending one, this included (the second comma is the 23rd).
  EXPECT_EQ(err, "mcsda report: " + folder.path("stages/headToHead.json") + ": byte 23: malformed JSON: parse error at line 1, column 23: syntax error while parsing object key - unexpected ','; expected string literal\n");
}

TEST(ReportCommand, MalformedOptionalStageIsAnErrorToo)
{
  TemporaryFolder folder;
  ReportStages::writeFolder(folder.root());
  std::ofstream(folder / "stages/expert.json") << "[1, 2";
  std::string out, err;
  EXPECT_EQ(runCommand("report", {folder.root().string(), "--config", config}, out, err), 2);
  EXPECT_NE(err.find(folder.path("stages/expert.json") + ": byte 6: malformed JSON"), std::string::npos) << err;
}

TEST(ReportCommand, MissingGnuplotIsAClearError)
{
  TemporaryFolder folder;
  ReportStages::writeFolder(folder.root());
  std::string out, err;
  EXPECT_EQ(runCommand("report", {folder.root().string(), "--config", config, "--gnuplot", folder.path("noSuchGnuplot")}, out, err), 1);
  EXPECT_EQ(err, "mcsda report: cannot run " + folder.path("noSuchGnuplot") + " (Debian's gnuplot-nox draws the figures): No such file or directory\n");
}

TEST(ReportCommand, ALaterReportWithoutAStageRemovesItsFigureAndData)
{
  TemporaryFolder folder;
  ReportStages::writeFolder(folder.root());
  std::string out, err;
  ASSERT_EQ(runCommand("report", {folder.root().string(), "--config", config}, out, err), 0) << err;
  ASSERT_TRUE(std::filesystem::exists(folder / "figures/fig5Initialisation.png"));
  std::filesystem::remove(folder / "stages/initialisation.json");
  ASSERT_EQ(runCommand("report", {folder.root().string(), "--config", config}, out, err), 0) << err;
  for(const char* file : {"figures/fig5Initialisation.png", "figures/fig5Initialisation.svg", "figures/fig5Initialisation.gp", "data/fig5Initialisation.csv", "data/fig5Summary.csv"})
    EXPECT_FALSE(std::filesystem::exists(folder / file)) << file;
  EXPECT_TRUE(std::filesystem::exists(folder / "figures/fig3Reward.png"));
  EXPECT_NE(contentOf(folder / "index.html").find("Fig. 5: summary over the matches: not run."), std::string::npos);
}
