/**
 * @file Simulation/World/SimPhysics.h
 *
 * One physics step of the world: every robot's motion (SimMotion), robot-robot contacts
 * (pushed apart; a hard collision may make one fall), the ball rolling with constant
 * deceleration, and its contacts with robots, goal posts and nets. The ball moves in
 * sub-steps of at most a quarter of its radius, so it cannot pass through a robot, a post or
 * a net at any kick speed. Robots stay on the carpet.
 */

#pragma once

#include "SimEvent.h"
#include "SimModel.h"
#include "WorldState.h"
#include <vector>

namespace SimPhysics
{
  /** Restitution of the ball at the goal posts and at the nets. */
  constexpr float postRestitution = 0.5f;
  constexpr float netRestitution = 0.1f;

  /** A robot's contacts with the ball closer together than this (ms) are one touch. */
  constexpr unsigned contactGap = 300;

  /** Advances robots and ball by dt seconds (does not advance the clock). */
  void step(const SimModel& model, WorldState& state, float dt, std::vector<SimEvent>* events);

  /** Rolls a free ball (no contacts) by dt seconds with the model's deceleration. */
  void roll(const SimModel& model, Vector2f& position, Vector2f& velocity, float dt);
}
