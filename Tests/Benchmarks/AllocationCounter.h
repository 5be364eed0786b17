/**
 * @file AllocationCounter.h
 *
 * The benchmark binary replaces the global operator new (AllocationCounter.cpp) to count the heap
 * allocations of C++ code: what a steady-state frame still allocates.
 */

#pragma once

#include <cstdint>

namespace AllocationCounter
{
  /** The number of calls of operator new (and new[]) in this process so far, on any thread. */
  std::uint64_t count();
}
