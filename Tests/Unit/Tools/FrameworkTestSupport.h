/**
 * @file FrameworkTestSupport.h
 *
 * Helpers shared by the framework tests: writing files, reading .cfg text and catching the text
 * of the error a piece of code throws (temporary folders: Unit/TemporaryFolder.h).
 */

#pragma once

#include "Tools/Streams/InStreams.h"
#include "Tools/Streams/OutStreams.h"
#include "Unit/TemporaryFolder.h"
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>

namespace FrameworkTest
{
  /** Writes a file, creating its folders. */
  inline void writeFile(const std::string& fileName, const std::string& text)
  {
    std::filesystem::create_directories(std::filesystem::path(fileName).parent_path());
    std::ofstream stream(fileName, std::ios::binary);
    stream << text;
    if(!stream)
      throw std::runtime_error("cannot write " + fileName);
  }

  /** Reads a value from .cfg text (throws ConfigError on any problem). */
  template<typename T> void readCfg(const std::string& text, T& value, const std::string& name = "test.cfg")
  {
    InMapString stream(text, name);
    stream >> value;
  }

  /** The .cfg text of a value. */
  template<typename T> std::string writeCfg(const T& value)
  {
    OutMapString stream;
    stream << value;
    return stream.text();
  }

  /** The what() of the exception of type E that f throws, or "<nothing thrown>" / "<other exception: ...>". */
  template<typename E = std::exception> std::string errorOf(const std::function<void()>& f)
  {
    try
    {
      f();
    }
    catch(const E& e)
    {
      return e.what();
    }
    catch(const std::exception& e)
    {
      return std::string("<other exception: ") + e.what() + ">";
    }
    return "<nothing thrown>";
  }

  /** Whether text contains part. */
  inline bool contains(const std::string& text, const std::string& part)
  {
    return text.find(part) != std::string::npos;
  }

  /** Whether text starts with prefix. */
  inline bool startsWith(const std::string& text, const std::string& prefix)
  {
    return text.compare(0, prefix.size(), prefix) == 0;
  }
}
