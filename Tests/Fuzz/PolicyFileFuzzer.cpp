/**
 * @file PolicyFileFuzzer.cpp
 *
 * libFuzzer target for the policy file: the input is the file's .cfg text, read with
 * PolicyFile::read (the framework's InMapString and DefenderPolicy::check()); a policy it
 * accepts is followed as the plugin would (DefenderPolicy::decide) for states on both sides of
 * its first thresholds. A ConfigError is the expected answer to bad input; anything else that
 * escapes, a crash, a sanitizer report, a hang or a blow-up of memory is a finding. Built and
 * run by Make/fuzz.
 */

#include "FuzzInput.h"
#include "Learning/Policy/PolicyFile.h"
#include "Tools/Streams/SimpleMap.h"

namespace
{
  /** States whose features all lie at a threshold of the policy or just below it, and the origin. */
  std::vector<DefenderFeatures> statesAround(const DefenderPolicy& policy)
  {
    std::vector<DefenderFeatures> states(1);
    for(const DefenderPolicyTree& tree : policy.trees)
      for(const DefenderPolicyNode& node : tree.nodes)
        if(node.feature >= 0 && states.size() < 16)
          for(const float value : {node.threshold, node.threshold - 1.f})
          {
            DefenderFeatures state;
            state.robot = Vector2f(value, value);
            state.ball = Vector2f(value, value);
            state.ballVelocity = Vector2f(value, value);
            states.push_back(state);
          }
    return states;
  }
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string path = FuzzInput::file(FuzzInput::text(data, size), "policy.cfg");
  try
  {
    const DefenderPolicy policy = PolicyFile::read(path);
    for(const DefenderFeatures& state : statesAround(policy))
      policy.decide(state, Vector2f(-4500.f, 0.f) /* any goal exercises the goal-line features */);
    FuzzInput::report("policy: " + std::to_string(policy.trees.size()) + " trees");
  }
  catch(const ConfigError& error)
  {
    FuzzInput::report(std::string("ConfigError: ") + error.what());
  }
  return 0;
}
