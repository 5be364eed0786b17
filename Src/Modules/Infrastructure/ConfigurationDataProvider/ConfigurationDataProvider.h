/**
 * @file Modules/Infrastructure/ConfigurationDataProvider/ConfigurationDataProvider.h
 *
 * Provides the configuration representations read from files on the search path:
 * FieldDimensions (fieldDimensions.cfg, symbolic values allowed) and BallSpecification
 * (ballSpecification.cfg). Both are read once, when the module is created.
 */

#pragma once

#include "Representations/Configuration/BallSpecification.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Tools/Module/Module.h"

MODULE(ConfigurationDataProvider,
{,
  PROVIDES_WITHOUT_MODIFY(BallSpecification),
  PROVIDES_WITHOUT_MODIFY(FieldDimensions),
});

class ConfigurationDataProvider : public ConfigurationDataProviderBase
{
public:
  ConfigurationDataProvider();

private:
  BallSpecification ballSpecification;
  FieldDimensions fieldDimensions;
  bool ballSpecificationProvided = false; /**< The configuration is copied into the blackboard once (it does not change). */
  bool fieldDimensionsProvided = false;

  void update(BallSpecification& theBallSpecification) override
  {
    if(!ballSpecificationProvided)
      theBallSpecification = ballSpecification;
    ballSpecificationProvided = true;
  }

  void update(FieldDimensions& theFieldDimensions) override
  {
    if(!fieldDimensionsProvided)
      theFieldDimensions = fieldDimensions;
    fieldDimensionsProvided = true;
  }
};
