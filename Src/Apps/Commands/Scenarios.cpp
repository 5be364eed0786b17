/**
 * @file Apps/Commands/Scenarios.cpp
 */

#include "Scenarios.h"
#include "Results.h"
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
