/**
 * @file Apps/Commands/IntervalOutput.h
 *
 * A mean with its 95 % confidence interval (PolicyEvaluation::interval) as the evaluation
 * commands output it: as JSON, and the verdict a paired difference's interval gives.
 */

#pragma once

#include "Learning/Evaluation/PolicyEvaluation.h"
#include <nlohmann/json.hpp>
#include <string>

namespace IntervalOutput
{
  /** {"mean", "low", "high", "clipped", "count"}; low and high are null without an interval. */
  nlohmann::json json(const MeanInterval& interval);

  /**
   * What the interval of a difference says: "<subject> is higher than the baseline's (95 % CI of
   * the <difference> above zero)", lower, or not different; none from fewer than 2 units.
   * @param unit, units What was counted ("match", "matches" or "seed", "seeds").
   */
  std::string verdict(const MeanInterval& difference, const std::string& subject, const std::string& differenceName, const std::string& unit, const std::string& units);
}
