/**
 * @file Learning/Evaluation/RatioBootstrap.h
 *
 * A 95 % percentile bootstrap interval of a ratio of sums, sum(a) / sum(b), over units (e.g. the
 * seeds of a head-to-head evaluation): the units are resampled with replacement, each resample's
 * ratio taken, and the interval is the 2.5 % and 97.5 % points of the resampled ratios. Used where
 * the quantity is not a mean, so that a t-interval does not fit. Deterministic: the resampling draws
 * from the stream ratioBootstrap (Docs/Randomness.md) of a fixed root seed.
 */

#pragma once

#include <cstdint>
#include <vector>

struct RatioInterval
{
  bool hasValue = false; /**< sum(b) > 0. */
  double value = 0.0; /**< sum(a) / sum(b), only with hasValue. */
  bool hasInterval = false; /**< From 2 or more units, with hasValue. */
  double low = 0.0;
  double high = 0.0; /**< Infinite if more than 2.5 % of the resamples have sum(b) = 0 (and sum(a) > 0). */
};

namespace RatioBootstrap
{
  constexpr int resamples = 10000;
  constexpr std::uint64_t rootSeed = 14;

  /** The ratio sum(numerators) / sum(denominators) (one value per unit each) with its interval. */
  RatioInterval interval(const std::vector<double>& numerators, const std::vector<double>& denominators, int resamples = RatioBootstrap::resamples);
}
