/**
 * @file Tools/Streams/OutStreams.cpp
 *
 * Builds a SimpleMap tree while values are written, then prints it in the .cfg format.
 */

#include "OutStreams.h"
#include "Platform/File.h"
#include "Tools/Math/Constants.h"
#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>

namespace
{
  bool needsQuotes(const std::string& text)
  {
    if(text.empty() || text.front() == ' ' || text.back() == ' ')
      return true;
    for(std::size_t i = 0; i < text.size(); ++i)
    {
      const char c = text[i];
      if(c == '=' || c == ',' || c == ';' || c == '[' || c == ']' || c == '{' || c == '}' || c == '"' || c == '\\' ||
        static_cast<unsigned char>(c) < 32 || (c == '/' && i + 1 < text.size() && (text[i + 1] == '/' || text[i + 1] == '*')))
        return true;
    }
    return false;
  }

  std::string quote(const std::string& text)
  {
    std::string result = "\"";
    for(char c : text)
    {
      if(c == '"' || c == '\\')
        result += '\\';
      result += c == '\n' ? std::string("\\n") : c == '\t' ? std::string("\\t")
        : c == '\r'                                        ? std::string("\\r")
                                                           : std::string(1, c);
    }
    return result + "\"";
  }

  std::string formatNumber(double value, int digits)
  {
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), "%.*g", digits, value);
    return buffer;
  }

  void print(const SimpleMap::Value& value, int indent, std::string& out);

  std::string printLiteral(const SimpleMap::Value& value)
  {
    return value.quoted || needsQuotes(value.text) ? quote(value.text) : value.text;
  }

  void printFields(const SimpleMap::Value& record, int indent, std::string& out)
  {
    for(const auto& [name, value] : record.fields)
    {
      out += std::string(indent, ' ') + (needsQuotes(name) ? quote(name) : name) + " = ";
      print(*value, indent, out);
      out += ";\n";
    }
  }

  void print(const SimpleMap::Value& value, int indent, std::string& out)
  {
    if(value.kind == SimpleMap::Value::literal)
      out += printLiteral(value);
    else if(value.kind == SimpleMap::Value::record)
    {
      out += "{\n";
      printFields(value, indent + 2, out);
      out += std::string(indent, ' ') + "}";
    }
    else
    {
      bool inlineArray = true;
      std::size_t length = 0;
      for(const auto& element : value.elements)
      {
        inlineArray &= element->kind == SimpleMap::Value::literal;
        if(inlineArray)
          length += printLiteral(*element).size() + 2;
      }
      if(inlineArray && length + indent < 100)
      {
        out += "[";
        for(std::size_t i = 0; i < value.elements.size(); ++i)
          out += (i ? ", " : "") + printLiteral(*value.elements[i]);
        out += "]";
      }
      else
      {
        out += "[\n";
        for(const auto& element : value.elements)
        {
          out += std::string(indent + 2, ' ');
          print(*element, indent + 2, out);
          out += ",\n";
        }
        out += std::string(indent, ' ') + "]";
      }
    }
  }
}

OutMap::OutMap()
{
  root.kind = SimpleMap::Value::record;
  stack.push_back(&root);
}

std::string OutMap::text() const
{
  std::string out;
  printFields(root, 0, out);
  return out;
}

void OutMap::beginRecord()
{
  // The outermost record is the file itself.
  if(depth++ > 0)
    stack.back()->kind = SimpleMap::Value::record;
}

void OutMap::endRecord()
{
  --depth;
}

void OutMap::beginField(const char* name)
{
  SimpleMap::Value* record = stack.back();
  record->fields.emplace_back(name, std::make_unique<SimpleMap::Value>());
  record->fieldLines.push_back(0);
  stack.push_back(record->fields.back().second.get());
}

void OutMap::endField()
{
  stack.pop_back();
}

void OutMap::beginArray(std::size_t)
{
  stack.back()->kind = SimpleMap::Value::array;
}

void OutMap::beginElement(std::size_t)
{
  SimpleMap::Value* array = stack.back();
  array->elements.push_back(std::make_unique<SimpleMap::Value>());
  stack.push_back(array->elements.back().get());
}

void OutMap::endElement()
{
  stack.pop_back();
}

void OutMap::endArray() {}

void OutMap::literal(const std::string& text, bool quoted)
{
  SimpleMap::Value* value = stack.back();
  value->kind = SimpleMap::Value::literal;
  value->text = text;
  value->quoted = quoted;
}

void OutMap::writeBool(bool value)
{
  literal(value ? "true" : "false");
}

void OutMap::writeInteger(long long value)
{
  literal(std::to_string(value));
}

void OutMap::writeUnsigned(unsigned long long value)
{
  literal(std::to_string(value));
}

void OutMap::writeFloat(double value, bool singlePrecision)
{
  literal(formatNumber(value, singlePrecision ? 9 : 17));
}

void OutMap::writeAngle(float value)
{
  literal(formatNumber(static_cast<double>(value) * 180. / pi, 9) + "deg");
}

void OutMap::writeString(const std::string& value)
{
  literal(value, needsQuotes(value));
}

void OutMap::writeEnum(int value, const EnumDescriptor& descriptor)
{
  if(value >= 0 && static_cast<std::size_t>(value) < descriptor.names.size() && !descriptor.names[value].empty())
    literal(descriptor.names[value]);
  else
    literal(std::to_string(value));
}

OutMapFile::OutMapFile(const std::string& fileName) : fileName(fileName)
{}

OutMapFile::~OutMapFile()
{
  if(!committed)
  {
    try
    {
      commit();
    }
    catch(const std::exception& e)
    {
      std::cerr << e.what() << std::endl;
    }
  }
}

void OutMapFile::commit()
{
  committed = true;
  File::writeAtomically(fileName, text());
}
