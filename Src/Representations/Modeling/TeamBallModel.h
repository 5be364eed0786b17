/**
 * @file TeamBallModel.h
 *
 * This file declares the representation of the ball as estimated from the observations of the
 * robot and its teammates.
 */

#pragma once

#include "Tools/Math/Eigen.h"
#include "Tools/Streams/AutoStreamable.h"
#include "Tools/Streams/Enum.h"
#include <vector>

STREAMABLE(TeamBallModel,
{
  /** Whose observations the estimate is based on. */
  ENUM(Contributors,
  {,
    onlyMe, /**< Only the own ball model. */
    oneOther, /**< The ball model of one teammate. */
    multipleOthers, /**< The ball models of several teammates. */
    meAndOthers, /**< The own ball model and those of teammates. */
  }),

  (Vector2f)(Vector2f::Zero()) position, /**< The position (field coordinates, in mm). */
  (Vector2f)(Vector2f::Zero()) velocity, /**< The velocity (field coordinates, in mm/s). */
  (bool)(false) isValid, /**< Whether somebody has seen the ball, i.e. position and velocity mean something. */
  (unsigned)(0) timeWhenLastValid, /**< When the model was last valid (in ms). */
  (unsigned)(0) timeWhenLastSeen, /**< When a teammate last saw the ball (in ms). */
  (Contributors)(onlyMe) contributors, /**< Who contributed to the estimate. */
  (std::vector<Vector2f>) balls, /**< All ball positions that were merged (field coordinates, in mm). */
});
