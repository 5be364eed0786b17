/**
 * @file Learning/Report/ReportData.h
 *
 * The numbers of the report, computed from the stage outputs (ReportInput.h): one table per
 * figure or table of the paper, each {"columns": [...], "rows": [[...], ...]} as it goes into
 * data/NAME.csv and results.json; a value is a number, a name, or null (no interval from fewer
 * than 2 matches, or no such iteration in a learner's file).
 */

#pragma once

#include "ReportInput.h"
#include <vector>

namespace ReportData
{
  /** The window of Fig. 5's centred moving average, in seconds of playing time. */
  constexpr int movingAverageSeconds = 30;

  /** The window of the learning curves' centred moving average of mean V(s, a*), in iterations. */
  constexpr int movingAverageIterations = 25;

  /** The names of all tables there can be (so that a later report removes the CSV of one it has no data for). */
  extern const char* const tableNames[18];

  /** The second preset's stages and tables (Make/experiment, the preset goalSide): NAME + this. */
  extern const char* const presetSuffix;

  /**
   * The tables by name (fig3Reward, fig4Interceptions, table1Scores, headToHead; fig5Initialisation and
   * fig5Summary with the initialisation stage; learningCurves; learningCurveEvaluations with both curve
   * stages; expert and otherOpponent with theirs). Throws ReportInputError naming the file for a value
   * missing or of the wrong type.
   */
  nlohmann::json tables(const ReportInput& input);

  /**
   * The mean per second over traces of different lengths (second k over the traces that have it).
   */
  std::vector<double> meanPerSecond(const std::vector<std::vector<double>>& traces);

  /**
   * The centred moving average over `window` seconds: value k is the mean of seconds k - window / 2
   * to k + window / 2 - 1 (second i covers [i, i + 1), so the window [k - window / 2, k + window / 2)
   * is centred on time k), over those that exist at the ends.
   */
  std::vector<double> centredMovingAverage(const std::vector<double>& values, int window);
}
