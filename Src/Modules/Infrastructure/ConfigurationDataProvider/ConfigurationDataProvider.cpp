/**
 * @file Modules/Infrastructure/ConfigurationDataProvider/ConfigurationDataProvider.cpp
 *
 * Reads the configuration files.
 */

#include "ConfigurationDataProvider.h"
#include "Representations/Configuration/BallSpecificationFile.h"

MAKE_MODULE(ConfigurationDataProvider, infrastructure);

ConfigurationDataProvider::ConfigurationDataProvider()
{
  fieldDimensions.load();
  loadBallSpecification(ballSpecification);
}
