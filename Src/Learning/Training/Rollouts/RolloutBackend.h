/**
 * @file Learning/Training/Rollouts/RolloutBackend.h
 *
 * The back-ends of MCSDA's Monte Carlo rollouts behind one interface, registered by name (the
 * names of mcsda.cfg's `backend` and of `mcsda train --backend`). A back-end gets what every
 * rollout needs (RolloutSettings) and its own parameters, the file Rollouts/<name>.cfg next to
 * mcsda.cfg. Adding one: a folder Rollouts/<Name>/ with a RolloutBackend subclass, its parameter
 * struct and MCSDA_ROLLOUT_BACKEND, and Config/Learning/Rollouts/<name>.cfg (Docs/Contributing.md).
 */

#pragma once

#include "Learning/Training/RolloutStart.h"
#include "Learning/Training/DefenderReward.h"
#include "Learning/Training/RolloutTrace.h"
#include "Representations/BehaviorControl/DefenderPolicy.h"
#include "Simulation/World/SimModel.h"
#include "Simulation/World/SimRandom.h"
#include "Tools/BehaviorControl/DefenderMotion.h"
#include "Tools/Streams/ParameterRules.h"
#include <memory>
#include <string>
#include <vector>

/** What every back-end is given: the match's model, the search's step, and how the learner moves. */
struct RolloutSettings
{
  const SimModel* model = nullptr;
  int horizon = 0; /**< H: steps per rollout. */
  int decisionPeriod = 0; /**< The length of a step, ms (DefenderActionProvider's). */
  float ballPositionNoise = 0.f; /**< Standard deviation of the learner's ball estimate at a rollout's start, mm. */
  float ballVelocityNoise = 0.f; /**< ... of its velocity, mm/s. */
  DefenderMotionParameters motion; /**< The card's motion (feasibility and walk). */
  RewardWeights reward; /**< The reward's terms (DefenderReward.h). */
};

class RolloutBackend
{
public:
  virtual ~RolloutBackend() = default;

  /** One rollout from a roll-in state: the summed reward of H steps, the first action given, then the policy; its course into trace if given. */
  virtual float rollout(const RolloutStart& start, DefenderAction::Action first, const DefenderPolicy& policy, SimRandom& random, RolloutTrace* trace) const = 0;

  /** Whether its rollouts start from RolloutStart::match (the roll-in then takes a snapshot before every decision). */
  virtual bool needsMatchSnapshots() const { return false; }
};

namespace RolloutBackends
{
  /** Makes a back-end from the settings and the text of its parameter file (named for error messages). */
  using Factory = std::unique_ptr<RolloutBackend> (*)(const RolloutSettings& settings, const std::string& parameters, const std::string& fileName);

  struct Registration
  {
    Registration(const char* name, const char* summary, Factory factory);
  };

  /** The registered names, in alphabetical order. */
  std::vector<std::string> names();

  /** The names as one line for messages and --help: "fullMatch, fullSimulator, simplified". */
  std::string listed();

  /** The one-line summary of a back-end ("" if there is none of that name). */
  std::string summary(const std::string& name);

  /** Whether a back-end of that name is registered. */
  bool exists(const std::string& name);

  /** The parameter file of a back-end: <rolloutsDirectory>/<name>.cfg. */
  std::string parametersFile(const std::string& rolloutsDirectory, const std::string& name);

  /**
   * Makes the back-end `name` with the parameters in its file (its text goes to parametersText if
   * given). Throws std::invalid_argument for an unknown name (listing the names), ConfigError for a
   * missing or malformed file.
   */
  std::unique_ptr<RolloutBackend> create(const std::string& name, const RolloutSettings& settings, const std::string& rolloutsDirectory, std::string* parametersText = nullptr);
}

/** Registers a back-end class that has a constructor (const RolloutSettings&, const Parameters&). */
#define MCSDA_ROLLOUT_BACKEND(Class, Parameters, name, summary) \
  static std::unique_ptr<RolloutBackend> make##Class(const RolloutSettings& settings, const std::string& text, const std::string& fileName) \
  { \
    return std::make_unique<Class>(settings, RolloutBackends::readParameters<Parameters>(text, fileName)); \
  } \
  static RolloutBackends::Registration register##Class(name, summary, make##Class)

namespace RolloutBackends
{
  /**
   * Reads a back-end's parameters strictly from its file's text and checks their ranges with
   * checkRules(ParameterRules&, const Parameters&), which each back-end defines before its
   * registration.
   */
  template<typename Parameters> Parameters readParameters(const std::string& text, const std::string& fileName)
  {
    Parameters parameters;
    InMapString stream(text, fileName);
    stream >> parameters;
    ParameterRules rules(stream);
    checkRules(rules, parameters);
    rules.check();
    return parameters;
  }
}
