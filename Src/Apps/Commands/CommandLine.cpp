/**
 * @file Apps/Commands/CommandLine.cpp
 *
 * The command registry and shared helpers.
 */

#include "CommandLine.h"
#include <sys/stat.h>

std::vector<const CommandLine::Command*>& CommandLine::commands()
{
  static std::vector<const Command*> all;
  return all;
}

std::string CommandLine::configDirectory(const std::string& given)
{
  if(!given.empty())
    return given;
  struct stat info;
  if(stat("Config/settings.cfg", &info) == 0)
    return "Config";
  return std::string(MCSDA_SOURCE_DIR) + "/Config";
}

bool CommandLine::wantsHelp(const std::vector<std::string>& arguments)
{
  for(const std::string& argument : arguments)
    if(argument == "-h" || argument == "--help")
      return true;
  return false;
}
