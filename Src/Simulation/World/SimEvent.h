/**
 * @file Simulation/World/SimEvent.h
 *
 * What happened in a step, for statistics and the match log.
 */

#pragma once

#include "Tools/Math/Eigen.h"
#include <cstdint>

struct SimEvent
{
  enum Type : std::uint8_t
  {
    touch, /**< robot touched the ball (walking into it, or it bounced off) */
    kick, /**< robot kicked the ball (detail: KickInfo::KickType) */
    goal, /**< team scored */
    out, /**< the ball left the field; detail: the set play that follows */
    gameState, /**< detail: the new STATE_* */
    penalty, /**< robot was penalised; detail: PENALTY_* */
    unpenalized, /**< robot's penalty ended */
    fall, /**< robot fell */
    placement, /**< the referee moved robot to a legal position */
  };
  Type type = touch;
  unsigned time = 0;
  int robot = -1;
  int team = -1;
  int detail = 0;
  Vector2f position = Vector2f::Zero(); /**< The ball's position (world, mm). */
};
