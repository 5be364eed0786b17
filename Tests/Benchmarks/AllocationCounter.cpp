/**
 * @file AllocationCounter.cpp
 *
 * Replacements of the global operator new and delete that count the allocations (a relaxed atomic
 * increment each) and leave the memory to malloc and free.
 */

#include "AllocationCounter.h"
#include <atomic>
#include <cstdlib>
#include <new>

namespace
{
  std::atomic<std::uint64_t> allocations{0};
}

std::uint64_t AllocationCounter::count()
{
  return allocations.load(std::memory_order_relaxed);
}

void* operator new(std::size_t size)
{
  allocations.fetch_add(1, std::memory_order_relaxed);
  if(void* memory = std::malloc(size ? size : 1))
    return memory;
  throw std::bad_alloc();
}

void* operator new[](std::size_t size)
{
  return operator new(size);
}

void operator delete(void* memory) noexcept
{
  std::free(memory);
}

void operator delete[](void* memory) noexcept
{
  std::free(memory);
}

void operator delete(void* memory, std::size_t) noexcept
{
  std::free(memory);
}

void operator delete[](void* memory, std::size_t) noexcept
{
  std::free(memory);
}
