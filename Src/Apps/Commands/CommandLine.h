/**
 * @file Apps/Commands/CommandLine.h
 *
 * The sub-commands of the mcsda command line, parsed with CLI11. Each command registers itself
 * with MCSDA_COMMAND in its own .cpp file: it declares its options on its CLI::App and returns
 * the function that runs it once they are parsed.
 */

#pragma once

#include <functional>
#include <string>
#include <vector>

namespace CLI
{
  class App;
}

namespace CommandLine
{
  /** The exit codes of every command (stated in --help and Docs/CommandLine.md). */
  constexpr int done = 0;
  constexpr int failed = 1; /**< Running failed (a file could not be written, ...). */
  constexpr int badInput = 2; /**< Bad usage (an unknown option, a value out of range) or bad input files. */
  constexpr int interrupted = 130; /**< Ctrl-C (SIGINT): 128 + 2. */
  constexpr int terminated = 143; /**< SIGTERM: 128 + 15. */

  /** Runs the command after its options were parsed, given its arguments as typed (to record them); returns the exit code. */
  using Run = std::function<int(const std::vector<std::string>& arguments)>;

  struct Command
  {
    const char* name;
    const char* summary; /**< One line for the overview. */
    Run (*declare)(CLI::App& app); /**< Declares the options and the description on the command's app. */
  };

  /** All registered commands, in registration order. */
  std::vector<const Command*>& commands();

  /** The registered command of that name, nullptr if there is none. */
  const Command* find(const std::string& name);

  struct Registration
  {
    Registration(const Command& command) { commands().push_back(&command); }
  };

  /**
   * Parses the arguments (after "mcsda": the command's name first) and runs the command, with
   * SIGINT and SIGTERM caught (Interruption.h) and every error line prefixed "mcsda COMMAND: "
   * (ErrorOutput.h). --help and --version print and give 0, a usage error is one line on stderr
   * naming the option (its value cut to a readable length) and gives badInput.
   */
  int execute(const std::vector<std::string>& arguments);

  /** Sets a command's --help text after its options: what it does, then the exit codes. */
  void describe(CLI::App& app, const std::string& text);

  /** "mcsda 0.1". */
  std::string version();

  /**
   * Runs a job that loads scenes and configurations: a SceneError, ConfigError, ModuleGraphError,
   * DatasetError, MatchLogError or UnreadableFileError is printed (after "mcsda COMMAND: ", as every error line) and
   * gives badInput, another std::runtime_error gives failed.
   */
  int runLoading(const std::string& command, const std::function<int()>& job);
}

#define MCSDA_COMMAND(variable, name, summary, declare) \
  static const CommandLine::Command variable##Command = {name, summary, declare}; \
  static CommandLine::Registration variable##Registration(variable##Command)
