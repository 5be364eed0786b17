/**
 * @file Apps/Commands/Results.h
 *
 * Where a command's results go: the text for people to stdout, and with --json FILE the same
 * as JSON (nlohmann-json), written atomically; with --json - the JSON goes to stdout instead of
 * the text. And the figures for people: "1 match", "2.03 s", "758×".
 */

#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

class Results
{
public:
  /** @param jsonFile The --json value ("" none, "-" stdout). */
  explicit Results(const std::string& jsonFile);

  /** The stream for the text: stdout, or nowhere with --json -. */
  std::ostream& text();

  /** Writes the JSON where --json said (nothing without). Throws std::runtime_error naming the file. */
  void write(const nlohmann::json& json) const;

  /** printf into text(). */
  void print(const char* format, ...) __attribute__((format(printf, 2, 3)));

private:
  std::string jsonFile;
};

namespace Figures
{
  /** "1 match", "2 matches": count with the singular or the plural. */
  std::string count(long long n, const std::string& singular, const std::string& plural);

  /** "2.03 s", "12.5 s", "758 s": seconds with three significant digits. */
  std::string seconds(double value);

  /** "758×", "2.03×": a factor with three significant digits. */
  std::string times(double factor);

  /** "a, b, c": names as one line. */
  std::string list(const std::vector<std::string>& names);

  /** A printf format applied, as a string. */
  std::string format(const char* pattern, ...) __attribute__((format(printf, 1, 2)));
}
