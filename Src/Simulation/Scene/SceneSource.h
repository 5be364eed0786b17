/**
 * @file Simulation/Scene/SceneSource.h
 *
 * The scene files as written: reads a .ros2 file and its includes with tinyxml2 into plain
 * element trees, checks every element, attribute and placement against SceneElementTable,
 * and collects the macros (named top-level elements, keyed by element type and name) and
 * the one <Scene>. Nothing is instantiated here.
 */

#pragma once

#include "SceneElementTable.h"
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace tinyxml2
{
  class XMLElement;
}

/** An attribute as written. */
struct SceneXmlAttribute
{
  std::string name;
  std::string value;
  int line = 0;
};

/** An element as written, with its children. */
struct SceneXmlElement
{
  const SceneElementType* type = nullptr;
  std::vector<SceneXmlAttribute> attributes;
  std::vector<SceneXmlElement> children;
  std::string text; /**< Number lists only. */
  int textLine = 0; /**< The line where the text starts. */
  int line = 0;
  int file = 0; /**< Index into SceneSource::files(). */

  const SceneXmlAttribute* attribute(const char* name) const;
};

class SceneSource
{
public:
  /** Reads a file's content; nothing if it cannot be read. */
  using FileReader = std::function<std::optional<std::string>(const std::string& path)>;

  /** Reads from the file system. */
  static FileReader diskReader();

  /** The limits against absurd input. */
  static constexpr int maxIncludeDepth = 32;
  static constexpr int maxFiles = 1000;
  static constexpr int maxElementDepth = 64;
  static constexpr std::size_t maxFileSize = std::size_t(256) << 20;

  /** Reads a scene file and all its includes; throws SceneError on bad input. */
  explicit SceneSource(const std::string& path, const FileReader& reader = diskReader());

  const std::vector<std::string>& files() const { return fileNames; }
  const SceneXmlElement& scene() const { return *sceneElement; }

  /** The macro (type, name), nullptr if there is none. */
  const SceneXmlElement* macro(const SceneElementType& type, const std::string& name) const;

  const std::vector<std::string>& warnings() const { return warningList; }

  /** How the files are read (external mesh files are read the same way). */
  const FileReader& fileReader() const { return reader; }

  /** Throws a SceneError at an element's or attribute's position. */
  [[noreturn]] void fail(int file, int line, const std::string& message) const;
  void warn(int file, int line, const std::string& message);

private:
  void readFile(const std::string& path, int includerFile, int includeLine);
  void convert(const tinyxml2::XMLElement& xml, SceneXmlElement& element, int file, int depth);

  FileReader reader;
  std::vector<std::string> fileNames;
  std::vector<std::unique_ptr<SceneXmlElement>> roots;
  std::vector<std::string> includeStack;
  std::set<std::string> readFiles;
  std::map<std::pair<const SceneElementType*, std::string>, const SceneXmlElement*> macros;
  const SceneXmlElement* sceneElement = nullptr;
  std::vector<std::string> warningList;
};
