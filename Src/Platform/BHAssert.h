/**
 * @file Platform/BHAssert.h
 *
 * ASSERT, VERIFY and FAIL as in B-Human. In the host they throw std::logic_error instead of
 * aborting, so that a failed assertion in one simulated robot is reported with file and line.
 */

#pragma once

#include <stdexcept>
#include <string>

namespace BHAssert
{
  [[noreturn]] inline void fail(const char* file, int line, const std::string& message)
  {
    throw std::logic_error(std::string(file) + ":" + std::to_string(line) + ": " + message);
  }
}

#ifdef NDEBUG
#define ASSERT(cond) static_cast<void>(0)
#else
#define ASSERT(cond) static_cast<void>((cond) ? 0 : (BHAssert::fail(__FILE__, __LINE__, "assertion failed: " #cond), 0))
#endif
#define VERIFY(cond) static_cast<void>((cond) ? 0 : (BHAssert::fail(__FILE__, __LINE__, "verification failed: " #cond), 0))
#define FAIL(text) BHAssert::fail(__FILE__, __LINE__, std::string("failed: ") + (text))
