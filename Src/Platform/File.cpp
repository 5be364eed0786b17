/**
 * @file Platform/File.cpp
 *
 * Implementation of the file helpers (POSIX).
 */

#include "File.h"
#include "Tools/Global.h"
#include "Tools/Settings.h"
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

bool File::readText(const std::string& path, std::string& text)
{
  if(!exists(path))
    return false;
  std::ifstream stream(path, std::ios::binary);
  if(!stream)
    return false;
  std::ostringstream buffer;
  buffer << stream.rdbuf();
  text = buffer.str();
  return true;
}

bool File::exists(const std::string& path)
{
  struct stat info;
  return stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode);
}

void File::writeAtomically(const std::string& path, const std::string& content)
{
  const std::string temporary = path + ".tmp" + std::to_string(getpid());
  const int fd = open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if(fd < 0)
    throw std::runtime_error(path + ": cannot write (" + std::strerror(errno) + ")");
  std::size_t written = 0;
  while(written < content.size())
  {
    const ssize_t n = write(fd, content.data() + written, content.size() - written);
    if(n < 0)
    {
      if(errno == EINTR)
        continue;
      const std::string reason = std::strerror(errno);
      close(fd);
      unlink(temporary.c_str());
      throw std::runtime_error(path + ": cannot write (" + reason + ")");
    }
    written += static_cast<std::size_t>(n);
  }
  if(fsync(fd) != 0 || close(fd) != 0 || std::rename(temporary.c_str(), path.c_str()) != 0)
  {
    const std::string reason = std::strerror(errno);
    unlink(temporary.c_str());
    throw std::runtime_error(path + ": cannot write (" + reason + ")");
  }
}

std::vector<std::string> File::getConfigSearchPath()
{
  const Settings& settings = Global::getSettings();
  const std::string config = Global::getConfigDirectory() + "/";
  std::vector<std::string> path;
  path.push_back(config + "Robots/" + settings.headName + "/Head/");
  path.push_back(config + "Robots/" + settings.bodyName + "/Body/");
  path.push_back(config + "Robots/" + settings.headName + "/" + settings.bodyName + "/");
  if(settings.location != "Default")
    path.push_back(config + "Locations/" + settings.location + "/");
  if(settings.scenario != "Default")
    path.push_back(config + "Scenarios/" + settings.scenario + "/");
  path.push_back(config + "Robots/Default/");
  path.push_back(config + "Locations/Default/");
  path.push_back(config + "Scenarios/Default/");
  path.push_back(config);
  return path;
}

std::string File::findConfigFile(const std::string& name)
{
  for(const std::string& folder : getConfigSearchPath())
    if(exists(folder + name))
      return folder + name;
  return "";
}
