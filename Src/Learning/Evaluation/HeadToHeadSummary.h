/**
 * @file Learning/Evaluation/HeadToHeadSummary.h
 *
 * The statistics of one configuration's head-to-head matches (Docs/MCSDA.md, "Head-to-head"):
 * Student t 95 % intervals (PolicyEvaluation::interval) of the per-match quantities of each team
 * and of the paired per-seed differences (learner - baseline), and a percentile bootstrap interval
 * over the seeds of the interception ratio (RatioBootstrap), a ratio not being a mean.
 */

#pragma once

#include "HeadToHead.h"
#include "PolicyEvaluation.h"
#include "RatioBootstrap.h"

/** A per-match quantity of both teams. */
struct SidesInterval
{
  MeanInterval learner, baseline;
};

struct HeadToHeadSummary
{
  int pairs = 0; /**< Seeds, each played twice. */
  int matches = 0;
  SidesInterval reward; /**< The defenders' average normalised reward per match. */
  MeanInterval rewardDifference; /**< Per seed: the mean over its two matches of learner - baseline. */
  SidesInterval interceptions; /**< The defenders' per match. */
  MeanInterval interceptionDifference; /**< Per seed: the mean over its two matches of learner - baseline. */
  int learnerInterceptions = 0, baselineInterceptions = 0; /**< The defenders' sums. */
  RatioInterval interceptionRatio; /**< learnerInterceptions / baselineInterceptions, bootstrapped over seeds. */
  SidesInterval teamInterceptions;
  SidesInterval goals; /**< Per match. */
  int learnerGoals = 0, baselineGoals = 0;
  MeanInterval goalDifference; /**< Per seed: the sum over its two matches of learner goals - baseline goals. */
  int wins = 0, draws = 0, losses = 0; /**< Matches, from the learner's side. */
  SidesInterval shots;
  SidesInterval possession; /**< Share of the playing time. */
};

namespace HeadToHeadSummaries
{
  /** The summary of matches as HeadToHead::play gives them (those of seed s at 2 s and 2 s + 1). */
  HeadToHeadSummary summarise(const std::vector<HeadToHeadMatch>& matches);
}
