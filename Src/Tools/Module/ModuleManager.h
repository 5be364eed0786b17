/**
 * @file Tools/Module/ModuleManager.h
 *
 * Builds and runs the module graph of one robot: reads threads.cfg (B-Human 2021 syntax) from the
 * configuration search path, selects one provider per representation, checks that every required
 * representation has a provider (or is listed in defaultRepresentations), orders the modules so
 * that each runs after the providers of what it requires, and reports a missing provider or a
 * cycle by name. All threads of threads.cfg are merged into one sequential frame.
 */

#pragma once

#include "Tools/Module/Module.h"
#include "Tools/Streams/AutoStreamable.h"
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

STREAMABLE(RepresentationProvider,
{,
  (std::string) representation,
  (std::string) provider,
});

STREAMABLE(ThreadConfiguration,
{,
  (std::string) name,
  (int)(0) priority,
  (int)(0) debugReceiverSize,
  (int)(0) debugSenderSize,
  (int)(0) debugSenderInfrastructureSize,
  (std::string) executionUnit,
  (std::vector<RepresentationProvider>) representationProviders,
});

STREAMABLE(ThreadsConfiguration,
{,
  (std::vector<std::string>) defaultRepresentations,
  (std::vector<ThreadConfiguration>) threads,
});

/** A module graph that cannot be built: unknown module, missing provider, cycle, ... */
class ModuleGraphError : public std::runtime_error
{
public:
  explicit ModuleGraphError(const std::string& message) : std::runtime_error(message) {}
};

class ModuleManager
{
public:
  /** One selected module, in execution order. */
  struct Node
  {
    const ModuleDescriptor* descriptor;
    std::vector<ModuleBase::Info> provides; /**< The selected representations it provides. */
    std::vector<std::string> requires_; /**< The representations it requires. */
    std::unique_ptr<ModuleBase> instance;
    std::vector<Streamable*> targets; /**< The blackboard's representations of provides, looked up once. */
    const Blackboard* targetsFor = nullptr; /**< The blackboard targets point into. */
  };

  /**
   * Builds the graph from a configuration (no instances yet).
   * @param source Name used in error messages (e.g. the threads.cfg path).
   */
  ModuleManager(const ThreadsConfiguration& configuration, const std::string& source);

  /**
   * A copy of another graph with every module copied (ModuleDescriptor::copy) onto `blackboard`,
   * which must already hold copies of the other graph's representations (Blackboard::copyFrom).
   */
  ModuleManager(const ModuleManager& other, Blackboard& blackboard);
  ModuleManager(const ModuleManager&) = delete;
  ModuleManager& operator=(const ModuleManager&) = delete;

  /** Reads threads.cfg from the current search path (ConfigError / ModuleGraphError on problems). */
  static ThreadsConfiguration loadConfiguration(std::string& path);

  /** Creates the module instances on the given blackboard (in execution order). */
  void instantiate(Blackboard& blackboard);

  /** Executes one frame: every module's update for each selected representation. */
  void execute(Blackboard& blackboard);

  const std::vector<Node>& getNodes() const { return nodes; }

  /** A readable description of the graph (one module per line with what it provides/requires). */
  std::string describe() const;

private:
  std::vector<Node> nodes;
};
