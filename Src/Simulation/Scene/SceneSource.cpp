/**
 * @file Simulation/Scene/SceneSource.cpp
 */

#include "SceneSource.h"
#include "Tools/Messages.h"
#include "SceneError.h"
#include <tinyxml2.h>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace
{
  std::string xmlErrorText(const tinyxml2::XMLDocument& document)
  {
    switch(document.ErrorID())
    {
      case tinyxml2::XML_ERROR_EMPTY_DOCUMENT:
        return "malformed XML: the document is empty";
      case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
        return "malformed XML: element not closed (mismatched end tag)";
      case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE:
        return "malformed XML: bad attribute";
      case tinyxml2::XML_ERROR_PARSING_ELEMENT:
        return "malformed XML: bad or unclosed element";
      case tinyxml2::XML_ERROR_PARSING_COMMENT:
        return "malformed XML: unclosed comment";
      case tinyxml2::XML_ERROR_PARSING_TEXT:
        return "malformed XML: bad text";
      case tinyxml2::XML_ERROR_PARSING_CDATA:
        return "malformed XML: bad CDATA section";
      case tinyxml2::XML_ERROR_PARSING_DECLARATION:
        return "malformed XML: bad declaration";
      case tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED:
        return "elements nested too deeply (limit " + std::to_string(TINYXML2_MAX_ELEMENT_DEPTH) + ")";
      default:
        return std::string("malformed XML: ") + document.ErrorName();
    }
  }

  bool isBlank(const std::string& text)
  {
    return text.find_first_not_of(" \t\r\n") == std::string::npos;
  }
}

const SceneXmlAttribute* SceneXmlElement::attribute(const char* name) const
{
  for(const SceneXmlAttribute& entry : attributes)
    if(entry.name == name)
      return &entry;
  return nullptr;
}

SceneSource::FileReader SceneSource::diskReader()
{
  return [](const std::string& path) -> std::optional<std::string> {
    std::error_code error;
    if(!std::filesystem::is_regular_file(path, error))
      return std::nullopt;
    std::ifstream stream(path, std::ios::binary);
    if(!stream)
      return std::nullopt;
    std::ostringstream content;
    content << stream.rdbuf();
    return content.str();
  };
}

SceneSource::SceneSource(const std::string& path, const FileReader& reader) : reader(reader)
{
  readFile(std::filesystem::path(path).lexically_normal().string(), -1, 0);
  if(!sceneElement)
    fail(0, roots.front()->line, "no <Scene> element in the scene or its includes");
}

const SceneXmlElement* SceneSource::macro(const SceneElementType& type, const std::string& name) const
{
  const auto entry = macros.find({&type, name});
  return entry == macros.end() ? nullptr : entry->second;
}

void SceneSource::fail(int file, int line, const std::string& message) const
{
  throw SceneError(file >= 0 && file < static_cast<int>(fileNames.size()) ? fileNames[file] : std::string("?"), line, message);
}

void SceneSource::warn(int file, int line, const std::string& message)
{
  warningList.push_back(SceneError::format(fileNames[file], line, message));
}

void SceneSource::readFile(const std::string& path, int includerFile, int includeLine)
{
  if(includerFile >= 0)
  {
    for(std::size_t i = 0; i < includeStack.size(); ++i)
      if(includeStack[i] == path)
      {
        std::string cycle;
        for(std::size_t j = i; j < includeStack.size(); ++j)
          cycle += includeStack[j] + " -> ";
        fail(includerFile, includeLine, "include cycle: " + cycle + path);
      }
    if(readFiles.count(path))
      return; // Included before (not in a cycle): its macros are known already.
    if(static_cast<int>(includeStack.size()) >= maxIncludeDepth)
      fail(includerFile, includeLine, "includes nested deeper than " + std::to_string(maxIncludeDepth) + " files");
    if(static_cast<int>(fileNames.size()) >= maxFiles)
      fail(includerFile, includeLine, "more than " + std::to_string(maxFiles) + " included files");
  }
  const std::optional<std::string> content = reader(path);
  if(!content)
  {
    if(includerFile < 0)
      throw UnreadableFileError(path);
    fail(includerFile, includeLine, "cannot read the included file '" + path + "'");
  }
  const int file = static_cast<int>(fileNames.size());
  fileNames.push_back(path);
  readFiles.insert(path);
  if(content->size() > maxFileSize)
    fail(file, 0, "the file is larger than " + std::to_string(maxFileSize >> 20) + " MiB");

  tinyxml2::XMLDocument document(true, tinyxml2::PRESERVE_WHITESPACE);
  if(document.Parse(content->data(), content->size()) != tinyxml2::XML_SUCCESS)
    fail(file, document.ErrorLineNum(), xmlErrorText(document));
  const tinyxml2::XMLElement* rootXml = document.RootElement();
  if(!rootXml)
    fail(file, 1, "malformed XML: no root element");
  if(rootXml->NextSiblingElement())
    fail(file, rootXml->NextSiblingElement()->GetLineNum(), "malformed XML: a second root element");
  if(std::string(rootXml->Name()) != "Simulation")
    fail(file, rootXml->GetLineNum(), "the root element must be <Simulation>, not <" + std::string(rootXml->Name()) + ">");

  roots.push_back(std::make_unique<SceneXmlElement>());
  SceneXmlElement& root = *roots.back();
  convert(*rootXml, root, file, 0);
  document.Clear();

  includeStack.push_back(path);
  for(const SceneXmlElement& child : root.children)
  {
    if(child.type->elementClass == SceneElementClass::include)
    {
      const SceneXmlAttribute* href = child.attribute("href");
      if(!href)
        fail(file, child.line, "<Include> needs attribute 'href'");
      if(href->value.empty())
        fail(file, href->line, "<Include> has an empty 'href'");
      const std::string included = (std::filesystem::path(path).parent_path() / href->value).lexically_normal().string();
      readFile(included, file, href->line);
    }
    else if(child.type->elementClass == SceneElementClass::scene)
    {
      if(sceneElement)
        fail(file, child.line, "a second <Scene> element (the first is at " + fileNames[sceneElement->file] + ":" + std::to_string(sceneElement->line) + ")");
      sceneElement = &child;
    }
    else
    {
      const SceneXmlAttribute* name = child.attribute("name");
      if(!name)
      {
        warn(file, child.line, "unnamed top-level <" + std::string(child.type->name) + "> can never be referenced; ignored");
        continue;
      }
      const auto [entry, inserted] = macros.emplace(std::make_pair(child.type, name->value), &child);
      if(!inserted)
        warn(file, child.line, "<" + std::string(child.type->name) + " name=\"" + name->value + "\"> is defined again; the first definition (" + fileNames[entry->second->file] + ":" + std::to_string(entry->second->line) + ") is used");
    }
  }
  includeStack.pop_back();
}

void SceneSource::convert(const tinyxml2::XMLElement& xml, SceneXmlElement& element, int file, int depth)
{
  element.file = file;
  element.line = xml.GetLineNum();
  element.type = SceneElementTable::find(xml.Name());
  if(!element.type)
    fail(file, element.line, "unknown element <" + std::string(xml.Name()) + ">");
  if(depth > maxElementDepth)
    fail(file, element.line, "elements nested deeper than " + std::to_string(maxElementDepth) + " levels");
  const SceneElementType& type = *element.type;

  for(const tinyxml2::XMLAttribute* attribute = xml.FirstAttribute(); attribute; attribute = attribute->Next())
  {
    const std::string name = attribute->Name();
    if(SceneElementTable::hasAttribute(type, name))
      element.attributes.push_back({name, attribute->Value(), attribute->GetLineNum()});
    else if(SceneElementTable::isEngineOnly(type, name))
      warn(file, attribute->GetLineNum(), "attribute '" + name + "' of <" + type.name + "> is used only by another physics engine; skipped");
    else
      fail(file, attribute->GetLineNum(), "unknown attribute '" + name + "' of <" + type.name + ">");
  }

  for(const tinyxml2::XMLNode* node = xml.FirstChild(); node; node = node->NextSibling())
  {
    if(const tinyxml2::XMLElement* childXml = node->ToElement())
    {
      const SceneElementType* childType = SceneElementTable::find(childXml->Name());
      if(!childType)
        fail(file, childXml->GetLineNum(), "unknown element <" + std::string(childXml->Name()) + ">");
      const bool topLevel = type.elementClass == SceneElementClass::simulation;
      if(topLevel ? childType->elementClass == SceneElementClass::set || childType->elementClass == SceneElementClass::simulation
                  : !SceneElementTable::allowsChild(type, *childType))
        fail(file, childXml->GetLineNum(), "<" + std::string(childType->name) + "> is not allowed in <" + type.name + ">");
      element.children.emplace_back();
      convert(*childXml, element.children.back(), file, depth + 1);
    }
    else if(const tinyxml2::XMLText* text = node->ToText())
    {
      const char* value = text->Value();
      if(type.text)
      {
        // Text split by comments is joined so that every number keeps its line.
        if(element.textLine == 0)
          element.textLine = text->GetLineNum();
        else
        {
          const int currentLine = element.textLine + static_cast<int>(std::count(element.text.begin(), element.text.end(), '\n'));
          const int missing = text->GetLineNum() - currentLine;
          element.text.append(missing > 0 ? static_cast<std::size_t>(missing) : 1u, missing > 0 ? '\n' : ' ');
        }
        element.text += value;
      }
      else if(!isBlank(value))
        fail(file, text->GetLineNum(), "text is not allowed in <" + std::string(type.name) + ">");
    }
  }
}
