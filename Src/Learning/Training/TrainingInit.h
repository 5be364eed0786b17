/**
 * @file Learning/Training/TrainingInit.h
 *
 * What iteration 0 of an MCSDA training is (mcsda train --init): imitation, the policy learned
 * from the demonstrations; or none, the paper's non-initialised learner (Fig. 5): a policy that
 * always stands and an empty dataset (Docs/MCSDA.md, "Non-initialised training").
 */

#pragma once

#include <string>
#include <vector>

enum class TrainingInit
{
  imitation,
  none,
};

namespace TrainingInits
{
  /** "imitation" or "none", as --init takes them. */
  std::string name(TrainingInit init);

  /** Every name, in the enum's order. */
  std::vector<std::string> names();

  /** False (init unchanged) for a name that is none of them. */
  bool parse(const std::string& name, TrainingInit& init);
}
