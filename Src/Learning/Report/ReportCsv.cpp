/**
 * @file Learning/Report/ReportCsv.cpp
 */

#include "ReportCsv.h"

namespace
{
  std::string field(const nlohmann::json& value)
  {
    if(value.is_null())
      return "";
    if(!value.is_string())
      return value.dump();
    const std::string text = value.get<std::string>();
    if(text.find_first_of(",\"\n") == std::string::npos)
      return text;
    std::string quoted = "\"";
    for(char c : text)
      quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
  }

  std::string line(const nlohmann::json& values)
  {
    std::string text;
    for(std::size_t i = 0; i < values.size(); ++i)
      text += (i ? "," : "") + field(values[i]);
    return text + "\n";
  }
}

std::string ReportCsv::write(const nlohmann::json& table)
{
  std::string text = line(table.at("columns"));
  for(const nlohmann::json& row : table.at("rows"))
    text += line(row);
  return text;
}
