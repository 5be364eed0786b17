/**
 * @file Apps/mcsda/Main.cpp
 *
 * The mcsda command line: dispatches to the registered sub-commands.
 */

#include "Apps/Commands/CommandLine.h"
#include <cstring>
#include <exception>
#include <iostream>

namespace
{
  void printOverview()
  {
    std::cout << "mcsda: Monte Carlo Search with Data Aggregation for B-Human 2021-style SPL code\n\n"
                 "Usage: mcsda COMMAND [ARGUMENTS]   (mcsda COMMAND --help for details)\n\nCommands:\n";
    for(const CommandLine::Command* command : CommandLine::commands())
      std::cout << "  " << command->name << std::string(command->name[0] && std::strlen(command->name) < 12 ? 12 - std::strlen(command->name) : 1, ' ') << command->summary << "\n";
  }
}

int main(int argc, char** argv)
{
  if(argc < 2 || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "help"))
  {
    printOverview();
    return argc < 2 ? CommandLine::badInput : 0;
  }
  const CommandLine::Command* command = CommandLine::find(argv[1]);
  if(!command)
  {
    std::cerr << "mcsda: unknown command '" << argv[1] << "' (mcsda --help lists the commands)" << std::endl;
    return CommandLine::badInput;
  }
  const std::vector<std::string> arguments(argv + 2, argv + argc);
  if(CommandLine::wantsHelp(arguments))
  {
    std::cout << command->usage;
    return 0;
  }
  try
  {
    return command->run(arguments);
  }
  catch(const std::exception& e)
  {
    std::cerr << "mcsda " << command->name << ": " << e.what() << std::endl;
    return CommandLine::badInput;
  }
}
