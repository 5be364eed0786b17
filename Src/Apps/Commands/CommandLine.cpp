/**
 * @file Apps/Commands/CommandLine.cpp
 *
 * The command registry and shared helpers.
 */

#include "CommandLine.h"
#include "Simulation/Scene/SceneError.h"
#include "Tools/Module/ModuleManager.h"
#include "Tools/Streams/SimpleMap.h"
#include <filesystem>
#include <iostream>
#include <sys/stat.h>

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

bool CommandLine::parseInteger(const std::string& text, long long& value)
{
  try
  {
    std::size_t used = 0;
    value = std::stoll(text, &used);
    return used == text.size();
  }
  catch(const std::exception&)
  {
    return false;
  }
}

std::string CommandLine::missingScenario(const std::string& configDirectory, const std::vector<std::string>& scenarios)
{
  for(const std::string& scenario : scenarios)
    if(!std::filesystem::is_directory(configDirectory + "/Scenarios/" + scenario))
      return scenario;
  return "";
}

int CommandLine::runLoading(const char* command, const std::function<int()>& job)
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
  catch(const std::runtime_error& error)
  {
    std::cerr << command << ": " << error.what() << "\n";
    return 1;
  }
  return badInput;
}

bool CommandLine::parseSize(const std::string& text, int& width, int& height)
{
  const std::size_t x = text.find('x');
  long long w = 0, h = 0;
  if(x == std::string::npos || !parseInteger(text.substr(0, x), w) || !parseInteger(text.substr(x + 1), h) || w < 16 || h < 16 || w > 8192 || h > 8192)
    return false;
  width = static_cast<int>(w);
  height = static_cast<int>(h);
  return true;
}
