/**
 * @file Tools/Streams/ParameterRules.h
 *
 * The ranges of a .cfg file's values, checked by the file's one reader right after reading:
 * @code
 * InMapFile stream(path);
 * stream >> parameters;
 * ParameterRules rules(stream);
 * rules.within("setDuration", parameters.setDuration, 0, 3600000);
 * rules.check();
 * @endcode
 * Each broken rule is reported as "file:line: attribute 'setDuration': -5000 must be within
 * [0, 3600000]" (the value as written in the file); check() throws one ConfigError with all of
 * them. Not in B-Human: plugin modules check their parameters themselves.
 */

#pragma once

#include "Tools/Streams/InStreams.h"
#include <string>
#include <vector>

class ParameterRules
{
public:
  explicit ParameterRules(const InMap& stream) : stream(stream) {}

  /** value > 0 */
  void positive(const std::string& attribute, double value);
  /** value >= 0 */
  void nonNegative(const std::string& attribute, double value);
  /** value >= min */
  void atLeast(const std::string& attribute, double value, double min);
  /** min <= value <= max */
  void within(const std::string& attribute, double value, double min, double max);
  /** value is one of names. */
  void oneOf(const std::string& attribute, const std::string& value, const std::vector<std::string>& names);
  /** Reports a rule checked elsewhere as broken: "<value> must be <rule>" (value: the number the file gave). */
  void broken(const std::string& attribute, double value, const std::string& rule);

  /** Throws a ConfigError with every broken rule, if there is one. */
  void check() const;

  /** A number as rules and messages write it: integers in full, others with 6 significant digits. */
  static std::string format(double value);

private:
  void report(const std::string& attribute, const std::string& value, const std::string& rule);
  /** The value as written at the attribute, else the number formatted. */
  std::string written(const std::string& attribute, double value) const;

  const InMap& stream;
  std::vector<std::string> errors;
};
