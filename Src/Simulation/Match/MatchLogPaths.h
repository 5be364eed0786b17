/**
 * @file Simulation/Match/MatchLogPaths.h
 *
 * Where a match log's scene and configuration folder are, on the machine that wrote it and on
 * the one that reads it. A log records both relative to the project root, the folder that holds
 * the configuration folder (e.g. the checkout holding Config/), and the scene's CRC-32; a reader
 * looks for them below the roots it is given and tells a different scene by its checksum.
 */

#pragma once

#include "MatchLogData.h"
#include <string>
#include <vector>

namespace MatchLogPaths
{
  /**
   * Sets header.scene, header.configDirectory and header.sceneCrc: each path relative to the
   * project root (the parent of configDirectory) if it lies inside it, else absolute; the CRC-32
   * of the scene file's bytes (0 if it cannot be read).
   */
  void record(MatchLogHeader& header, const std::string& scene, const std::string& configDirectory);

  /** The folders a log's relative paths are looked for in: the log's folder and each one above it, then others. */
  std::vector<std::string> roots(const std::string& logPath, const std::vector<std::string>& others);

  /**
   * The log's configuration folder on this machine: given (the --config option) as it is, else
   * the recorded one: an absolute path (older logs) where it exists, a relative one below the
   * first root that holds it. Throws ConfigError ("LOG: the log's configuration folder PATH is
   * not found in ROOTS; pass --config DIR").
   */
  std::string configDirectory(const std::string& logPath, const MatchLogHeader& header, const std::vector<std::string>& roots, const std::string& given);

  /**
   * The log's scene on this machine, found as the configuration folder, preferring a file with
   * the recorded CRC-32. If only scenes with another CRC-32 are found, the first of them, and
   * warning says so; else warning is empty. Throws ConfigError ("...; pass --scene FILE").
   */
  std::string scene(const std::string& logPath, const MatchLogHeader& header, const std::vector<std::string>& roots, const std::string& given, std::string& warning);
}
