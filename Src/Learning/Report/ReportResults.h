/**
 * @file Learning/Report/ReportResults.h
 *
 * results.json of mcsda report: every number the page shows, structured. Its tables are those of
 * ReportData (the CSVs in data/), beside them the paper's own Table 1, the paper's claims with
 * ours, what was run (the collection, the trainings, run.json) and which figures were drawn.
 * The page (ReportPage.h) is written from this object alone.
 */

#pragma once

#include "ReportInput.h"
#include <vector>

namespace ReportResults
{
  /** The paper's Table 1: the goals of the learning and the non-learning team, one match per iteration. */
  struct PaperScore
  {
    int iteration, learning, nonLearning;
  };
  extern const PaperScore paperTable1[5];

  /** The results object from the input, its tables (ReportData::tables) and the figures drawn. */
  nlohmann::json build(const ReportInput& input, const nlohmann::json& tables, const std::vector<std::string>& figures);

  /** A value as the page and the claims show it: an integer as it is, a number with 4 significant digits, null as "–". */
  std::string figure(const nlohmann::json& value);
}
