/**
 * @file Learning/Training/TrainingDescription.cpp
 */

#include "TrainingDescription.h"
#include "Simulation/World/RandomStreams.h"
#include "Tools/Streams/Crc32.h"
#include "Tools/Streams/OutStreams.h"
#include "Tools/Streams/SimpleMap.h"
#include <cstdio>
#include <map>
#include <sstream>

const char* const TrainingDescription::demonstrationsChecksum = "demonstrationsCrc32";

namespace
{
  /** The name of the initialisation's value (only in a non-initialised training's description). */
  const std::string initName = "init";
}

namespace
{
  /** Appends the literals of a parsed .cfg value as lines "prefix = literal" (records: prefix.name, arrays: prefix[i]). */
  void flatten(const SimpleMap::Value& value, const std::string& prefix, std::string& lines)
  {
    if(value.kind == SimpleMap::Value::literal)
      lines += prefix + " = " + value.text + "\n";
    else if(value.kind == SimpleMap::Value::record)
      for(const auto& field : value.fields)
        flatten(*field.second, prefix.empty() ? field.first : prefix + "." + field.first, lines);
    else
      for(std::size_t i = 0; i < value.elements.size(); ++i)
        flatten(*value.elements[i], prefix + "[" + std::to_string(i) + "]", lines);
  }

  std::string flattened(const std::string& cfgText, const std::string& fileName, const std::string& prefix)
  {
    std::string lines;
    flatten(SimpleMap(cfgText, fileName).root(), prefix, lines);
    return lines;
  }

  /** The values of a description by name. */
  std::map<std::string, std::string> values(const std::string& description)
  {
    std::map<std::string, std::string> result;
    std::istringstream lines(description);
    std::string line;
    while(std::getline(lines, line))
    {
      const std::size_t equals = line.find(" = ");
      if(equals != std::string::npos)
        result[line.substr(0, equals)] = line.substr(equals + 3);
    }
    return result;
  }
}

namespace
{
  /** The lines every training has: mcsda.cfg's (without the iteration count), the defender's and the back-end's. */
  std::string describeParameters(const MCSDAParameters& parameters, const std::string& backendParameters)
  {
    MCSDAParameters withoutIterations = parameters;
    withoutIterations.iterations = 0;
    OutMapString text, motion;
    text << withoutIterations;
    motion << parameters.motion;
    std::string lines;
    for(const auto& [name, value] : values(flattened(text.text(), "mcsda.cfg", "")))
      if(name != "iterations")
        lines += name + " = " + value + "\n";
    lines += "decisionPeriod = " + std::to_string(parameters.decisionPeriod) + "\n";
    lines += flattened(motion.text(), "motion", "motion");
    lines += flattened(backendParameters, parameters.backend + ".cfg", parameters.backend);
    return lines;
  }
}

std::string TrainingDescription::describe(const MCSDAParameters& parameters, const std::string& backendParameters, std::uint32_t demonstrations)
{
  char checksum[16];
  std::snprintf(checksum, sizeof(checksum), "%08x", static_cast<unsigned>(demonstrations));
  return describeParameters(parameters, backendParameters) + demonstrationsChecksum + " = " + checksum + "\n";
}

std::string TrainingDescription::describeUninitialised(const MCSDAParameters& parameters, const std::string& backendParameters)
{
  return describeParameters(parameters, backendParameters) + initName + " = " + TrainingInits::name(TrainingInit::none) + "\n";
}

TrainingInit TrainingDescription::init(const std::string& description)
{
  TrainingInit init = TrainingInit::imitation;
  const std::map<std::string, std::string> all = values(description);
  const auto found = all.find(initName);
  if(found != all.end())
    TrainingInits::parse(found->second, init);
  return init;
}

std::uint64_t TrainingDescription::fingerprint(const std::string& description, std::uint64_t seed)
{
  return RandomStreams::mix(RandomStreams::mix(seed, Crc32::compute(description.data(), description.size())), description.size());
}

std::vector<std::string> TrainingDescription::differing(const std::string& before, const std::string& now)
{
  const std::map<std::string, std::string> a = values(before), b = values(now);
  std::vector<std::string> names;
  for(const auto& [name, value] : a)
  {
    const auto other = b.find(name);
    if(other == b.end() || other->second != value)
      names.push_back(name);
  }
  for(const auto& entry : b)
    if(!a.count(entry.first))
      names.push_back(entry.first);
  return names;
}

std::string TrainingDescription::value(const std::string& description, const std::string& name)
{
  const std::map<std::string, std::string> all = values(description);
  const auto found = all.find(name);
  return found == all.end() ? "none" : found->second;
}
