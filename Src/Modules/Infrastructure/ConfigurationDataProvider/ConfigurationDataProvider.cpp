/**
 * @file Modules/Infrastructure/ConfigurationDataProvider/ConfigurationDataProvider.cpp
 *
 * Reads the configuration files.
 */

#include "ConfigurationDataProvider.h"
#include "Tools/Messages.h"
#include "Platform/File.h"
#include "Tools/Streams/InStreams.h"

MAKE_MODULE(ConfigurationDataProvider, infrastructure);

ConfigurationDataProvider::ConfigurationDataProvider()
{
  fieldDimensions.load();
  const std::string path = File::findConfigFile("ballSpecification.cfg");
  if(path.empty())
    throw ConfigError(Messages::notOnSearchPath("ballSpecification.cfg"));
  InMapFile stream(path);
  stream >> ballSpecification;
}
