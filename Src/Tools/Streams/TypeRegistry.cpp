/**
 * @file Tools/Streams/TypeRegistry.cpp
 *
 * Implementation of the enum registry.
 */

#include "TypeRegistry.h"
#include <cxxabi.h>
#include <cstdlib>
#include <map>
#include <memory>
#include <stdexcept>

namespace
{
  struct Registry
  {
    std::map<std::type_index, std::unique_ptr<EnumDescriptor>> byType;
    std::map<std::string, const EnumDescriptor*> byName;
  };

  Registry& registry()
  {
    static Registry theRegistry;
    return theRegistry;
  }

  std::string trim(const std::string& s)
  {
    const std::size_t begin = s.find_first_not_of(" \t\r\n");
    if(begin == std::string::npos)
      return "";
    const std::size_t end = s.find_last_not_of(" \t\r\n");
    return s.substr(begin, end - begin + 1);
  }
}

int EnumDescriptor::valueOf(const std::string& name) const
{
  for(const auto& [alias, value] : aliases)
    if(alias == name)
      return value;
  return -1;
}

std::string EnumDescriptor::listOfNames() const
{
  std::string result;
  for(const auto& [alias, value] : aliases)
    result += (result.empty() ? "" : ", ") + alias;
  return result;
}

void TypeRegistry::addEnum(const std::type_index& type, const char* mangledName, std::initializer_list<const char*> elements)
{
  Registry& r = registry();
  if(r.byType.count(type))
    return;
  auto descriptor = std::make_unique<EnumDescriptor>();
  descriptor->typeName = demangle(mangledName);
  int next = 0;
  for(const char* element : elements)
  {
    const std::string declaration(element);
    const std::size_t assignment = declaration.find('=');
    const std::string name = trim(declaration.substr(0, assignment));
    int value = next;
    if(assignment != std::string::npos)
    {
      // Only assignments to a previous element are allowed (as in B-Human).
      value = descriptor->valueOf(trim(declaration.substr(assignment + 1)));
      if(value < 0)
        throw std::logic_error("ENUM " + descriptor->typeName + ": " + name + " must be assigned a previous element");
    }
    descriptor->aliases.emplace_back(name, value);
    if(static_cast<std::size_t>(value) >= descriptor->names.size())
      descriptor->names.resize(value + 1);
    if(descriptor->names[value].empty())
      descriptor->names[value] = name;
    next = value + 1;
  }
  const EnumDescriptor* d = descriptor.get();
  r.byName[d->typeName] = d;
  const std::size_t colon = d->typeName.rfind("::");
  if(colon != std::string::npos)
    r.byName.emplace(d->typeName.substr(colon + 2), d); // unqualified alias, first one wins
  r.byType.emplace(type, std::move(descriptor));
}

const EnumDescriptor* TypeRegistry::getEnum(const std::type_index& type)
{
  const Registry& r = registry();
  const auto i = r.byType.find(type);
  return i == r.byType.end() ? nullptr : i->second.get();
}

const EnumDescriptor* TypeRegistry::getEnum(const std::string& typeName)
{
  const Registry& r = registry();
  const auto i = r.byName.find(typeName);
  return i == r.byName.end() ? nullptr : i->second;
}

int TypeRegistry::getEnumValue(const std::string& typeName, const std::string& name)
{
  const EnumDescriptor* descriptor = getEnum(typeName);
  return descriptor ? descriptor->valueOf(name) : -1;
}

std::string TypeRegistry::demangle(const char* mangledName)
{
  int status = 0;
  char* demangled = abi::__cxa_demangle(mangledName, nullptr, nullptr, &status);
  if(status != 0 || !demangled)
    return mangledName;
  std::string result(demangled);
  std::free(demangled);
  return result;
}
