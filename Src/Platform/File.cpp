/**
 * @file Platform/File.cpp
 *
 * Implementation of the file helpers (POSIX).
 */

#include "File.h"
#include "OutputFile.h"
#include "Tools/Global.h"
#include "Tools/Settings.h"
#include <cstdio>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

bool File::readText(const std::string& path, std::string& text)
{
  if(!exists(path))
    return false;
  // Read in blocks with stdio: a stream buffer copy into a string stream takes several times as
  // long, which every robot of a match paid for the 1.7 MB shipped policy.
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if(!file)
    return false;
  std::string content;
  char block[1 << 16];
  std::size_t read = 0;
  while((read = std::fread(block, 1, sizeof(block), file)) > 0)
    content.append(block, read);
  const bool failed = std::ferror(file) != 0;
  std::fclose(file);
  if(failed)
    return false;
  text = std::move(content);
  return true;
}

bool File::exists(const std::string& path)
{
  struct stat info;
  return stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode);
}

void File::writeAtomically(const std::string& path, const std::string& content)
{
  OutputFile file(path);
  file.write(content);
  file.commit();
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
