/**
 * @file ReportDataTest.cpp
 *
 * The report's computations against hand values: the iteration from a policy's name, the mean
 * per second over traces, the centred moving average, the CSV text, the tables of a stage.
 */

#include "Unit/Learning/Report/ReportStages.h"
#include "Unit/TemporaryFolder.h"
#include "Learning/Report/ReportCsv.h"
#include "Learning/Report/ReportData.h"
#include <gtest/gtest.h>

TEST(ReportData, IterationFromThePolicysName)
{
  EXPECT_EQ(ReportInputs::iterationOf("out/x/mcsdaImitation.cfg"), 0);
  EXPECT_EQ(ReportInputs::iterationOf("mcsdaIteration300.cfg"), 300);
  EXPECT_EQ(ReportInputs::iterationOf("/a/b/mcsdaIteration50.cfg"), 50);
  EXPECT_EQ(ReportInputs::iterationOf("mcsdaIteration.cfg"), -1);
  EXPECT_EQ(ReportInputs::iterationOf("mcsdaIteration3x.cfg"), -1);
  EXPECT_EQ(ReportInputs::iterationOf("mcsdaIteration300.cfg.bak"), -1);
  EXPECT_EQ(ReportInputs::iterationOf("mcsdaDefender.cfg"), -1);
}

TEST(ReportData, MeanPerSecondOverTracesOfDifferentLengths)
{
  EXPECT_EQ(ReportData::meanPerSecond({{1, 2, 3}, {3, 4}}), (std::vector<double>{2, 3, 3}));
  EXPECT_TRUE(ReportData::meanPerSecond({}).empty());
}

TEST(ReportData, CentredMovingAverageOfHandValues)
{
  // Window 4: second k averages k-2 .. k+1, over those that exist.
  const std::vector<double> values = {0, 4, 8, 12, 16};
  const std::vector<double> expected = {2, 4, 6, 10, 12};
  const std::vector<double> averages = ReportData::centredMovingAverage(values, 4);
  ASSERT_EQ(averages.size(), expected.size());
  for(std::size_t k = 0; k < expected.size(); ++k)
    EXPECT_DOUBLE_EQ(averages[k], expected[k]) << "second " << k;
  EXPECT_EQ(ReportData::centredMovingAverage({5, 7}, 1), (std::vector<double>{5, 7}));
}

TEST(ReportData, CsvWritesNullsEmptyAndQuotesNames)
{
  const nlohmann::json table = {{"columns", {"a", "b", "c"}}, {"rows", {{1, nullptr, 0.1}, {"x,y", "plain", 2.5}}}};
  EXPECT_EQ(ReportCsv::write(table), "a,b,c\n1,,0.1\n\"x,y\",plain,2.5\n");
}

TEST(ReportData, TablesSortedByIterationWithFig5FromTheTraces)
{
  TemporaryFolder folder;
  ReportStages::writeFolder(folder.root());
  const nlohmann::json tables = ReportData::tables(ReportInputs::read(folder.root().string()));
  const nlohmann::json& fig3 = tables.at("fig3Reward").at("rows");
  ASSERT_EQ(fig3.size(), 2u);
  EXPECT_EQ(fig3[0][0], 100);
  EXPECT_EQ(fig3[1][0], 200);
  EXPECT_DOUBLE_EQ(fig3[1][1].get<double>(), 0.82);
  EXPECT_TRUE(fig3[0][8].is_null()) << "the difference has no interval";
  // Per second over the matches: learner 2, 3, 3, non-initialised 0.5, 0.5, 0; then the 30 s window spans all.
  const nlohmann::json& fig5 = tables.at("fig5Initialisation").at("rows");
  ASSERT_EQ(fig5.size(), 3u);
  EXPECT_DOUBLE_EQ(fig5[0][1].get<double>(), 8. / 3.);
  EXPECT_DOUBLE_EQ(fig5[2][2].get<double>(), 1. / 3.);
  EXPECT_EQ(tables.at("learningCurves").at("rows").size(), 3u);
  EXPECT_TRUE(tables.at("learningCurves").at("rows")[0][2].is_null()) << "no non-initialised training";
  // Mean V 0.51, 0.52, 0.53: the 25-iteration window spans all three at every iteration.
  EXPECT_DOUBLE_EQ(tables.at("learningCurves").at("rows")[0][3].get<double>(), (0.51 + 0.52 + 0.53) / 3.);
  EXPECT_DOUBLE_EQ(tables.at("learningCurves").at("rows")[2][3].get<double>(), (0.51 + 0.52 + 0.53) / 3.);
  EXPECT_TRUE(tables.at("learningCurves").at("rows")[0][4].is_null());
  EXPECT_FALSE(tables.contains("expert"));
}

TEST(ReportData, APolicyWithoutIterationNamesTheFile)
{
  TemporaryFolder folder;
  ReportStages::writeFolder(folder.root());
  ReportStages::write(folder.root() / "stages/headToHead.json", ReportStages::headToHead(nlohmann::json::array({ReportStages::configuration("out/other.cfg", 100)})));
  try
  {
    ReportData::tables(ReportInputs::read(folder.root().string()));
    FAIL() << "no error";
  }
  catch(const ReportInputError& error)
  {
    EXPECT_EQ(std::string(error.what()), (folder.root() / "stages/headToHead.json").string() + ": policy out/other.cfg: no iteration in its name (mcsdaImitation.cfg is 0, mcsdaIteration<i>.cfg is i)");
  }
}

TEST(ReportData, AMissingKeyNamesTheFile)
{
  TemporaryFolder folder;
  ReportStages::writeFolder(folder.root());
  ReportStages::write(folder.root() / "stages/train.json", {{"iterations", 3}});
  try
  {
    ReportData::tables(ReportInputs::read(folder.root().string()));
    FAIL() << "no error";
  }
  catch(const ReportInputError& error)
  {
    EXPECT_EQ(std::string(error.what()), (folder.root() / "stages/train.json").string() + ": key 'perIteration' not found");
  }
}

TEST(ReportData, EveryStageGivesItsTableAndEveryTableIsNamed)
{
  TemporaryFolder folder;
  ReportStages::writeFolder(folder.root());
  ReportStages::writeOptionalStages(folder.root());
  const nlohmann::json tables = ReportData::tables(ReportInputs::read(folder.root().string()));
  EXPECT_EQ(tables.size(), std::size(ReportData::tableNames));
  for(const char* name : ReportData::tableNames)
    EXPECT_TRUE(tables.contains(name)) << name;
  // Iterations 0, 50 (initialised) and 0, 100 (non-initialised): a missing one is null.
  const nlohmann::json& evaluations = tables.at("learningCurveEvaluations").at("rows");
  ASSERT_EQ(evaluations.size(), 3u);
  EXPECT_EQ(evaluations[1][0], 50);
  EXPECT_TRUE(evaluations[1][4].is_null());
  EXPECT_DOUBLE_EQ(evaluations[2][4].get<double>(), 0.71);
  EXPECT_TRUE(tables.at("expert").at("rows")[0][4].is_null()) << "the baseline has no difference";
  EXPECT_DOUBLE_EQ(tables.at("learningCurves").at("rows")[1][2].get<double>(), 0.52);
  // The goalSide preset's tables come from its own stages.
  ASSERT_EQ(tables.at("table1ScoresGoalSide").at("rows").size(), 1u);
  EXPECT_EQ(tables.at("table1ScoresGoalSide").at("rows")[0][0], 100);
  EXPECT_EQ(tables.at("table1Scores").at("rows").size(), 2u);
}

TEST(ReportData, HeatMapsAreSharesOfTheSamplesPerCell)
{
  TemporaryFolder folder;
  ReportStages::writeFolder(folder.root());
  ReportStages::writeOptionalStages(folder.root());
  const nlohmann::json tables = ReportData::tables(ReportInputs::read(folder.root().string()));
  const nlohmann::json& rows = tables.at("defenderHeatMaps").at("rows");
  // Columns x, y, baselineOnField, lastOnField, baselineFromBall, lastFromBall; cells row-major from -y.
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_DOUBLE_EQ(rows[1][0].get<double>(), 500.);
  EXPECT_DOUBLE_EQ(rows[1][1].get<double>(), -500.);
  EXPECT_DOUBLE_EQ(rows[0][2].get<double>(), 25.);
  EXPECT_DOUBLE_EQ(rows[1][3].get<double>(), 50.) << "3 of the last iteration's 6 samples";
  EXPECT_DOUBLE_EQ(rows[0][3].get<double>(), 100. / 6.);
  EXPECT_DOUBLE_EQ(rows[2][4].get<double>(), 100.);
  EXPECT_DOUBLE_EQ(rows[3][5].get<double>(), 0.);
  EXPECT_TRUE(tables.contains("defenderHeatMapsGoalSide"));
}
