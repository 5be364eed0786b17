/**
 * @file Learning/Evaluation/RatioBootstrap.cpp
 */

#include "RatioBootstrap.h"
#include "Simulation/World/RandomStreams.h"
#include "Simulation/World/SimRandom.h"
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

RatioInterval RatioBootstrap::interval(const std::vector<double>& numerators, const std::vector<double>& denominators, int resamples)
{
  if(numerators.size() != denominators.size())
    throw std::invalid_argument("a ratio's numerators and denominators differ in number");
  RatioInterval result;
  const std::size_t n = numerators.size();
  const double a = std::accumulate(numerators.begin(), numerators.end(), 0.0), b = std::accumulate(denominators.begin(), denominators.end(), 0.0);
  if(n == 0 || b <= 0.0)
    return result;
  result.hasValue = true;
  result.value = a / b;
  if(n < 2 || resamples < 1)
    return result;
  SimRandom random(streamSeed(rootSeed, RandomStream::ratioBootstrap));
  std::vector<double> ratios;
  ratios.reserve(static_cast<std::size_t>(resamples));
  for(int r = 0; r < resamples; ++r)
  {
    double sumA = 0.0, sumB = 0.0;
    for(std::size_t i = 0; i < n; ++i)
    {
      const std::size_t unit = static_cast<std::size_t>(random.next() % n);
      sumA += numerators[unit];
      sumB += denominators[unit];
    }
    // 0 / 0 (no counts at all in the resample) says nothing about the ratio: left out.
    if(sumB > 0.0)
      ratios.push_back(sumA / sumB);
    else if(sumA > 0.0)
      ratios.push_back(std::numeric_limits<double>::infinity());
  }
  if(ratios.empty())
    return result;
  std::sort(ratios.begin(), ratios.end());
  const std::size_t count = ratios.size();
  result.hasInterval = true;
  result.low = ratios[static_cast<std::size_t>(std::floor(0.025 * count))];
  result.high = ratios[std::min(count - 1, static_cast<std::size_t>(std::ceil(0.975 * count)) - 1)];
  return result;
}
