/**
 * @file Tools/Module/Blackboard.cpp
 *
 * Implementation of the blackboard.
 */

#include "Blackboard.h"

namespace
{
  thread_local Blackboard* currentBlackboard = nullptr;
}

Blackboard::Scope::Scope(Blackboard& blackboard) : previous(currentBlackboard)
{
  currentBlackboard = &blackboard;
}

Blackboard::Scope::~Scope()
{
  currentBlackboard = previous;
}

Blackboard& Blackboard::getInstance()
{
  if(!currentBlackboard)
    throw std::logic_error("no blackboard is current on this thread (missing Blackboard::Scope)");
  return *currentBlackboard;
}

void Blackboard::copyFrom(const Blackboard& other)
{
  if(!entries.empty())
    throw std::logic_error("a blackboard can only be made a copy while it is empty");
  for(const auto& [name, entry] : other.entries)
    entries.emplace(name, Entry{entry.copy(*entry.data), entry.type, entry.copy});
}

Streamable& Blackboard::operator[](const std::string& name)
{
  const auto i = entries.find(name);
  if(i == entries.end())
    throw std::out_of_range("representation '" + name + "' does not exist");
  return *i->second.data;
}

const Streamable& Blackboard::operator[](const std::string& name) const
{
  const auto i = entries.find(name);
  if(i == entries.end())
    throw std::out_of_range("representation '" + name + "' does not exist");
  return *i->second.data;
}

std::vector<std::string> Blackboard::getNames() const
{
  std::vector<std::string> names;
  for(const auto& entry : entries)
    names.push_back(entry.first);
  return names;
}
