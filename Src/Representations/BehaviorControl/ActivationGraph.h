/**
 * @file ActivationGraph.h
 *
 * This file declares a representation of the options and states the behavior executed in the
 * current frame.
 */

#pragma once

#include "Tools/Streams/AutoStreamable.h"
#include <string>
#include <vector>

STREAMABLE(ActivationGraph,
{
  int currentDepth = 0; /**< The depth of the option being executed (only used while the graph is built). */

  /** One executed option. */
  STREAMABLE(Node,
  {
    Node() = default;

    /** A node with all attributes given. */
    Node(const std::string& option, int depth, const std::string& state, int optionTime, int stateTime,
         const std::vector<std::string>& parameters = std::vector<std::string>()),

    (std::string) option, /**< The name of the option (card or skill). */
    (int)(0) depth, /**< The depth in the call tree. */
    (std::string) state, /**< The name of its current state (empty if none). */
    (int)(0) optionTime, /**< How long the option has been executed (in ms). */
    (int)(0) stateTime, /**< How long its state has been active (in ms). */
    (std::vector<std::string>) parameters, /**< Its parameters as text. */
  });

  ActivationGraph()
  {
    graph.reserve(100);
  },

  (std::vector<Node>) graph, /**< The executed options in the order of execution. */
});

inline ActivationGraph::Node::Node(const std::string& option, int depth, const std::string& state, int optionTime, int stateTime,
  const std::vector<std::string>& parameters) : option(option), depth(depth), state(state), optionTime(optionTime), stateTime(stateTime), parameters(parameters)
{}

/** The activation graph of the team behavior. */
STREAMABLE_WITH_BASE(TeamActivationGraph, ActivationGraph,
{,
});
