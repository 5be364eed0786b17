/**
 * @file JsonSchemaCheck.h
 *
 * Checks a command's JSON output against its schema in Docs/Schemas: the part of JSON Schema
 * that those schemas use (type, required, properties, items).
 */

#pragma once

#include "Platform/File.h"
#include <nlohmann/json.hpp>
#include <string>

namespace JsonSchemaCheck
{
  inline bool hasType(const nlohmann::json& value, const std::string& type)
  {
    return type == "object" ? value.is_object() : type == "array" ? value.is_array()
      : type == "string"                                          ? value.is_string()
      : type == "integer"                                         ? value.is_number_integer()
      : type == "number"                                          ? value.is_number()
      : type == "boolean"                                         ? value.is_boolean()
      : type == "null"                                            ? value.is_null()
                                                                  : false;
  }

  /** "" if the value fits the schema, else what does not, one line each with its JSON path. */
  inline std::string problems(const nlohmann::json& value, const nlohmann::json& schema, const std::string& path = "$")
  {
    if(schema.contains("type"))
    {
      bool fits = false;
      for(const nlohmann::json& type : schema["type"].is_array() ? schema["type"] : nlohmann::json::array({schema["type"]}))
        fits = fits || hasType(value, type.get<std::string>());
      if(!fits)
        return path + ": not of type " + schema["type"].dump() + ": " + value.dump() + "\n";
    }
    std::string found;
    if(value.is_object())
    {
      const nlohmann::json required = schema.value("required", nlohmann::json::array());
      for(const nlohmann::json& key : required)
        if(!value.contains(key.get<std::string>()))
          found += path + ": no '" + key.get<std::string>() + "'\n";
      const nlohmann::json properties = schema.value("properties", nlohmann::json::object());
      for(const auto& [key, property] : properties.items())
        if(value.contains(key))
          found += problems(value[key], property, path + "." + key);
    }
    if(value.is_array() && schema.contains("items"))
      for(std::size_t i = 0; i < value.size(); ++i)
        found += problems(value[i], schema["items"], path + "[" + std::to_string(i) + "]");
    return found;
  }

  /** The problems of a JSON text against Docs/Schemas/NAME.schema.json; "" if it parses and fits. */
  inline std::string check(const std::string& text, const std::string& name)
  {
    std::string schema;
    if(!File::readText(std::string(MCSDA_SOURCE_DIR) + "/Docs/Schemas/" + name + ".schema.json", schema))
      return "no schema " + name;
    try
    {
      return problems(nlohmann::json::parse(text), nlohmann::json::parse(schema));
    }
    catch(const nlohmann::json::exception& error)
    {
      return std::string("not JSON: ") + error.what() + "\n" + text;
    }
  }
}
