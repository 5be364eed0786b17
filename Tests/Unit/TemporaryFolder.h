/**
 * @file TemporaryFolder.h
 *
 * The one temporary-folder helper of the tests: a fresh folder of its own below the system's
 * temporary folder (mkdtemp: no fixed names, so tests running in parallel never share a file),
 * removed with everything in it at the end of the test.
 */

#pragma once

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

class TemporaryFolder
{
public:
  TemporaryFolder()
  {
    std::string pattern = (std::filesystem::temp_directory_path() / "mcsdaTestXXXXXX").string();
    if(!mkdtemp(pattern.data()))
      throw std::runtime_error("cannot create a temporary folder below " + std::filesystem::temp_directory_path().string());
    folder = pattern;
  }
  ~TemporaryFolder()
  {
    std::error_code ignored;
    std::filesystem::remove_all(folder, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;

  /** The path of something inside the folder. */
  std::string path(const std::string& relative) const { return (folder / relative).string(); }
  std::string operator/(const std::string& relative) const { return path(relative); }

  /** The folder itself. */
  const std::filesystem::path& root() const { return folder; }

private:
  std::filesystem::path folder;
};
