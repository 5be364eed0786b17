/**
 * @file Tools/Global.cpp
 *
 * Thread-local robot context.
 */

#include "Global.h"
#include "Tools/Settings.h"

namespace
{
  thread_local const Settings* currentSettings = nullptr;
  thread_local const std::string* currentConfigDirectory = nullptr;
}

Global::Scope::Scope(const Settings& settings, const std::string& configDirectory) : previousSettings(currentSettings), previousConfigDirectory(currentConfigDirectory)
{
  currentSettings = &settings;
  currentConfigDirectory = &configDirectory;
}

Global::Scope::Scope(const Settings& settings, std::string&& configDirectory) : previousSettings(currentSettings), previousConfigDirectory(currentConfigDirectory), kept(std::move(configDirectory))
{
  currentSettings = &settings;
  currentConfigDirectory = &kept;
}

Global::Scope::~Scope()
{
  currentSettings = previousSettings;
  currentConfigDirectory = previousConfigDirectory;
}

const Settings& Global::getSettings()
{
  static const Settings defaults;
  return currentSettings ? *currentSettings : defaults;
}

const std::string& Global::getConfigDirectory()
{
  static const std::string defaultDirectory = "Config";
  return currentConfigDirectory ? *currentConfigDirectory : defaultDirectory;
}
