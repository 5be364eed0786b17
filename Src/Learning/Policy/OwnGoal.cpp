/**
 * @file Learning/Policy/OwnGoal.cpp
 */

#include "OwnGoal.h"
#include "Modules/BehaviorControl/DefenderActionProvider/DefenderActionProvider.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Tools/Global.h"
#include "Tools/Settings.h"

Vector2f configuredOwnGoal(const std::string& configDirectory)
{
  Settings settings;
  Global::Scope scope(settings, configDirectory);
  FieldDimensions field;
  field.load();
  return DefenderActionProvider::ownGoal(field);
}
