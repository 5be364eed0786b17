/**
 * @file Apps/Commands/Results.cpp
 */

#include "Results.h"
#include "Platform/File.h"
#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <iostream>

namespace
{
  std::string formatted(const char* pattern, va_list arguments)
  {
    va_list copy;
    va_copy(copy, arguments);
    const int length = std::vsnprintf(nullptr, 0, pattern, copy);
    va_end(copy);
    std::string text(static_cast<std::size_t>(std::max(length, 0)) + 1, '\0');
    std::vsnprintf(text.data(), text.size(), pattern, arguments);
    text.resize(static_cast<std::size_t>(std::max(length, 0)));
    return text;
  }

  /** Three significant digits, without exponent for ordinary figures. */
  std::string significant(double value)
  {
    const double magnitude = value < 0 ? -value : value;
    return Figures::format(magnitude >= 100 ? "%.0f" : magnitude >= 10 ? "%.1f"
                                                                       : "%.2f",
      value);
  }

  std::ostream nowhere(nullptr);
}

Results::Results(const std::string& jsonFile) : jsonFile(jsonFile) {}

std::ostream& Results::text()
{
  return jsonFile == "-" ? nowhere : std::cout;
}

void Results::write(const nlohmann::json& json) const
{
  if(jsonFile == "-")
    std::cout << json.dump(2) << std::endl;
  else if(!jsonFile.empty())
    File::writeAtomically(jsonFile, json.dump(2) + "\n");
}

void Results::print(const char* format, ...)
{
  va_list arguments;
  va_start(arguments, format);
  text() << formatted(format, arguments);
  va_end(arguments);
}

std::string Figures::count(long long n, const std::string& singular, const std::string& plural)
{
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

std::string Figures::list(const std::vector<std::string>& names)
{
  std::string list;
  for(const std::string& name : names)
    list += (list.empty() ? "" : ", ") + name;
  return list;
}

std::string Figures::seconds(double value)
{
  return significant(value) + " s";
}

std::string Figures::times(double factor)
{
  return significant(factor) + "×";
}

std::string Figures::format(const char* pattern, ...)
{
  va_list arguments;
  va_start(arguments, pattern);
  const std::string text = formatted(pattern, arguments);
  va_end(arguments);
  return text;
}
