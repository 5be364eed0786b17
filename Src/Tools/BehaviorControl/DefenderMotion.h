/**
 * @file Tools/BehaviorControl/DefenderMotion.h
 *
 * How the MCSDA defender carries out its actions, stated once for the robot and the trainer:
 * which actions are feasible where it stands, and the walk request that executes one.
 * MCSDADefenderCard plays it on the robot; the trainer's feasibility and its full-simulator
 * rollouts call the same functions, so that the policy is trained on the motion it plays with.
 * The parameters are the card's attribute `motion` (BehaviorControl/mcsdaDefenderCard.cfg).
 * Positions and poses are in the own team's field frame.
 */

#pragma once

#include "Representations/BehaviorControl/DefenderAction.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Tools/Math/Angle.h"
#include "Tools/Math/Pose2f.h"
#include "Tools/Streams/AutoStreamable.h"
#include <string>
#include <vector>

STREAMABLE(DefenderMotionParameters,
{,
  (float) walkSpeed, /**< The speed of the move actions (fraction of the maximum). */
  (float) turnGain, /**< Turn speed ratio per radian off the ball direction. */
  (float) feasibilityLookahead, /**< A move is made only if a point this far along it (mm) ... */
  (float) fieldMargin, /**< ... is within the field lines plus this margin (mm); else the robot stands. */
  (Angle) standBallAngle, /**< Standing still (no action to walk) turns only if the ball is more than this off. */
});

/** What the defender does for an action: stand, or walk at a relative speed (rotation, x, y as ratios). */
struct DefenderWalk
{
  bool stand = true;
  Pose2f speed;
};

namespace DefenderMotion
{
  /** A parameter outside its range: its attribute in the group motion, its value and the rule it breaks. */
  struct ParameterProblem
  {
    std::string attribute;
    float value;
    std::string rule;
  };

  /**
   * The parameters outside their ranges, stated once for the card (which stands instead of walking
   * with them) and the trainer (which rejects the file).
   */
  std::vector<ParameterProblem> parameterProblems(const DefenderMotionParameters& parameters);

  /** Whether the action may be taken at this position: stand always, a move if it stays on the field. */
  bool isFeasible(DefenderAction::Action action, const Vector2f& positionOnField, const FieldDimensions& field, const DefenderMotionParameters& parameters);

  /**
   * The walk that carries out an action: along the action's field axis at walkSpeed (stand for
   * an infeasible move), always turning towards the ball (given relative to the robot).
   */
  DefenderWalk walk(DefenderAction::Action action, const Pose2f& poseOnField, const Vector2f& ballRelative, const FieldDimensions& field, const DefenderMotionParameters& parameters);
}
