/**
 * @file Platform/File.h
 *
 * File access used by the framework: reading text, atomic writing, and the configuration search
 * path of B-Human (Robots / Locations / Scenarios / Default).
 */

#pragma once

#include <string>
#include <vector>

namespace File
{
  /** Reads a whole file; false if it cannot be opened. */
  bool readText(const std::string& path, std::string& text);

  /** Whether a regular file exists. */
  bool exists(const std::string& path);

  /**
   * Writes an output as OutputFile.h decides: a file (also the one a link points to) atomically,
   * through a temporary file in the same folder renamed over it; a device or FIFO directly; a
   * directory is refused. Throws std::runtime_error naming the file on failure; a file is then unchanged.
   */
  void writeAtomically(const std::string& path, const std::string& content);

  /**
   * The folders searched for a configuration file of the current robot, most specific first:
   * Robots/<head>/Head/, Robots/<body>/Body/, Robots/<head>/<body>/, Locations/<location>/ and
   * Scenarios/<scenario>/ (if not Default), Robots/Default/, Locations/Default/, Scenarios/Default/, Config/.
   */
  std::vector<std::string> getConfigSearchPath();

  /** The first existing file "<folder><name>" on the search path, or "" if there is none. */
  std::string findConfigFile(const std::string& name);
}
