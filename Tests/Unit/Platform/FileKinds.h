/**
 * @file FileKinds.h
 *
 * What stands at a path in a test's folder, without following links: for the tests of outputs
 * that must leave links, devices and folders as they were.
 */

#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace FileKinds
{
  inline bool isLink(const std::string& path)
  {
    struct stat info;
    return lstat(path.c_str(), &info) == 0 && S_ISLNK(info.st_mode);
  }

  inline bool isCharacterDevice(const std::string& path)
  {
    struct stat info;
    return lstat(path.c_str(), &info) == 0 && S_ISCHR(info.st_mode);
  }

  /** The names in the folder, sorted. */
  inline std::vector<std::string> namesIn(const std::filesystem::path& folder)
  {
    std::vector<std::string> names;
    for(const auto& entry : std::filesystem::directory_iterator(folder))
      names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
}
