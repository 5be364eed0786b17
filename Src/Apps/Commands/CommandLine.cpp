/**
 * @file Apps/Commands/CommandLine.cpp
 *
 * The command registry, the parsing of the command line and the exit codes.
 */

#include "CommandLine.h"
#include "ErrorOutput.h"
#include "Interruption.h"
#include "Learning/Dataset/DefenderDataset.h"
#include "Simulation/Match/MatchLogError.h"
#include "Simulation/Scene/SceneError.h"
#include "Tools/Module/ModuleManager.h"
#include "Tools/Messages.h"
#include "Tools/Streams/SimpleMap.h"
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <map>

namespace
{
  const char* const exitCodes = "Exit codes: 0 done, 1 failed, 2 bad usage or bad input (with file:line or byte-offset messages),\n"
                                "130 interrupted (Ctrl-C, SIGINT), 143 terminated (SIGTERM); either leaves no partial file.\n";

  /** The commands parsed so far, outermost first: mcsda, log, info. */
  std::vector<const CLI::App*> parsedCommands(const CLI::App& app)
  {
    std::vector<const CLI::App*> parsed = {&app};
    while(!parsed.back()->get_subcommands().empty())
      parsed.push_back(parsed.back()->get_subcommands().front());
    return parsed;
  }

  /** "mcsda match", "mcsda log info": the commands parsed so far. */
  std::string commandPath(const CLI::App& app)
  {
    std::string path;
    for(const CLI::App* parsed : parsedCommands(app))
      path += (path.empty() ? "" : " ") + parsed->get_name();
    return path;
  }

  /** CLI11's message, or for a command without its sub-command the ones there are. */
  std::string usageMessage(const CLI::App& app, const CLI::ParseError& error)
  {
    const CLI::App& parsed = *parsedCommands(app).back();
    if(parsed.get_require_subcommand_min() == 0)
      return error.what();
    const std::vector<const CLI::App*> choices = parsed.get_subcommands([](const CLI::App*) { return true; });
    std::string message = "needs a command: ";
    for(std::size_t i = 0; i < choices.size(); ++i)
      message += std::string(i == 0 ? "" : i + 1 == choices.size() ? " or "
                                                                   : ", ") +
        choices[i]->get_name();
    return message;
  }

  /** "unknown option --x" or "unexpected argument y" for what the parsed commands left over, "" if nothing. */
  std::string unexpected(const CLI::App& app)
  {
    for(const CLI::App* parsed : parsedCommands(app))
    {
      const std::vector<std::string> extras = parsed->remaining();
      const auto option = std::find_if(extras.begin(), extras.end(), [](const std::string& extra) { return extra.rfind("-", 0) == 0; });
      if(option != extras.end())
        return "unknown option " + *option;
      if(!extras.empty())
        return "unexpected argument " + extras.front();
    }
    return "";
  }
}

std::vector<const CommandLine::Command*>& CommandLine::commands()
{
  static std::vector<const Command*> all;
  return all;
}

const CommandLine::Command* CommandLine::find(const std::string& name)
{
  for(const Command* command : commands())
    if(name == command->name)
      return command;
  return nullptr;
}

void CommandLine::describe(CLI::App& app, const std::string& text)
{
  app.footer(text + "\n" + exitCodes);
}

std::string CommandLine::version()
{
  return "mcsda " MCSDA_VERSION;
}

int CommandLine::execute(const std::vector<std::string>& arguments)
{
  CLI::App app("mcsda: Monte Carlo Search with Data Aggregation for B-Human 2021-style SPL code\n"
               "(mcsda COMMAND --help for a command's options)",
    "mcsda");
  app.set_version_flag("--version", version());
  app.footer(exitCodes);
  app.require_subcommand(1);
  app.allow_extras(); // and reported below, in the order given
  // Only the command named first declares its options (the others appear in the overview), so
  // that no command pays for another's set-up (e.g. loading the rendering module).
  std::map<const CLI::App*, Run> runs;
  for(const Command* command : commands())
  {
    CLI::App* subcommand = app.add_subcommand(command->name, command->summary);
    if(!arguments.empty() && arguments.front() == command->name)
      try
      {
        runs[subcommand] = command->declare(*subcommand);
      }
      catch(const std::exception& e)
      {
        std::cerr << "mcsda " << command->name << ": " << e.what() << "\n";
        return failed;
      }
  }
  if(arguments.empty())
  {
    std::cerr << app.help();
    return badInput;
  }
  if(arguments.front().rfind("-", 0) != 0 && !find(arguments.front()))
  {
    std::cerr << "mcsda: unknown command '" << Messages::cut(arguments.front()) << "' (mcsda --help lists the commands)\n";
    return badInput;
  }
  std::vector<std::string> reversed(arguments.rbegin(), arguments.rend());
  try
  {
    app.parse(reversed);
  }
  catch(const CLI::CallForHelp&)
  {
    std::cout << app.help();
    return done;
  }
  catch(const CLI::CallForVersion& version)
  {
    std::cout << version.what() << "\n";
    return done;
  }
  catch(const CLI::ParseError& error)
  {
    const std::string path = commandPath(app);
    std::cerr << path << ": " << Messages::cutWords(usageMessage(app, error)) << " (see " << path << " --help)\n";
    return badInput;
  }
  const std::string path = commandPath(app);
  const std::string extra = unexpected(app);
  if(!extra.empty())
  {
    std::cerr << path << ": " << Messages::cutWords(extra) << " (see " << path << " --help)\n";
    return badInput;
  }
  const CLI::App* selected = app.get_subcommands().front();
  Interruption::catchSignals(path.c_str());
  const ErrorOutput errors(path);
  try
  {
    return runs.at(selected)(std::vector<std::string>(arguments.begin() + 1, arguments.end()));
  }
  catch(const UnreadableFileError& error)
  {
    std::cerr << error.what() << "\n";
    return badInput;
  }
  catch(const std::exception& e)
  {
    std::cerr << path << ": " << e.what() << "\n";
    return failed;
  }
}

int CommandLine::runLoading(const std::string& command, const std::function<int()>& job)
{
  try
  {
    return job();
  }
  catch(const SceneError& error)
  {
    std::cerr << error.what() << "\n";
  }
  catch(const ConfigError& error)
  {
    std::cerr << error.what() << "\n";
  }
  catch(const ModuleGraphError& error)
  {
    std::cerr << error.what() << "\n";
  }
  catch(const DatasetError& error)
  {
    std::cerr << error.what() << "\n";
  }
  catch(const MatchLogError& error)
  {
    std::cerr << error.what() << "\n";
  }
  catch(const UnreadableFileError& error)
  {
    std::cerr << error.what() << "\n";
  }
  catch(const std::runtime_error& error)
  {
    std::cerr << command << ": " << error.what() << "\n";
    return failed;
  }
  return badInput;
}
