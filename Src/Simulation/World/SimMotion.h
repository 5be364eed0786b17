/**
 * @file Simulation/World/SimMotion.h
 *
 * The simulated motion of one robot for one physics step: the walk (holonomic, within the
 * walk limits and accelerations, walkToPose as a proportional controller), the approach to a
 * kick pose with the kick itself (the foot meets the ball at the kick's contact time if the
 * ball is within reach), dribbling by walking through the ball, falls and getting up.
 */

#pragma once

#include "SimEvent.h"
#include "SimModel.h"
#include "WorldState.h"
#include <vector>

namespace SimMotion
{
  /** Moves robot `index` by one step of dt seconds (the state's time is the step's start). */
  void step(const SimModel& model, WorldState& state, int index, float dt, std::vector<SimEvent>* events);

  /** The pose a robot must take to kick the ball at `ball` towards `direction` (world) with a kick. */
  Pose2f kickPose(const SimModel& model, const Vector2f& ball, float direction, KickInfo::KickType kickType);

  /** The walk speed clipped to the limits, scaled by ratios (1: the full limits). */
  Pose2f clipToLimits(const SimWalkParameters& walk, const Pose2f& speed, const Pose2f& ratios);
}
