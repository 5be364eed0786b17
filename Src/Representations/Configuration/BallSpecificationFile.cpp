/**
 * @file Representations/Configuration/BallSpecificationFile.cpp
 */

#include "BallSpecificationFile.h"
#include "Platform/File.h"
#include "Tools/Messages.h"
#include "Tools/Streams/ParameterRules.h"

void loadBallSpecification(BallSpecification& ballSpecification)
{
  const std::string path = File::findConfigFile("ballSpecification.cfg");
  if(path.empty())
    throw ConfigError(Messages::notOnSearchPath("ballSpecification.cfg"));
  InMapFile stream(path);
  stream >> ballSpecification;
  ParameterRules rules(stream);
  rules.positive("radius", ballSpecification.radius);
  if(!(ballSpecification.friction < 0.f))
    rules.broken("friction", ballSpecification.friction, "< 0 (a deceleration in m/s^2)");
  rules.positive("kickDistanceUpperBound", ballSpecification.kickDistanceUpperBound);
  rules.check();
}
