/**
 * @file SimTestSupport.h
 *
 * The simulation tests' model: the default scene and configuration of the source tree, loaded
 * once per test binary.
 */

#pragma once

#include "Simulation/Scene/SceneLoader.h"
#include "Simulation/World/SimModel.h"
#include "Simulation/World/SimWorld.h"
#include "Tools/Communication/RoboCupGameControlData.h"
#include <string>

namespace SimTest
{
  inline const std::string configDirectory = std::string(MCSDA_SOURCE_DIR) + "/Config";
  inline const std::string defaultScene = configDirectory + "/Scenes/Game5vs5.ros2";

  inline const SimModel& model()
  {
    static const SimModel model = SimModel::build(SceneLoader::load(defaultScene), configDirectory);
    return model;
  }

  /** A world in PLAYING with every robot parked off the field (so only what a test puts there matters). */
  inline WorldState emptyPlayingWorld(const SimModel& m = model())
  {
    WorldState state = SimWorld::initialState(m, 7);
    state.game.state = STATE_PLAYING;
    state.game.stateStart = 0;
    for(int i = 0; i < state.robotCount; ++i)
    {
      state.robots[i].phase = SimRobotState::offField;
      state.robots[i].pose = Pose2f(0.f, -4000.f + 500.f * static_cast<float>(i), 3600.f);
      state.robots[i].penaltyEnd = 1u << 30;
      state.robots[i].penalty = PENALTY_MANUAL;
    }
    return state;
  }

  /** Puts robot i on the field at a pose, standing. */
  inline void place(WorldState& state, int i, const Pose2f& pose)
  {
    state.robots[i].phase = SimRobotState::standing;
    state.robots[i].penalty = PENALTY_NONE;
    state.robots[i].pose = pose;
    state.robots[i].command = SimMotionCommand();
  }
}
