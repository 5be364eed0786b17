/**
 * @file Tools/Streams/SimpleMap.cpp
 *
 * A recursive-descent parser of the .cfg format with line tracking.
 */

#include "SimpleMap.h"
#include "Tools/Messages.h"
#include <cstring>

namespace
{
  class Parser
  {
  public:
    Parser(const std::string& text, const std::string& fileName, int maxDepth) : text(text), fileName(fileName), maxDepth(maxDepth) {}

    std::unique_ptr<SimpleMap::Value> parseFile()
    {
      auto root = std::make_unique<SimpleMap::Value>();
      root->kind = SimpleMap::Value::record;
      root->line = 1;
      skipSpace();
      parseFields(*root, 0, '\0');
      return root;
    }

  private:
    const std::string& text;
    const std::string& fileName;
    const int maxDepth;
    std::size_t pos = 0;
    int line = 1;

    [[noreturn]] void fail(const std::string& message, int atLine = 0) const
    {
      throw ConfigError(fileName + ":" + std::to_string(atLine ? atLine : line) + ": " + message);
    }

    bool atEnd() const { return pos >= text.size(); }
    char peek() const { return atEnd() ? '\0' : text[pos]; }

    void advance()
    {
      if(text[pos] == '\n')
        ++line;
      ++pos;
    }

    std::string describe(char c) const
    {
      if(c == '\0')
        return "end of file";
      if(c == '\n')
        return "end of line";
      return std::string("'") + c + "'";
    }

    void skipSpace()
    {
      while(!atEnd())
      {
        const char c = text[pos];
        if(c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v')
          advance();
        else if(c == '/' && pos + 1 < text.size() && text[pos + 1] == '/')
        {
          while(!atEnd() && text[pos] != '\n')
            advance();
        }
        else if(c == '/' && pos + 1 < text.size() && text[pos + 1] == '*')
        {
          const int startLine = line;
          advance();
          advance();
          while(!atEnd() && !(text[pos] == '*' && pos + 1 < text.size() && text[pos + 1] == '/'))
            advance();
          if(atEnd())
            fail("comment is not closed (missing */)", startLine);
          advance();
          advance();
        }
        else
          break;
      }
    }

    static bool isSpecial(char c) { return c == '=' || c == ',' || c == ';' || c == '[' || c == ']' || c == '{' || c == '}' || c == '"'; }

    /** Reads a literal at the current position (which is not whitespace). */
    void parseLiteral(SimpleMap::Value& value, const char* what)
    {
      value.kind = SimpleMap::Value::literal;
      value.line = line;
      if(peek() == '"')
      {
        value.quoted = true;
        const int startLine = line;
        advance();
        while(!atEnd() && text[pos] != '"')
        {
          char c = text[pos];
          if(c == '\n')
            fail("string is not closed (missing \")", startLine);
          if(c == '\\' && pos + 1 < text.size())
          {
            advance();
            c = text[pos];
            c = c == 'n' ? '\n' : c == 't' ? '\t'
              : c == 'r'                   ? '\r'
                                           : c;
          }
          value.text += c;
          advance();
        }
        if(atEnd())
          fail("string is not closed (missing \")", startLine);
        advance();
        return;
      }
      while(!atEnd())
      {
        const char c = text[pos];
        if(isSpecial(c) || c == '\n' || c == '\r' || (c == '/' && pos + 1 < text.size() && (text[pos + 1] == '/' || text[pos + 1] == '*')))
          break;
        if(static_cast<unsigned char>(c) < 32 && c != '\t')
          fail("control character in " + std::string(what));
        value.text += c;
        advance();
      }
      const std::size_t end = value.text.find_last_not_of(" \t");
      value.text.erase(end == std::string::npos ? 0 : end + 1);
      if(value.text.empty())
        fail("expected " + std::string(what) + ", found " + describe(peek()));
    }

    void parseValue(SimpleMap::Value& value, int depth, bool inArray)
    {
      if(depth > maxDepth)
        fail("records and arrays are nested more than " + std::to_string(maxDepth) + " levels deep");
      value.line = line;
      const char c = peek();
      if(c == '{')
      {
        value.kind = SimpleMap::Value::record;
        advance();
        skipSpace();
        parseFields(value, depth + 1, '}');
        advance(); // '}'
      }
      else if(c == '[')
      {
        if(inArray)
          fail("arrays of arrays are not allowed");
        value.kind = SimpleMap::Value::array;
        const int startLine = line;
        advance();
        skipSpace();
        while(peek() != ']')
        {
          if(atEnd())
            fail("array is not closed (missing ])", startLine);
          auto element = std::make_unique<SimpleMap::Value>();
          parseValue(*element, depth + 1, true);
          value.elements.push_back(std::move(element));
          skipSpace();
          if(peek() == ',')
          {
            advance();
            skipSpace();
          }
          else if(atEnd())
            fail("array is not closed (missing ])", startLine);
          else if(peek() != ']')
            fail("expected ',' or ']' in array, found " + describe(peek()));
        }
        advance(); // ']'
      }
      else
        parseLiteral(value, "a value");
    }

    void parseFields(SimpleMap::Value& record, int depth, char terminator)
    {
      const int startLine = record.line; // the line of the '{'
      while(true)
      {
        skipSpace();
        if(terminator == '}' && peek() == '}')
          return;
        if(atEnd())
        {
          if(terminator == '}')
            fail("record is not closed (missing })", startLine);
          return;
        }
        const int keyLine = line;
        SimpleMap::Value key;
        if(peek() == '"' || !isSpecial(peek()))
          parseLiteral(key, "an attribute name");
        else
          fail("expected an attribute name, found " + describe(peek()));
        skipSpace();
        if(peek() != '=')
          fail("expected '=' after attribute name '" + Messages::cut(key.text) + "', found " + describe(peek()));
        advance();
        skipSpace();
        for(std::size_t i = 0; i < record.fields.size(); ++i)
          if(record.fields[i].first == key.text)
            fail("duplicate attribute '" + Messages::cut(key.text) + "' (first defined in line " + std::to_string(record.fieldLines[i]) + ")", keyLine);
        auto value = std::make_unique<SimpleMap::Value>();
        parseValue(*value, depth, false);
        record.fields.emplace_back(key.text, std::move(value));
        record.fieldLines.push_back(keyLine);
        const int valueEndLine = line; // a missing ';' is reported where the value ends
        skipSpace();
        if(peek() != ';')
          fail("expected ';' after the value of '" + Messages::cut(key.text) + "', found " + describe(peek()), valueEndLine);
        advance();
      }
    }
  };
}

const SimpleMap::Value* SimpleMap::Value::find(const std::string& name) const
{
  for(const auto& [key, value] : fields)
    if(key == name)
      return value.get();
  return nullptr;
}

const char* SimpleMap::Value::kindName() const
{
  return kind == literal ? "a value" : kind == record ? "a record"
                                                      : "an array";
}

SimpleMap::SimpleMap(const std::string& text, const std::string& fileName, int maxDepth) : name(fileName)
{
  Parser parser(text, fileName, maxDepth);
  rootValue = parser.parseFile();
}
