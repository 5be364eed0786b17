/**
 * @file MathTestStreams.h
 *
 * Minimal streams for the math tests: an Out that records what is written as text and an In
 * that reads values from a map of dotted attribute paths.
 */

#pragma once

#include "Tools/Streams/InOut.h"
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace MathTest
{
  /** Writes e.g. {rotation=a0.5;translation={x=1;y=2;};}. Angles are prefixed with "a". */
  class RecordingOut : public Out
  {
  public:
    std::ostringstream text;

    void beginRecord() override { text << "{"; }
    void endRecord() override { text << "}"; }
    void beginField(const char* name) override { text << name << "="; }
    void endField() override { text << ";"; }
    void beginArray(std::size_t) override { text << "["; }
    void beginElement(std::size_t) override {}
    void endElement() override { text << ","; }
    void endArray() override { text << "]"; }
    void writeBool(bool value) override { text << (value ? "true" : "false"); }
    void writeInteger(long long value) override { text << value; }
    void writeUnsigned(unsigned long long value) override { text << value; }
    void writeFloat(double value, bool) override { text << value; }
    void writeAngle(float value) override { text << "a" << value; }
    void writeString(const std::string& value) override { text << value; }
    void writeEnum(int value, const EnumDescriptor&) override { text << value; }
  };

  /** Reads numbers from values, keyed by the dotted path of the attribute, e.g. "translation.x". */
  class MapIn : public In
  {
  public:
    std::map<std::string, double> values;
    std::vector<std::string> missing; /**< Paths of attributes that were asked for but not found. */

    void beginRecord() override {}
    void endRecord() override {}
    bool beginField(const char* name) override
    {
      path.push_back(name);
      const std::string key = currentPath();
      const auto i = values.lower_bound(key);
      const bool found = i != values.end() && (i->first == key || i->first.rfind(key + ".", 0) == 0);
      if(!found)
        missing.push_back(key);
      return found;
    }
    void endField() override { path.pop_back(); }
    std::size_t beginArray() override { return 0; }
    void beginElement(std::size_t) override {}
    void endElement() override {}
    void endArray() override {}
    void readBool(bool& value) override { value = values[currentPath()] != 0.; }
    void readInteger(long long& value, long long, long long) override { value = static_cast<long long>(values[currentPath()]); }
    void readUnsigned(unsigned long long& value, unsigned long long) override { value = static_cast<unsigned long long>(values[currentPath()]); }
    void readFloat(double& value) override { value = values[currentPath()]; }
    void readAngle(float& value) override { value = static_cast<float>(values[currentPath()]); }
    void readString(std::string&) override {}
    void readEnum(int& value, const EnumDescriptor&) override { value = static_cast<int>(values[currentPath()]); }
    void reportError(const std::string&) override {}

  private:
    std::vector<std::string> path;

    std::string currentPath() const
    {
      std::string result;
      for(const std::string& name : path)
        result += (result.empty() ? "" : ".") + name;
      return result;
    }
  };
}
