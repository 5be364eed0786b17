/**
 * @file Simulation/Scene/SceneError.cpp
 */

#include "SceneError.h"

SceneError::SceneError(const std::string& file, int line, const std::string& message) : std::runtime_error(format(file, line, message)), fileName(file), lineNumber(line), text(message)
{}

std::string SceneError::format(const std::string& file, int line, const std::string& message)
{
  return file + ":" + std::to_string(line) + ": " + message;
}
