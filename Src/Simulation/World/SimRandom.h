/**
 * @file Simulation/World/SimRandom.h
 *
 * The simulator's random numbers: xoshiro256** seeded through splitmix64. A plain value of 32
 * bytes plus the spare normal number, so that a copied WorldState draws the same numbers as
 * the original. Normal numbers come from the Box-Muller transform, both of each pair used.
 */

#pragma once

#include <cmath>
#include <cstdint>

class SimRandom
{
public:
  explicit SimRandom(std::uint64_t seed = 0) { reseed(seed); }

  void reseed(std::uint64_t seed)
  {
    hasSpare = false;
    for(std::uint64_t& word : state)
    {
      seed += 0x9e3779b97f4a7c15ull;
      std::uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
      word = z ^ (z >> 31);
    }
  }

  /** The next 64 random bits. */
  std::uint64_t next()
  {
    const std::uint64_t result = rotate(state[1] * 5, 7) * 9;
    const std::uint64_t t = state[1] << 17;
    state[2] ^= state[0];
    state[3] ^= state[1];
    state[1] ^= state[2];
    state[0] ^= state[3];
    state[2] ^= t;
    state[3] = rotate(state[3], 45);
    return result;
  }

  /** Uniform in [0, 1). */
  float uniform() { return static_cast<float>(next() >> 40) * (1.f / 16777216.f); }

  /** Uniform in [low, high). */
  float uniform(float low, float high) { return low + (high - low) * uniform(); }

  /** Normally distributed with mean 0 and the given standard deviation (0 draws nothing). */
  float normal(float sigma)
  {
    if(sigma <= 0.f)
      return 0.f;
    if(hasSpare)
    {
      hasSpare = false;
      return sigma * spare;
    }
    const float u1 = 1.f - uniform(); // (0, 1]
    const float u2 = uniform();
    const float radius = std::sqrt(-2.f * std::log(u1));
    spare = radius * std::sin(6.2831853f * u2);
    hasSpare = true;
    return sigma * radius * std::cos(6.2831853f * u2);
  }

  /** True with probability p (p <= 0 draws nothing). */
  bool chance(float p) { return p > 0.f && uniform() < p; }

  /** An independent generator derived from this one's next numbers (for per-robot streams). */
  SimRandom split() { return SimRandom(next()); }

  bool operator==(const SimRandom& other) const
  {
    return state[0] == other.state[0] && state[1] == other.state[1] && state[2] == other.state[2] && state[3] == other.state[3] && hasSpare == other.hasSpare &&
      (!hasSpare || spare == other.spare);
  }

private:
  static std::uint64_t rotate(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

  std::uint64_t state[4];
  float spare = 0.f; /**< The second number of the last Box-Muller pair. */
  bool hasSpare = false;
};
