/**
 * @file Simulation/Robots/MotionRequestTranslator.h
 *
 * Turns what a robot's behaviour requested (MotionRequest, HeadMotionRequest, both relative
 * to the robot as on a real NAO) into the world-frame command that the simulated motion
 * executes until the next behaviour frame. Relative targets are anchored at the robot's true
 * pose at request time, as odometry would keep them.
 */

#pragma once

#include "Representations/MotionControl/HeadMotionRequest.h"
#include "Representations/MotionControl/MotionRequest.h"
#include "Simulation/World/SimModel.h"
#include "Simulation/World/WorldState.h"

namespace MotionRequestTranslator
{
  /** The world-frame command for a motion request of a robot at truePose. */
  SimMotionCommand translate(const SimModel& model, const MotionRequest& request, const Pose2f& truePose);

  /** The pan angle the head turns to (robot frame, rad), within the head's limits. */
  float headPan(const SimModel& model, const HeadMotionRequest& request);
}
