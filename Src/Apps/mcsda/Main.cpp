/**
 * @file Apps/mcsda/Main.cpp
 *
 * The mcsda command line: hands the arguments to the registered sub-commands.
 */

#include "Apps/Commands/CommandLine.h"

int main(int argc, char** argv)
{
  return CommandLine::execute(std::vector<std::string>(argv + 1, argv + argc));
}
