/**
 * @file Simulation/Match/MatchLogPaths.cpp
 */

#include "MatchLogPaths.h"
#include "Platform/File.h"
#include "Tools/Streams/Crc32.h"
#include "Tools/Streams/SimpleMap.h"
#include <cstdio>
#include <filesystem>
#include <system_error>

namespace fs = std::filesystem;

namespace
{
  /** The CRC-32 of a file's bytes; 0 if it cannot be read. */
  std::uint32_t crcOf(const std::string& path)
  {
    std::string bytes;
    return File::readText(path, bytes) ? Crc32::compute(bytes.data(), bytes.size()) : 0u;
  }

  /** path relative to root if it lies inside it, else absolute (both made absolute and normal first). */
  std::string relativeTo(const fs::path& root, const std::string& path)
  {
    std::error_code error;
    const fs::path absolute = fs::weakly_canonical(fs::absolute(path, error), error);
    const fs::path relative = absolute.lexically_relative(root);
    if(!relative.empty() && *relative.begin() != "..")
      return relative.generic_string();
    return absolute.generic_string();
  }

  std::string hex(std::uint32_t value)
  {
    char text[11];
    std::snprintf(text, sizeof(text), "0x%08x", value);
    return text;
  }

  /** Where a recorded path may be: itself if absolute, else below each root. */
  std::vector<std::string> candidates(const std::string& recorded, const std::vector<std::string>& roots)
  {
    if(fs::path(recorded).is_absolute())
      return {recorded};
    std::vector<std::string> paths;
    for(const std::string& root : roots)
      paths.push_back((fs::path(root) / recorded).string());
    return paths;
  }

  std::string list(const std::vector<std::string>& roots)
  {
    std::string text;
    for(std::size_t i = 0; i < roots.size(); ++i)
    {
      if(i > 0)
        text += i + 1 == roots.size() ? " or " : ", ";
      text += roots[i];
    }
    return text;
  }

  /** " in ROOTS" for a relative path, nothing for an absolute one. */
  std::string where(const std::string& recorded, const std::vector<std::string>& roots)
  {
    return fs::path(recorded).is_absolute() ? std::string() : " in " + list(roots);
  }
}

void MatchLogPaths::record(MatchLogHeader& header, const std::string& scene, const std::string& configDirectory)
{
  std::error_code error;
  const fs::path config = fs::weakly_canonical(fs::absolute(configDirectory, error), error);
  const fs::path root = config.parent_path();
  header.configDirectory = relativeTo(root, configDirectory);
  header.scene = relativeTo(root, scene);
  header.sceneCrc = crcOf(scene);
}

std::vector<std::string> MatchLogPaths::roots(const std::string& logPath, const std::vector<std::string>& others)
{
  std::vector<std::string> result;
  std::error_code error;
  fs::path folder = fs::weakly_canonical(fs::absolute(logPath, error), error).parent_path();
  for(; !folder.empty(); folder = folder.parent_path())
  {
    result.push_back(folder.string());
    if(folder == folder.root_path())
      break;
  }
  for(const std::string& other : others)
  {
    const std::string absolute = fs::weakly_canonical(fs::absolute(other, error), error).string();
    bool known = false;
    for(const std::string& root : result)
      known = known || root == absolute;
    if(!known)
      result.push_back(absolute);
  }
  return result;
}

std::string MatchLogPaths::configDirectory(const std::string& logPath, const MatchLogHeader& header, const std::vector<std::string>& roots, const std::string& given)
{
  if(!given.empty())
    return given;
  std::error_code error;
  for(const std::string& path : candidates(header.configDirectory, roots))
    if(fs::is_directory(path, error))
      return path;
  throw ConfigError(logPath + ": the log's configuration folder " + header.configDirectory + " is not found" + where(header.configDirectory, roots) + "; pass --config DIR");
}

std::string MatchLogPaths::scene(const std::string& logPath, const MatchLogHeader& header, const std::vector<std::string>& roots, const std::string& given, std::string& warning)
{
  warning.clear();
  if(!given.empty())
    return given;
  std::string differing;
  for(const std::string& path : candidates(header.scene, roots))
    if(File::exists(path))
    {
      const std::uint32_t crc = crcOf(path);
      if(header.sceneCrc == 0 || crc == header.sceneCrc)
      {
        warning.clear();
        return path;
      }
      if(differing.empty())
      {
        differing = path;
        warning = path + " differs from the scene the log was recorded with (CRC-32 " + hex(crc) + ", the log records " + hex(header.sceneCrc) + "); pass --scene FILE to choose another";
      }
    }
  if(differing.empty())
    throw ConfigError(logPath + ": the log's scene " + header.scene + " is not found" + where(header.scene, roots) + "; pass --scene FILE");
  return differing;
}
