/**
 * @file Tools/Streams/InStreams.cpp
 *
 * Implementation of the strict .cfg input streams.
 */

#include "InStreams.h"
#include "Tools/Messages.h"
#include "Platform/File.h"
#include "Tools/Math/Constants.h"
#include <cctype>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <list>
#include <mutex>
#include <sys/stat.h>

InMap::InMap(std::shared_ptr<const SimpleMap> map, const std::string& name)
{
  setMap(std::move(map), name);
}

void InMap::setMap(std::shared_ptr<const SimpleMap> newMap, const std::string& newName)
{
  map = std::move(newMap);
  streamName = newName;
  values.clear();
  records.clear();
  used.clear();
  errors.clear();
  depth = 0;
  values.push_back({&map->root(), "", 0});
}

void InMap::error(int line, const std::string& message)
{
  const std::string attribute = Messages::cut(path());
  errors.push_back(streamName + ":" + std::to_string(line) + ": " + (attribute.empty() ? "" : "attribute '" + attribute + "': ") + message);
}

void InMap::reportError(const std::string& message)
{
  const SimpleMap::Value* value = values.empty() ? nullptr : values.back().value;
  error(value ? value->line : 1, message);
}

bool InMap::select(const char* name)
{
  const SimpleMap::Value& root = map->root();
  const SimpleMap::Value* value = root.kind == SimpleMap::Value::record ? root.find(name) : nullptr;
  if(!value)
    return false;
  values.resize(1);
  selected = name;
  values.push_back({value, selected.c_str(), 0});
  return true;
}

std::string InMap::path() const
{
  std::string result;
  for(const Frame& frame : values)
    if(!frame.name)
      result += "[" + std::to_string(frame.index) + "]";
    else if(*frame.name)
      result += (result.empty() ? "" : ".") + std::string(frame.name);
  return result;
}

void InMap::beginRecord()
{
  const SimpleMap::Value* value = values.back().value;
  if(value && value->kind != SimpleMap::Value::record)
  {
    error(value->line, std::string("expected a record {...}, found ") + value->kindName());
    value = nullptr;
  }
  records.push_back({value, used.size(), 0});
  used.resize(used.size() + (value ? value->fields.size() : 0), 0);
  ++depth;
}

void InMap::endRecord()
{
  const RecordFrame frame = records.back();
  if(frame.record)
    for(std::size_t i = 0; i < frame.record->fields.size(); ++i)
      if(!used[frame.usedStart + i])
      {
        values.push_back({nullptr, frame.record->fields[i].first.c_str(), 0});
        errors.push_back(streamName + ":" + std::to_string(frame.record->fieldLines[i]) + ": unknown attribute '" + Messages::cut(path()) + "'");
        values.pop_back();
      }
  used.resize(frame.usedStart);
  records.pop_back();
  if(--depth == 0 && !errors.empty())
  {
    std::string message;
    for(const std::string& e : errors)
      message += (message.empty() ? "" : "\n") + e;
    throw ConfigError(message);
  }
}

bool InMap::beginField(const char* name)
{
  RecordFrame& frame = records.back();
  if(!frame.record)
  {
    values.push_back({nullptr, name, 0});
    return false;
  }
  const auto& fields = frame.record->fields;
  for(std::size_t k = 0, i = frame.next; k < fields.size(); ++k, ++i)
  {
    if(i >= fields.size())
      i = 0;
    if(fields[i].first == name)
    {
      used[frame.usedStart + i] = 1;
      frame.next = i + 1;
      values.push_back({fields[i].second.get(), name, 0});
      return true;
    }
  }
  values.push_back({nullptr, name, 0});
  errors.push_back(streamName + ":" + std::to_string(frame.record->line) + ": missing attribute '" + Messages::cut(path()) + "'");
  return false;
}

void InMap::endField()
{
  values.pop_back();
}

std::size_t InMap::beginArray()
{
  const SimpleMap::Value* value = values.back().value;
  if(!value)
    return 0;
  if(value->kind != SimpleMap::Value::array)
  {
    error(value->line, std::string("expected an array [...], found ") + value->kindName());
    values.back().value = nullptr;
    return 0;
  }
  return value->elements.size();
}

void InMap::beginElement(std::size_t index)
{
  const SimpleMap::Value* array = values.back().value;
  values.push_back({array && index < array->elements.size() ? array->elements[index].get() : nullptr, nullptr, index});
}

void InMap::endElement()
{
  values.pop_back();
}

void InMap::endArray() {}

const SimpleMap::Value* InMap::literal(const char* expected)
{
  const SimpleMap::Value* value = values.back().value;
  if(value && value->kind != SimpleMap::Value::literal)
  {
    error(value->line, std::string("expected ") + expected + ", found " + value->kindName());
    return nullptr;
  }
  return value;
}

namespace
{
  /** Whether text is a decimal literal: [+-] digits [. digits] [e [+-] digits], digits on at least one side of the point. */
  bool isDecimal(const std::string& text)
  {
    std::size_t i = 0;
    auto digits = [&text, &i] {
      const std::size_t start = i;
      while(i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])))
        ++i;
      return i - start;
    };
    if(i < text.size() && (text[i] == '+' || text[i] == '-'))
      ++i;
    std::size_t mantissa = digits();
    if(i < text.size() && text[i] == '.')
    {
      ++i;
      mantissa += digits();
    }
    if(mantissa == 0)
      return false;
    if(i < text.size() && (text[i] == 'e' || text[i] == 'E'))
    {
      ++i;
      if(i < text.size() && (text[i] == '+' || text[i] == '-'))
        ++i;
      if(digits() == 0)
        return false;
    }
    return i == text.size();
  }

  /**
   * Whether a value is finite in single precision (most values are floats): below the largest
   * float plus half its ulp (2^103), so that the largest float as written with 9 digits
   * (3.40282347e+38) still reads. An underflow reads as 0 or a denormal.
   */
  bool fitsFloat(double value)
  {
    static const double floatLimit = static_cast<double>(std::numeric_limits<float>::max()) + std::ldexp(1., 103);
    return std::abs(value) < floatLimit;
  }

  /** Whether text is what strtod reads as nan or inf (then it is a number, but not a finite one). */
  bool isNonFinite(const std::string& text)
  {
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    return !text.empty() && end == text.c_str() + text.size() && !std::isfinite(value);
  }
}

InMap::Number InMap::parseNumber(const std::string& text, double& value)
{
  if(isDecimal(text))
  {
    // from_chars and strtod both round correctly; from_chars is the faster (a policy has thousands of numbers per robot).
    const char* const begin = text.c_str() + (text[0] == '+' ? 1 : 0);
    const char* const end = text.c_str() + text.size();
    const std::from_chars_result parsed = std::from_chars(begin, end, value);
    if(parsed.ec != std::errc() || parsed.ptr != end)
      value = std::strtod(text.c_str(), nullptr); // out of range: as strtod has it (infinite or zero)
    return std::isfinite(value) ? Number::valid : Number::notFinite;
  }
  if(resolveSymbol(text, value))
    return Number::valid;
  return isNonFinite(text) ? Number::notFinite : Number::invalid;
}

const SimpleMap::Value* InMap::find(const std::string& attribute) const
{
  const SimpleMap::Value* value = &map->root();
  std::size_t i = 0;
  while(value && i < attribute.size())
  {
    if(attribute[i] == '[')
    {
      const std::size_t close = attribute.find(']', i);
      if(close == std::string::npos || value->kind != SimpleMap::Value::array)
        return nullptr;
      const std::size_t index = std::strtoull(attribute.c_str() + i + 1, nullptr, 10);
      value = index < value->elements.size() ? value->elements[index].get() : nullptr;
      i = close + 1;
    }
    else
    {
      if(attribute[i] == '.')
        ++i;
      const std::size_t end = attribute.find_first_of(".[", i);
      const std::string name = attribute.substr(i, end == std::string::npos ? std::string::npos : end - i);
      value = value->kind == SimpleMap::Value::record ? value->find(name) : nullptr;
      i = end == std::string::npos ? attribute.size() : end;
    }
  }
  return value;
}

void InMap::readBool(bool& value)
{
  if(const SimpleMap::Value* v = literal("true or false"))
  {
    if(v->text == "true" || v->text == "1")
      value = true;
    else if(v->text == "false" || v->text == "0")
      value = false;
    else
      error(v->line, "'" + Messages::cut(v->text) + "' is not a bool (expected true or false)");
  }
}

void InMap::readInteger(long long& value, long long min, long long max)
{
  if(const SimpleMap::Value* v = literal("an integer"))
  {
    errno = 0;
    const char* const text = v->text.c_str();
    const char* end = text + v->text.size();
    long long result = 0;
    const std::from_chars_result parsed = std::from_chars(text, end, result); // base 10, as strtoll's below
    if(parsed.ec != std::errc() || parsed.ptr != end)
    {
      char* stop = nullptr; // '+', leading blanks, out of range: strtoll decides
      result = std::strtoll(text, &stop, 10);
      end = stop;
    }
    double symbolic = 0.;
    if(end != v->text.c_str() + v->text.size() || v->text.empty())
    {
      if(resolveSymbol(v->text, symbolic) && symbolic == std::floor(symbolic) && symbolic >= static_cast<double>(min) && symbolic <= static_cast<double>(max))
        value = static_cast<long long>(symbolic);
      else
      {
        error(v->line, "'" + Messages::cut(v->text) + "' is not an integer");
        return;
      }
    }
    else if(errno == ERANGE || result < min || result > max)
    {
      error(v->line, "'" + Messages::cut(v->text) + "' is out of range [" + std::to_string(min) + ", " + std::to_string(max) + "]");
      return;
    }
    else
      value = result;
    numberRead(static_cast<double>(value));
  }
}

void InMap::readUnsigned(unsigned long long& value, unsigned long long max)
{
  if(const SimpleMap::Value* v = literal("an unsigned integer"))
  {
    errno = 0;
    char* end = nullptr;
    const bool digits = !v->text.empty() && std::isdigit(static_cast<unsigned char>(v->text[0]));
    const unsigned long long result = std::strtoull(v->text.c_str(), &end, 10);
    if(!digits || end != v->text.c_str() + v->text.size())
      error(v->line, "'" + Messages::cut(v->text) + "' is not an unsigned integer");
    else if(errno == ERANGE || result > max)
      error(v->line, "'" + Messages::cut(v->text) + "' is out of range [0, " + std::to_string(max) + "]");
    else
    {
      value = result;
      numberRead(static_cast<double>(value));
    }
  }
}

void InMap::readFloat(double& value)
{
  if(const SimpleMap::Value* v = literal("a number"))
  {
    double number = 0.;
    Number parsed = parseNumber(v->text, number);
    if(parsed == Number::valid && !fitsFloat(number))
      parsed = Number::notFinite;
    if(parsed == Number::valid)
    {
      value = number;
      numberRead(value);
    }
    else
      error(v->line, "'" + Messages::cut(v->text) + (parsed == Number::notFinite ? "' is not a finite number" : "' is not a number"));
  }
}

void InMap::readAngle(float& value)
{
  if(const SimpleMap::Value* v = literal("an angle"))
  {
    std::string text = v->text;
    double factor = 1.;
    auto endsWith = [&text](const std::string& suffix) {
      return text.size() > suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    if(endsWith("deg"))
    {
      factor = pi / 180.;
      text.resize(text.size() - 3);
    }
    else if(endsWith("\xc2\xb0"))
    {
      factor = pi / 180.;
      text.resize(text.size() - 2);
    }
    else if(endsWith("rad"))
      text.resize(text.size() - 3);
    else if(endsWith("pi"))
    {
      factor = pi;
      text.resize(text.size() - 2);
    }
    while(!text.empty() && (text.back() == ' ' || text.back() == '\t'))
      text.pop_back();
    double number = 0.;
    Number parsed = parseNumber(text, number);
    // The limit is the angle's in radians (the empty Rangea is written as +-1.9e40deg).
    if(parsed == Number::valid && !fitsFloat(number * factor))
      parsed = Number::notFinite;
    if(parsed == Number::valid)
    {
      value = static_cast<float>(number * factor);
      numberRead(value);
    }
    else if(parsed == Number::notFinite)
      error(v->line, "'" + Messages::cut(v->text) + "' is not a finite number");
    else
      error(v->line, "'" + Messages::cut(v->text) + "' is not an angle (a number with optional suffix deg, rad or pi)");
  }
}

void InMap::readString(std::string& value)
{
  if(const SimpleMap::Value* v = literal("a string"))
    value = v->text;
}

void InMap::readEnum(int& value, const EnumDescriptor& descriptor)
{
  if(const SimpleMap::Value* v = literal("an enum value"))
  {
    int result = descriptor.valueOf(v->text);
    // numOfXs has no name: it is written as a number, so it is read as one (nothing else is).
    if(result < 0 && v->text == std::to_string(descriptor.names.size()))
      result = static_cast<int>(descriptor.names.size());
    if(result < 0)
      error(v->line, "'" + Messages::cut(v->text) + "' is not a value of " + descriptor.typeName + " (expected one of: " + descriptor.listOfNames() + ")");
    else
      value = result;
  }
}

namespace
{
  /** A file as the parse cache knows it: path, size and modification time. */
  struct FileStamp
  {
    std::string path;
    long long size = -1;
    long long modified = 0; /**< ns */

    bool operator==(const FileStamp& other) const { return path == other.path && size == other.size && modified == other.modified; }
  };

  FileStamp stampOf(const std::string& path)
  {
    struct stat info;
    if(stat(path.c_str(), &info) != 0 || !S_ISREG(info.st_mode))
      return {path, -1, 0};
    return {path, static_cast<long long>(info.st_size), static_cast<long long>(info.st_mtim.tv_sec) * 1000000000LL + info.st_mtim.tv_nsec};
  }

  /**
   * Files of at least cachedSize bytes (the shipped policy: every robot of a match reads it) are
   * read and parsed once while their path, size and modification time stay the same; the last
   * cacheEntries of them are kept. A parse depends on nothing but the text, so this changes no
   * result; a syntax error throws and caches nothing.
   */
  class ParseCache
  {
  public:
    /** The parse of `path`, from the cache or read and parsed now; nullptr if the file cannot be read. */
    std::shared_ptr<const SimpleMap> parsed(const std::string& path)
    {
      constexpr long long cachedSize = 64 * 1024;
      constexpr std::size_t cacheEntries = 4;
      const FileStamp stamp = stampOf(path);
      const bool cached = stamp.size >= cachedSize;
      if(cached)
      {
        std::lock_guard<std::mutex> lock(mutex);
        for(auto entry = entries.begin(); entry != entries.end(); ++entry)
          if(entry->first == stamp)
          {
            entries.splice(entries.begin(), entries, entry);
            return entries.front().second;
          }
      }
      std::string text;
      if(!File::readText(path, text))
        return nullptr;
      std::shared_ptr<const SimpleMap> map = std::make_shared<const SimpleMap>(text, path);
      if(cached)
      {
        std::lock_guard<std::mutex> lock(mutex);
        entries.emplace_front(stamp, map);
        if(entries.size() > cacheEntries)
          entries.pop_back();
      }
      return map;
    }

  private:
    std::mutex mutex;
    std::list<std::pair<FileStamp, std::shared_ptr<const SimpleMap>>> entries; // the most recent first
  };

  /** The process's one cache (a function's static: constructed before its first use by any static initialiser). */
  ParseCache& parseCache()
  {
    static ParseCache cache;
    return cache;
  }
}

InMapFile::InMapFile(const std::string& fileName)
{
  // As in B-Human, a relative name (not starting with "./") is looked for on the configuration
  // search path first; otherwise, and if it is not found there, the name is used as given.
  std::string path = fileName;
  if(!fileName.empty() && fileName[0] != '/' && fileName.rfind("./", 0) != 0)
  {
    const std::string found = File::findConfigFile(fileName);
    if(!found.empty())
      path = found;
  }
  std::shared_ptr<const SimpleMap> parsed = parseCache().parsed(path);
  fileExists = parsed != nullptr;
  setMap(fileExists ? parsed : std::make_shared<const SimpleMap>(std::string(), path), path);
}

InMapString::InMapString(const std::string& text, const std::string& name) : InMap(std::make_shared<const SimpleMap>(text, name), name)
{}

bool InSymbolicMapFile::resolveSymbol(const std::string& text, double& value)
{
  const bool negative = !text.empty() && text[0] == '-';
  std::string name = text.substr(negative ? 1 : 0);
  while(!name.empty() && name[0] == ' ')
    name.erase(0, 1);
  const auto i = symbols.find(name);
  if(i == symbols.end())
    return false;
  value = negative ? -i->second : i->second;
  return true;
}

void InSymbolicMapFile::numberRead(double value)
{
  // Symbols are the top-level attributes, addressed by their plain names.
  const std::string attribute = path();
  if(!attribute.empty() && attribute.find('.') == std::string::npos && attribute.find('[') == std::string::npos)
    symbols[attribute] = value;
}
