/**
 * @file Simulation/World/SimWorld.cpp
 */

#include "SimWorld.h"
#include "SimPhysics.h"
#include "SimReferee.h"
#include "Tools/Communication/RoboCupGameControlData.h"

WorldState SimWorld::initialState(const SimModel& model, std::uint64_t seed, int kickOffTeam)
{
  WorldState state;
  state.random.reseed(seed);
  SimReferee::start(model, state, kickOffTeam);
  return state;
}

void SimWorld::step(const SimModel& model, WorldState& state, std::vector<SimEvent>* events)
{
  if(state.game.over)
    return;
  const float dt = static_cast<float>(model.match.stepDuration) / 1000.f;
  // Robots may only move in READY and PLAYING (in INITIAL, SET and FINISHED they stand).
  const bool mayMove = state.game.state == STATE_READY || state.game.state == STATE_PLAYING;
  if(!mayMove)
    for(int i = 0; i < state.robotCount; ++i)
      if(state.robots[i].phase == SimRobotState::walking || state.robots[i].phase == SimRobotState::kicking)
      {
        state.robots[i].phase = SimRobotState::standing;
        state.robots[i].kickContact = 0;
        state.robots[i].speed = Pose2f();
      }
  if(mayMove)
    SimPhysics::step(model, state, dt, events);
  state.time += static_cast<unsigned>(model.match.stepDuration);
  SimReferee::step(model, state, events);
}
