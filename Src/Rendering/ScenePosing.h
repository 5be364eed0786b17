/**
 * @file Rendering/ScenePosing.h
 *
 * Poses the robots and the ball of a RenderScene from the simulator's WorldState or from a frame of
 * a match log (robots matched by their scene names, else by team and player number, so that a log
 * plays in another scene such as B-Human's): standing robots upright at their 2D pose,
 * fallen ones lying on their back along their heading, robots off the field (penalised) hidden.
 */

#pragma once

#include "RenderScene.h"
#include "SceneRenderer.h"
#include "Simulation/Match/MatchLogData.h"
#include "Simulation/World/SimModel.h"
#include "Simulation/World/WorldState.h"

namespace ScenePosing
{
  /** One robot at a 2D pose (mm, rad) on the ground, in a phase (SimRobotState::Phase). */
  Pose3f robot(const RenderScene& scene, int robot, float x, float y, float rotation, int phase);

  ScenePoses fromWorld(const RenderScene& scene, const SimModel& model, const WorldState& state);

  ScenePoses fromLog(const RenderScene& scene, const MatchLogHeader& header, const MatchLogFrame& frame);
}
