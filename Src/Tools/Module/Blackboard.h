/**
 * @file Tools/Module/Blackboard.h
 *
 * The blackboard of one robot: every representation exists once, by name, and modules, cards and
 * skills hold references to it. Each simulated robot has its own blackboard; the one being built
 * or executed on this thread is made current with a Blackboard::Scope.
 */

#pragma once

#include "Tools/Streams/Streamable.h"
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <typeindex>
#include <vector>

class Blackboard
{
public:
  /** Makes a blackboard current on this thread for the lifetime of the scope (nests). */
  class Scope
  {
  public:
    explicit Scope(Blackboard& blackboard);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

  private:
    Blackboard* previous;
  };

  Blackboard() = default;
  Blackboard(const Blackboard&) = delete;
  Blackboard& operator=(const Blackboard&) = delete;

  /** The representation with this name, default-constructed on first use. Its address never changes. */
  template<typename T> T& alloc(const char* name)
  {
    const auto i = entries.find(name);
    if(i != entries.end())
    {
      if(i->second.type != std::type_index(typeid(T)))
        throw std::logic_error(std::string("representation '") + name + "' is used with two different types");
      return static_cast<T&>(*i->second.data);
    }
    Entry& entry = entries.emplace(name, Entry{std::make_unique<T>(), std::type_index(typeid(T)), &copyOf<T>}).first->second;
    return static_cast<T&>(*entry.data);
  }

  /**
   * Host extension (whole-match snapshots): makes this blackboard, which must be empty, a copy of
   * another one, every representation copy-constructed. Throws std::logic_error if it is not empty.
   */
  void copyFrom(const Blackboard& other);

  /** Whether a representation exists. */
  bool exists(const std::string& name) const { return entries.count(name) != 0; }

  /** A representation by name; throws std::out_of_range if it does not exist. */
  Streamable& operator[](const std::string& name);
  const Streamable& operator[](const std::string& name) const;

  /** The names of all representations, sorted. */
  std::vector<std::string> getNames() const;

  /** The blackboard current on this thread; throws std::logic_error if there is none. */
  static Blackboard& getInstance();

private:
  template<typename T> static std::unique_ptr<Streamable> copyOf(const Streamable& representation)
  {
    return std::make_unique<T>(static_cast<const T&>(representation));
  }

  struct Entry
  {
    std::unique_ptr<Streamable> data;
    std::type_index type;
    std::unique_ptr<Streamable> (*copy)(const Streamable& representation);
  };
  std::map<std::string, Entry> entries;
};
