/**
 * @file Apps/Commands/IntervalOutput.cpp
 */

#include "IntervalOutput.h"
#include "Results.h"

nlohmann::json IntervalOutput::json(const MeanInterval& interval)
{
  const auto bound = [&interval](double value) { return interval.hasInterval ? nlohmann::json(value) : nlohmann::json(nullptr); };
  return {{"mean", interval.mean}, {"low", bound(interval.low)}, {"high", bound(interval.high)}, {"clipped", interval.clipped}, {"count", interval.count}};
}

std::string IntervalOutput::verdict(const MeanInterval& difference, const std::string& subject, const std::string& differenceName, const std::string& unit, const std::string& units)
{
  if(!difference.hasInterval)
    return "no verdict from " + Figures::count(difference.count, unit, units) + " (a confidence interval needs 2 or more)";
  const std::string comparison = difference.low > 0.0 ? "higher than" : difference.high < 0.0 ? "lower than"
                                                                                              : "not different from";
  const std::string where = difference.low > 0.0 ? "above zero" : difference.high < 0.0 ? "below zero"
                                                                                        : "includes zero";
  return subject + " is " + comparison + " the baseline's (95 % CI of the " + differenceName + " " + where + ")";
}
