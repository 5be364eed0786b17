/**
 * @file Apps/Commands/CommandLine.h
 *
 * The sub-commands of the mcsda command line. Each command registers itself with
 * MCSDA_COMMAND in its own .cpp file; Main.cpp dispatches by name.
 */

#pragma once

#include <functional>
#include <string>
#include <vector>

namespace CommandLine
{
  /** A command gets its arguments (without its name) and returns the process exit code. */
  using Run = int (*)(const std::vector<std::string>& arguments);

  struct Command
  {
    const char* name;
    const char* summary; /**< One line for the overview. */
    const char* usage; /**< The --help text. */
    Run run;
  };

  /** All registered commands, in registration order. */
  std::vector<const Command*>& commands();

  /** The registered command of that name, nullptr if there is none. */
  const Command* find(const std::string& name);

  struct Registration
  {
    Registration(const Command& command) { commands().push_back(&command); }
  };

  /** Exit code for bad input (malformed files, unknown options). */
  constexpr int badInput = 2;

  /** The configuration folder: the given one, else ./Config, else the source tree's Config. */
  std::string configDirectory(const std::string& given);

  /** Whether arguments contain -h or --help. */
  bool wantsHelp(const std::vector<std::string>& arguments);

  /** Parses a whole text as an integer. */
  bool parseInteger(const std::string& text, long long& value);

  /** Parses an image size "WxH" (16 to 8192 each). */
  bool parseSize(const std::string& text, int& width, int& height);

  /** The first of the scenarios that has no folder Scenarios/<name> in configDirectory, or "" if all exist. */
  std::string missingScenario(const std::string& configDirectory, const std::vector<std::string>& scenarios);

  /**
   * Runs a job that loads scenes and configurations: a SceneError, ConfigError or
   * ModuleGraphError is printed as it is and gives badInput, another std::runtime_error is
   * printed after "command: " and gives 1.
   */
  int runLoading(const char* command, const std::function<int()>& job);
}

#define MCSDA_COMMAND(variable, name, summary, usage, run) \
  static const CommandLine::Command variable##Command = {name, summary, usage, run}; \
  static CommandLine::Registration variable##Registration(variable##Command)
