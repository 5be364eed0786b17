/**
 * @file Simulation/World/ReusingQueue.h
 *
 * A first-in first-out queue over a ring of slots that grows to the most entries ever queued at
 * once and then reuses them: pushBack() hands out a slot with whatever it held before, to be
 * assigned in place (so that the vectors inside an entry keep their memory), and a queue of
 * steady size allocates nothing.
 */

#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

template<typename T>
class ReusingQueue
{
public:
  bool empty() const { return count == 0; }
  std::size_t size() const { return count; }

  /** The i-th entry from the front (0 is the oldest). */
  T& operator[](std::size_t i) { return slots[(first + i) % slots.size()]; }
  const T& operator[](std::size_t i) const { return slots[(first + i) % slots.size()]; }
  T& front() { return (*this)[0]; }
  const T& front() const { return (*this)[0]; }

  /** A new entry at the back: a reused slot (assign all of it) or, while the ring grows, a default one. */
  T& pushBack()
  {
    if(count == slots.size())
    {
      // Full: unroll the ring so that the oldest comes first, and make room at its end.
      std::rotate(slots.begin(), slots.begin() + static_cast<std::ptrdiff_t>(first), slots.end());
      first = 0;
      slots.emplace_back();
    }
    return (*this)[count++];
  }

  /** Drops the oldest entry (its slot is kept for reuse). */
  void popFront()
  {
    first = (first + 1) % slots.size();
    --count;
  }

private:
  std::vector<T> slots;
  std::size_t first = 0; /**< The slot of the oldest entry. */
  std::size_t count = 0;
};
