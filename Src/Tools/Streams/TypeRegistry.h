/**
 * @file Tools/Streams/TypeRegistry.h
 *
 * Names of the elements of every enum declared with ENUM. The registry is filled during static
 * initialisation and only read afterwards, so it ties no two robots or threads together.
 */

#pragma once

#include <initializer_list>
#include <string>
#include <typeindex>
#include <typeinfo>
#include <vector>

/** The elements of one ENUM: names by value and aliases such as "cherry = numOfBerries". */
struct EnumDescriptor
{
  std::string typeName; /**< Demangled, qualified name, e.g. "BehaviorStatus::Activity". */
  std::vector<std::string> names; /**< Name of each value 0 .. numOfElements - 1. */
  std::vector<std::pair<std::string, int>> aliases; /**< Every element name with its value. */

  /** The value of an element name, or -1. */
  int valueOf(const std::string& name) const;

  /** All element names, comma separated (for error messages). */
  std::string listOfNames() const;
};

class TypeRegistry
{
public:
  /**
   * Registers an enum (called by ENUM).
   * @param elements The element declarations as written, e.g. "apple" or "cherry = numOfBerries".
   */
  template<typename E> static bool addEnum(std::initializer_list<const char*> elements)
  {
    addEnum(std::type_index(typeid(E)), typeid(E).name(), elements);
    return true;
  }

  /** The descriptor of an enum type, or nullptr if it was not declared with ENUM. */
  static const EnumDescriptor* getEnum(const std::type_index& type);

  /** The descriptor of an enum type by its (qualified or unqualified) name, or nullptr. */
  static const EnumDescriptor* getEnum(const std::string& typeName);

  /** The name of an enum value, nullptr if out of range or not an ENUM. */
  template<typename E> static const char* getEnumName(E value)
  {
    const EnumDescriptor* descriptor = getEnum(std::type_index(typeid(E)));
    const auto index = static_cast<std::size_t>(value);
    return descriptor && index < descriptor->names.size() ? descriptor->names[index].c_str() : nullptr;
  }

  /** The value of an enum element given by type name and element name, -1 if unknown. */
  static int getEnumValue(const std::string& typeName, const std::string& name);

  /** Demangles a name as returned by typeid().name(). */
  static std::string demangle(const char* mangledName);

private:
  static void addEnum(const std::type_index& type, const char* mangledName, std::initializer_list<const char*> elements);
};
