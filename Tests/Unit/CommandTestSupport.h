/**
 * @file CommandTestSupport.h
 *
 * Runs an mcsda command in the test process as the program would, with what it writes to stdout
 * and stderr captured.
 */

#pragma once

#include "Apps/Commands/CommandLine.h"
#include <gtest/gtest.h>
#include <string>
#include <vector>

/** The command's exit code (arguments without the name); -1 (and a test failure) if there is no command of that name. */
inline int runCommand(const std::string& name, const std::vector<std::string>& arguments, std::string& out, std::string& err)
{
  if(!CommandLine::find(name))
  {
    ADD_FAILURE() << "no command " << name;
    return -1;
  }
  std::vector<std::string> line = {name};
  line.insert(line.end(), arguments.begin(), arguments.end());
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  const int result = CommandLine::execute(line);
  out = testing::internal::GetCapturedStdout();
  err = testing::internal::GetCapturedStderr();
  return result;
}
