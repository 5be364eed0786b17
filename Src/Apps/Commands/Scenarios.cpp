/**
 * @file Apps/Commands/Scenarios.cpp
 */

#include "Scenarios.h"
#include "Results.h"
#include "Platform/File.h"
#include <sstream>
#include <algorithm>
#include <filesystem>

std::vector<std::string> Scenarios::all(const std::string& configDirectory)
{
  std::vector<std::string> names;
  std::error_code error;
  for(const auto& entry : std::filesystem::directory_iterator(configDirectory + "/Scenarios", error))
    if(entry.is_directory())
      names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string Scenarios::unknown(const std::string& configDirectory, const std::vector<std::string>& scenarios)
{
  const std::vector<std::string> there = all(configDirectory);
  for(const std::string& scenario : scenarios)
    if(std::find(there.begin(), there.end(), scenario) == there.end())
      return "no scenario '" + scenario + "' in " + configDirectory + "/Scenarios (there are: " + (there.empty() ? "none" : Figures::list(there)) + ")";
  return "";
}

bool Scenarios::playsMCSDADefender(const std::string& configDirectory, const std::string& scenario)
{
  const std::string own = configDirectory + "/Scenarios/" + scenario + "/BehaviorControl/gameplayCard.cfg";
  std::string text;
  if(!File::readText(File::exists(own) ? own : configDirectory + "/Scenarios/Default/BehaviorControl/gameplayCard.cfg", text))
    return false;
  std::istringstream lines(text);
  std::string line;
  while(std::getline(lines, line))
    if(line.substr(0, line.find("//")).find("MCSDADefenderCard") != std::string::npos)
      return true;
  return false;
}
