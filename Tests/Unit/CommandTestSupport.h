/**
 * @file CommandTestSupport.h
 *
 * Runs an mcsda command in the test process as the program would (without its name), with what
 * it writes to stdout and stderr captured.
 */

#pragma once

#include "Apps/Commands/CommandLine.h"
#include <gtest/gtest.h>
#include <string>
#include <vector>

/** The command's exit code; -1 (and a test failure) if there is no command of that name. */
inline int runCommand(const std::string& name, const std::vector<std::string>& arguments, std::string& out, std::string& err)
{
  const CommandLine::Command* command = CommandLine::find(name);
  if(!command)
  {
    ADD_FAILURE() << "no command " << name;
    return -1;
  }
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  const int result = command->run(arguments);
  out = testing::internal::GetCapturedStdout();
  err = testing::internal::GetCapturedStderr();
  return result;
}
