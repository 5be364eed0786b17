/**
 * @file Simulation/Scene/SceneError.h
 *
 * The exception the scene loader throws for bad input: one precise "file:line: message".
 */

#pragma once

#include <stdexcept>
#include <string>

/** A scene file that cannot be loaded; what() is "file:line: message". */
class SceneError : public std::runtime_error
{
public:
  SceneError(const std::string& file, int line, const std::string& message);

  const std::string& file() const { return fileName; }
  int line() const { return lineNumber; }
  const std::string& message() const { return text; }

  /** "file:line: message", the form every scene diagnostic takes (also the warnings). */
  static std::string format(const std::string& file, int line, const std::string& message);

private:
  std::string fileName;
  int lineNumber;
  std::string text;
};
