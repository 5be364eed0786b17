/**
 * @file Tools/Streams/SimpleMap.h
 *
 * The parser of B-Human's .cfg format:
 * @code
 * record  ::= field ';' { field ';' }
 * field   ::= literal '=' ( literal | '{' record '}' | array )
 * array   ::= '[' [ element { ',' element } [ ',' ] ] ']'      element ::= literal | '{' record '}'
 * literal ::= '"' chars '"' | chars without = , ; [ ] { }
 * @endcode
 * with // and C-style comments. The result is a tree whose nodes know their line, so that
 * every later error can name file:line.
 */

#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

/** An error in a configuration file; what() is "file:line: message" (several lines if several errors). */
class ConfigError : public std::runtime_error
{
public:
  explicit ConfigError(const std::string& message) : std::runtime_error(message) {}
};

class SimpleMap
{
public:
  /** A node of the tree. */
  struct Value
  {
    enum Kind
    {
      literal,
      record,
      array,
    };
    Kind kind = literal;
    int line = 0; /**< Line of the first character of the value (1-based). */
    std::string text; /**< The literal (quotes removed). */
    bool quoted = false; /**< Whether the literal was written in quotes. */
    std::vector<std::pair<std::string, std::unique_ptr<Value>>> fields; /**< A record's attributes in file order. */
    std::vector<int> fieldLines; /**< Line of each attribute's name. */
    std::vector<std::unique_ptr<Value>> elements; /**< An array's elements. */

    /** A record's attribute or nullptr. */
    const Value* find(const std::string& name) const;
    const char* kindName() const;
  };

  /**
   * Parses text; throws ConfigError "fileName:line: message" on the first syntax error.
   * @param maxDepth Records and arrays nested deeper than this are an error (no stack exhaustion).
   */
  SimpleMap(const std::string& text, const std::string& fileName, int maxDepth = 64);

  const Value& root() const { return *rootValue; }
  const std::string& fileName() const { return name; }

private:
  std::unique_ptr<Value> rootValue;
  std::string name;
};
