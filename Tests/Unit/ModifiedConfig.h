/**
 * @file ModifiedConfig.h
 *
 * A copy of the source tree's Config/ in a temporary folder, in which a test changes single
 * attributes of single files.
 */

#pragma once

#include "Unit/TemporaryFolder.h"
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

class ModifiedConfig
{
public:
  ModifiedConfig() { std::filesystem::copy(std::string(MCSDA_SOURCE_DIR) + "/Config", directory(), std::filesystem::copy_options::recursive); }

  /** The configuration folder. */
  std::string directory() const { return folder / "Config"; }

  /** A file in it, e.g. "Simulation/referee.cfg". */
  std::string file(const std::string& relative) const { return directory() + "/" + relative; }

  /**
   * Sets the first attribute `attribute` (a line "attribute = ...;", any indentation) of a file
   * to `value`, keeping the rest of the line. Returns the line's number (1-based).
   */
  int set(const std::string& relative, const std::string& attribute, const std::string& value) const
  {
    std::ifstream in(file(relative));
    std::stringstream text;
    std::string line;
    int number = 0, changed = 0;
    while(std::getline(in, line))
    {
      ++number;
      const std::size_t start = line.find_first_not_of(' ');
      if(!changed && start != std::string::npos && line.compare(start, attribute.size() + 2, attribute + " =") == 0)
      {
        const std::size_t end = line.find(';', start);
        line = line.substr(0, start) + attribute + " = " + value + (end == std::string::npos ? ";" : line.substr(end));
        changed = number;
      }
      text << line << "\n";
    }
    if(!changed)
      throw std::runtime_error(relative + " has no attribute " + attribute);
    std::ofstream(file(relative), std::ios::binary) << text.str();
    return changed;
  }

private:
  TemporaryFolder folder;
};
