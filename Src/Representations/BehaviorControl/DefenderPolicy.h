/**
 * @file Representations/BehaviorControl/DefenderPolicy.h
 *
 * The MCSDA defender's policy as the trainer exports it: a forest of binary decision trees over
 * the DefenderFeatures (a single tree is a forest of one). Each tree votes for an action; the
 * action with most votes wins, ties going to the earlier action. Stored as a .cfg file and
 * read with the framework's configuration streams, so it loads unchanged in B-Human.
 */

#pragma once

#include "Representations/BehaviorControl/DefenderAction.h"
#include "Representations/BehaviorControl/DefenderFeatures.h"
#include "Tools/Streams/AutoStreamable.h"
#include <string>
#include <vector>

/** A node of a tree: an inner node compares one feature with a threshold, a leaf names an action. */
STREAMABLE(DefenderPolicyNode,
{,
  (int)(-1) feature, /**< The index into DefenderFeatures::goalLineValues() (0 .. 5: the paper's); -1: this node is a leaf. */
  (float)(0.f) threshold, /**< Inner nodes: go to below if the feature is < threshold, else to above. */
  (int)(0) below, /**< Index of the next node (inner nodes only; always greater than this node's index). */
  (int)(0) above,
  (DefenderAction::Action)(DefenderAction::stand) action, /**< Leaves only. */
});

STREAMABLE(DefenderPolicyTree,
{,
  (std::vector<DefenderPolicyNode>) nodes, /**< nodes[0] is the root. */
});

STREAMABLE(DefenderPolicy,
{
  /**
   * The action of the policy for a state.
   * @param ownGoal The own goal's centre (field frame), for the goal-line features.
   * @return stand if the policy is empty or invalid.
   */
  DefenderAction::Action decide(const DefenderFeatures& features, const Vector2f& ownGoal) const;

  /** Whether a node uses a goal-line feature (6 .. 9). */
  bool usesGoalLine() const;

  /**
   * Checks what a valid policy is: a leaf has feature -1 and an action; an inner node a feature
   * index, a finite threshold and both children after it inside the tree (so no cycles).
   * @return An empty string if the policy is valid, else what is wrong.
   */
  std::string check() const,

  (std::string)("") name, /**< What the trainer wrote it from, e.g. "mcsda iteration 500". */
  (int)(0) iteration, /**< The MCSDA iteration (0: imitation). */
  (std::vector<DefenderPolicyTree>) trees,
});
