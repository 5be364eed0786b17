/**
 * @file Apps/Commands/LogRoots.h
 *
 * Where the commands look for a match log's scene and configuration folder (MatchLogPaths).
 */

#pragma once

#include <string>
#include <vector>

namespace LogRoots
{
  /**
   * The log's folder and those above it, the current folder, and the project root of the
   * configuration the command would use itself (CommonOptions::configDirectory("")).
   */
  std::vector<std::string> of(const std::string& logPath);
}
