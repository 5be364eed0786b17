/**
 * @file Apps/Commands/HeadToHeadReport.h
 *
 * mcsda evaluate --head-to-head: plays each learner policy's team against the baseline policy's
 * team (HeadToHead), each seed on both sides, and reports the statistics (HeadToHeadSummary) as
 * a table per policy with a verdict, and as JSON (Docs/Schemas/evaluate-head-to-head.schema.json).
 */

#pragma once

#include "Simulation/Match/Match.h"
#include <string>
#include <vector>

struct HeadToHeadOptions
{
  MatchSetup setup; /**< Complete; scenarios: the learner's team's and the baseline's team's. */
  std::vector<std::string> policies; /**< The learner policies. */
  std::string baseline; /**< The baseline policy; "" for CONFIG/Policies/mcsdaImitation.cfg. */
  std::string json;
  int matches = 20; /**< Seeds, each played twice. */
  int threads = 2;
  bool quiet = false;
  bool traces = false; /**< The defenders' reward per second in the JSON. */
};

namespace HeadToHeadReport
{
  /** Plays, prints and writes the JSON; the exit code. Throws what reading the policies or the scene throws. */
  int evaluate(const HeadToHeadOptions& options);
}
