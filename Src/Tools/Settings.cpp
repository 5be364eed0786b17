/**
 * @file Tools/Settings.cpp
 *
 * Loading of Config/settings.cfg.
 */

#include "Settings.h"
#include "Tools/Streams/InStreams.h"

Settings Settings::load(const std::string& configDirectory)
{
  Settings settings;
  InMapFile stream(configDirectory + "/settings.cfg");
  if(!stream.exists())
    throw ConfigError(configDirectory + "/settings.cfg: cannot be opened");
  stream >> settings;
  return settings;
}
