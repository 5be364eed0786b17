/**
 * @file Tools/Streams/OutStreams.h
 *
 * Output streams that write .cfg text: OutMapString (to memory) and OutMapFile (to a file,
 * atomically: the text goes to a temporary file that replaces the target only when complete).
 */

#pragma once

#include "Tools/Streams/InOut.h"
#include "Tools/Streams/SimpleMap.h"
#include <memory>
#include <string>
#include <vector>

class OutMap : public Out
{
public:
  OutMap();

  /** The .cfg text of everything written so far. */
  std::string text() const;

  void beginRecord() override;
  void endRecord() override;
  void beginField(const char* name) override;
  void endField() override;
  void beginArray(std::size_t size) override;
  void beginElement(std::size_t index) override;
  void endElement() override;
  void endArray() override;
  void writeBool(bool value) override;
  void writeInteger(long long value) override;
  void writeUnsigned(unsigned long long value) override;
  void writeFloat(double value, bool singlePrecision) override;
  void writeAngle(float value) override;
  void writeString(const std::string& value) override;
  void writeEnum(int value, const EnumDescriptor& descriptor) override;

private:
  SimpleMap::Value root;
  std::vector<SimpleMap::Value*> stack; /**< The value being written. */
  int depth = 0;

  void literal(const std::string& text, bool quoted = false);
};

class OutMapString : public OutMap
{};

/** Writes .cfg text to a file when destroyed or when commit() is called. */
class OutMapFile : public OutMap
{
public:
  explicit OutMapFile(const std::string& fileName);
  ~OutMapFile() override;

  /** Writes the file atomically; throws std::runtime_error on failure. */
  void commit();

private:
  std::string fileName;
  bool committed = false;
};
