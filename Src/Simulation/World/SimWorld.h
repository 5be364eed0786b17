/**
 * @file Simulation/World/SimWorld.h
 *
 * The world's clock: a new match's WorldState, and one step of the fixed period
 * (physics, then referee). Nothing here knows about behaviour; the robots' commands are in
 * the state, so a copied state steps on exactly as the original.
 */

#pragma once

#include "SimEvent.h"
#include "SimModel.h"
#include "WorldState.h"
#include <cstdint>
#include <vector>

namespace SimWorld
{
  /** The state at kick-off of a match: robots at their start poses, INITIAL, the random generator seeded. */
  WorldState initialState(const SimModel& model, std::uint64_t seed, int kickOffTeam = 0);

  /** One step of model.match.stepDuration ms. Events of the step are appended if events is given. */
  void step(const SimModel& model, WorldState& state, std::vector<SimEvent>* events = nullptr);
}
