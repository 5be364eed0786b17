/**
 * @file Learning/Training/LearnerPolicy.h
 *
 * Puts a policy into a robot of a match. DefenderPolicyProvider provides the policy it loaded
 * once, in the robot's first frame; after that frame the trainer (or an evaluation) replaces the
 * DefenderPolicy in the robot's blackboard, and the robot's DefenderActionProvider decides with it.
 */

#pragma once

#include "Representations/BehaviorControl/DefenderPolicy.h"
#include "Simulation/Match/Match.h"

/** A policy of one leaf: it always chooses `action`. */
DefenderPolicy singleActionPolicy(DefenderAction::Action action, const std::string& name);

/**
 * Plays the first step if none was played yet, then gives robot `robot` the policy (the other
 * robots have none: DefenderPolicyProvider loads the file's policy only in the defenders).
 */
void installPolicy(Match& match, int robot, const DefenderPolicy& policy);

/** Gives the defender (player SimModel::defenderNumber) of team 0 or 1 the policy; throws std::runtime_error if the team has none. */
void installDefenderPolicy(Match& match, int team, const DefenderPolicy& policy);
