/**
 * @file Tools/Module/ModuleManager.cpp
 *
 * Provider selection and topological ordering of the module graph.
 */

#include "ModuleManager.h"
#include "Tools/Messages.h"
#include "Platform/File.h"
#include "Tools/Streams/InStreams.h"
#include <algorithm>
#include <map>
#include <set>

ThreadsConfiguration ModuleManager::loadConfiguration(std::string& path)
{
  path = File::findConfigFile("threads.cfg");
  if(path.empty())
    throw ConfigError(Messages::notOnSearchPath("threads.cfg"));
  ThreadsConfiguration configuration;
  InMapFile stream(path);
  stream >> configuration;
  return configuration;
}

ModuleManager::ModuleManager(const ThreadsConfiguration& configuration, const std::string& source)
{
  // Select the providers.
  std::map<std::string, std::string> providerOf; // representation -> module
  std::vector<std::string> moduleOrder; // modules in order of first appearance
  for(const ThreadConfiguration& thread : configuration.threads)
    for(const RepresentationProvider& entry : thread.representationProviders)
    {
      const ModuleDescriptor* descriptor = ModuleDescriptor::find(entry.provider);
      if(!descriptor)
        throw ModuleGraphError(source + ": thread " + thread.name + ": unknown module '" + entry.provider + "' selected as provider of '" + entry.representation + "'");
      bool provides = false;
      for(const ModuleBase::Info& info : descriptor->getInfo())
        provides |= (info.kind == ModuleBase::Info::provided || info.kind == ModuleBase::Info::providedWithoutModify) && entry.representation == info.representation;
      if(!provides)
        throw ModuleGraphError(source + ": thread " + thread.name + ": module '" + entry.provider + "' does not provide '" + entry.representation + "'");
      const auto previous = providerOf.find(entry.representation);
      if(previous != providerOf.end())
        throw ModuleGraphError(source + ": two providers for '" + entry.representation + "': " + previous->second + " and " + entry.provider);
      providerOf[entry.representation] = entry.provider;
      if(std::find(moduleOrder.begin(), moduleOrder.end(), entry.provider) == moduleOrder.end())
        moduleOrder.push_back(entry.provider);
    }
  const std::set<std::string> defaults(configuration.defaultRepresentations.begin(), configuration.defaultRepresentations.end());

  // Collect each module's selected representations and requirements.
  std::vector<Node> unordered;
  for(const std::string& name : moduleOrder)
  {
    Node node{ModuleDescriptor::find(name), {}, {}, nullptr, {}, nullptr};
    for(const ModuleBase::Info& info : node.descriptor->getInfo())
    {
      const bool provided = info.kind == ModuleBase::Info::provided || info.kind == ModuleBase::Info::providedWithoutModify;
      const auto selected = providerOf.find(info.representation); // find, not []: must not add a provider ""
      if(provided && selected != providerOf.end() && selected->second == name)
        node.provides.push_back(info);
      else if(info.kind == ModuleBase::Info::required)
      {
        if(!providerOf.count(info.representation) && !defaults.count(info.representation))
          throw ModuleGraphError(source + ": representation '" + std::string(info.representation) + "' required by '" + name +
            "' has no provider (select one in representationProviders or list it in defaultRepresentations)");
        if(std::find(node.requires_.begin(), node.requires_.end(), info.representation) == node.requires_.end())
          node.requires_.push_back(info.representation);
      }
    }
    unordered.push_back(std::move(node));
  }

  // Order them (Kahn's algorithm, ties broken by order of appearance: deterministic).
  auto dependsOn = [&](const Node& node) {
    std::vector<std::string> modules;
    for(const std::string& representation : node.requires_)
    {
      const auto provider = providerOf.find(representation);
      if(provider != providerOf.end() && provider->second != node.descriptor->name)
        modules.push_back(provider->second);
    }
    return modules;
  };
  std::set<std::string> done;
  std::vector<bool> placed(unordered.size(), false);
  while(nodes.size() < unordered.size())
  {
    bool progress = false;
    for(std::size_t i = 0; i < unordered.size(); ++i)
    {
      if(placed[i])
        continue;
      const std::vector<std::string> dependencies = dependsOn(unordered[i]);
      if(std::all_of(dependencies.begin(), dependencies.end(), [&](const std::string& m) { return done.count(m) != 0; }))
      {
        placed[i] = true;
        done.insert(unordered[i].descriptor->name);
        nodes.push_back(std::move(unordered[i]));
        progress = true;
        break;
      }
    }
    if(!progress)
    {
      // Every remaining module waits for another one: follow the waits until one repeats.
      std::map<std::string, std::size_t> index;
      for(std::size_t i = 0; i < unordered.size(); ++i)
        if(!placed[i])
          index[unordered[i].descriptor->name] = i;
      std::vector<std::string> path;
      std::string current = index.begin()->first;
      while(std::find(path.begin(), path.end(), current) == path.end())
      {
        path.push_back(current);
        const Node& node = unordered[index[current]];
        for(const std::string& representation : node.requires_)
        {
          const auto provider = providerOf.find(representation);
          if(provider != providerOf.end() && provider->second != current && index.count(provider->second) && !done.count(provider->second))
          {
            current = provider->second;
            break;
          }
        }
      }
      std::string cycle;
      const auto start = std::find(path.begin(), path.end(), current);
      for(auto i = start; i != path.end(); ++i)
        cycle += *i + " -> ";
      throw ModuleGraphError(source + ": cycle in the module graph: " + cycle + current);
    }
  }
}

ModuleManager::ModuleManager(const ModuleManager& other, Blackboard& blackboard)
{
  Blackboard::Scope scope(blackboard);
  nodes.reserve(other.nodes.size());
  for(const Node& node : other.nodes)
  {
    if(!node.instance)
      throw std::logic_error(std::string("module ") + node.descriptor->name + " cannot be copied before it exists");
    nodes.push_back({node.descriptor, node.provides, node.requires_, std::unique_ptr<ModuleBase>(node.descriptor->copy(*node.instance)), {}, nullptr});
  }
}

void ModuleManager::instantiate(Blackboard& blackboard)
{
  Blackboard::Scope scope(blackboard);
  for(Node& node : nodes)
  {
    node.instance.reset(node.descriptor->create());
    node.targets.clear();
  }
}

void ModuleManager::execute(Blackboard& blackboard)
{
  Blackboard::Scope scope(blackboard);
  for(Node& node : nodes)
  {
    node.instance->beforeUpdates();
    if(node.targets.size() != node.provides.size() || node.targetsFor != &blackboard)
    {
      node.targetsFor = &blackboard;
      // The provided representations are looked up (and allocated) once, in the first frame.
      node.targets.clear();
      for(const ModuleBase::Info& info : node.provides)
        node.targets.push_back(&info.target(blackboard));
    }
    for(std::size_t i = 0; i < node.provides.size(); ++i)
      node.provides[i].update(*node.instance, *node.targets[i]);
  }
}

std::string ModuleManager::describe() const
{
  std::string text;
  for(const Node& node : nodes)
  {
    text += node.descriptor->name;
    text += " provides";
    for(const ModuleBase::Info& info : node.provides)
      text += std::string(" ") + info.representation;
    if(!node.requires_.empty())
    {
      text += "; requires";
      for(const std::string& representation : node.requires_)
        text += " " + representation;
    }
    text += "\n";
  }
  return text;
}
