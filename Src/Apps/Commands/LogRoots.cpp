/**
 * @file Apps/Commands/LogRoots.cpp
 */

#include "LogRoots.h"
#include "CommonOptions.h"
#include "Simulation/Match/MatchLogPaths.h"
#include <filesystem>

std::vector<std::string> LogRoots::of(const std::string& logPath)
{
  return MatchLogPaths::roots(logPath, {".", std::filesystem::absolute(CommonOptions::configDirectory("")).parent_path().string()});
}
