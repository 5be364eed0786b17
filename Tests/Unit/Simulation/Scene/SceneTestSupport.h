/**
 * @file SceneTestSupport.h
 *
 * Loading scenes from strings in the tests: a map from file names to contents stands in for
 * the file system.
 */

#pragma once

#include "Simulation/Scene/SceneError.h"
#include "Simulation/Scene/SceneLoader.h"
#include <gtest/gtest.h>
#include <map>
#include <string>

namespace SceneTest
{
  using Files = std::map<std::string, std::string>;

  inline SceneSource::FileReader reader(const Files& files)
  {
    return [files](const std::string& path) -> std::optional<std::string> {
      const auto entry = files.find(path);
      return entry == files.end() ? std::nullopt : std::optional<std::string>(entry->second);
    };
  }

  /** Loads "main.ros2" from the files. */
  inline SceneModel load(const Files& files)
  {
    return SceneLoader::load("main.ros2", reader(files));
  }

  /** Loads a scene given as the content of "main.ros2" alone. */
  inline SceneModel load(const std::string& scene)
  {
    return load(Files{{"main.ros2", scene}});
  }

  /** The SceneError message of loading the files, or "no error". */
  inline std::string errorOf(const Files& files)
  {
    try
    {
      load(files);
    }
    catch(const SceneError& error)
    {
      return error.what();
    }
    return "no error";
  }

  inline std::string errorOf(const std::string& scene)
  {
    return errorOf(Files{{"main.ros2", scene}});
  }

  /** A scene with the given macros before and content inside <Scene name="S">. */
  inline std::string scene(const std::string& content, const std::string& macros = "")
  {
    return "<Simulation>\n" + macros + "<Scene name=\"S\">\n" + content + "</Scene>\n</Simulation>\n";
  }

  /** A minimal body with a mass, to be used as a macro or inline. */
  inline std::string massBody(const std::string& name, const std::string& inner = "")
  {
    return "<Body name=\"" + name + "\"><BoxMass value=\"1\" width=\"1\" height=\"1\" depth=\"1\"/>" + inner + "</Body>\n";
  }
}
