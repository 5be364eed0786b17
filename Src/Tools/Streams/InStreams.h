/**
 * @file Tools/Streams/InStreams.h
 *
 * Input streams over .cfg text: InMapFile (a file), InMapString (text in memory) and
 * InSymbolicMapFile (numbers may name earlier attributes, as fieldDimensions.cfg does).
 * Reading is strict: a missing or unknown attribute, a value of the wrong type, an unknown enum
 * name or a number out of range is an error. Numbers are decimal literals (no hexadecimal, nan or
 * inf) and finite in single precision (magnitude at most 3.4e38). All errors of one read are collected, and the read
 * throws a ConfigError whose text has one "file:line: message" line per error.
 */

#pragma once

#include "Tools/Streams/InOut.h"
#include "Tools/Streams/SimpleMap.h"
#include <map>
#include <memory>
#include <string>
#include <vector>

class InMap : public In
{
public:
  /** The errors found so far (each "file:line: message"). */
  const std::vector<std::string>& getErrors() const { return errors; }

  /**
   * Makes the next read take only the top-level attribute `name` of the file (strictly, as a
   * whole file would be read); the file's other attributes are not looked at. False (nothing
   * selected) if the file has no such attribute. Not in B-Human: the tools read one card's
   * parameter group with it.
   */
  bool select(const char* name);

  /** The file's name as errors give it. */
  const std::string& fileName() const { return streamName; }

  /**
   * The value at `attribute`, a path from the file's top level as errors write it ("walk.maxTurn",
   * "placements[2].x"); nullptr if there is none.
   */
  const SimpleMap::Value* find(const std::string& attribute) const;

  void beginRecord() override;
  void endRecord() override;
  bool beginField(const char* name) override;
  void endField() override;
  std::size_t beginArray() override;
  void beginElement(std::size_t index) override;
  void endElement() override;
  void endArray() override;
  void readBool(bool& value) override;
  void readInteger(long long& value, long long min, long long max) override;
  void readUnsigned(unsigned long long& value, unsigned long long max) override;
  void readFloat(double& value) override;
  void readAngle(float& value) override;
  void readString(std::string& value) override;
  void readEnum(int& value, const EnumDescriptor& descriptor) override;
  void reportError(const std::string& message) override;

protected:
  InMap(std::shared_ptr<const SimpleMap> map, const std::string& name);
  InMap() = default;
  void setMap(std::shared_ptr<const SimpleMap> map, const std::string& name);

  /** The literal at the top of the stack, or nullptr (after reporting an error if it is not a literal). */
  const SimpleMap::Value* literal(const char* expected);
  void error(int line, const std::string& message);
  std::string path() const;
  enum class Number
  {
    valid,
    notFinite, /**< nan, inf or too large for a float */
    invalid,
  };
  /** Parses a decimal number, or resolves it as a symbol. */
  Number parseNumber(const std::string& text, double& value);
  /** A subclass may give names to numbers. */
  virtual bool resolveSymbol(const std::string&, double&) { return false; }
  /** Called with every number read. */
  virtual void numberRead(double) {}

  std::shared_ptr<const SimpleMap> map; /**< Immutable: InMapFile shares the parse of a large file among its readers. */
  std::string streamName; /**< The file's name (a shared parse may come from another file of the same text). */

private:
  struct Frame
  {
    const SimpleMap::Value* value; /**< The value selected (nullptr: missing or invalid). */
    const char* name; /**< Attribute name ("" for the root; it outlives the frame); nullptr: the element [index]. */
    std::size_t index;
  };
  struct RecordFrame
  {
    const SimpleMap::Value* record; /**< nullptr: the record is invalid, nothing is reported inside. */
    std::size_t usedStart; /**< Where its attributes' flags start in used */
    std::size_t next; /**< The attribute after the last one streamed: streaming follows the file's order, so it is tried first */
  };
  std::vector<Frame> values;
  std::vector<RecordFrame> records;
  std::vector<char> used; /**< Per attribute of every open record: whether it was streamed (one vector, so no allocation per record) */
  std::string selected; /**< The attribute select() chose */
  std::vector<std::string> errors;
  int depth = 0;
};

/**
 * Reads a .cfg file. A relative name is looked for on the current robot's configuration search
 * path first (as B-Human's File does), then as given. A file that cannot be opened makes
 * exists() false; a syntax error throws.
 */
class InMapFile : public InMap
{
public:
  explicit InMapFile(const std::string& fileName);
  bool exists() const { return fileExists; }

private:
  bool fileExists = false;
};

/** Reads .cfg text from memory; name is used in error messages. */
class InMapString : public InMap
{
public:
  InMapString(const std::string& text, const std::string& name = "string");
};

/**
 * Reads a .cfg file in which numbers may be written as the name of an attribute read before,
 * optionally negated (xPosOwnGoal = -xPosOpponentGoal;), as B-Human's fieldDimensions.cfg does.
 */
class InSymbolicMapFile : public InMapFile
{
public:
  explicit InSymbolicMapFile(const std::string& fileName) : InMapFile(fileName) {}

protected:
  bool resolveSymbol(const std::string& text, double& value) override;
  void numberRead(double value) override;

private:
  std::map<std::string, double> symbols;
};
