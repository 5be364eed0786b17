/**
 * @file Modules/BehaviorControl/BaselineTeamBehaviorControl/BaselineTeamBehaviorControl.h
 *
 * The team behaviour of the baseline teams: it assigns the robot's role (an alternative provider
 * of TeamBehaviorStatus to TeamBehaviorControl). Every robot computes the assignment of the whole
 * team from the same data (its own state and what its teammates sent), so the robots agree:
 * - player 1 is the goalkeeper;
 * - among the other field players except the defender (DefenderRole), the one closest to the
 *   ball is the ball player; the current ball player's distance counts hysteresis less, and equal
 *   distances go to the lower number;
 * - every other active field player (the defender included) is a supporter, supporter0,
 *   supporter1, ... in ascending player number.
 * Penalised teammates are ignored, a penalised robot has no role. A robot's distance to the ball
 * is taken from its own ball estimate if it saw the ball recently, else from the team ball, else it
 * is unknownBallDistance.
 */

#pragma once

#include "Representations/BehaviorControl/DefenderRole.h"
#include "Representations/BehaviorControl/TeamBehaviorStatus.h"
#include "Representations/Communication/RobotInfo.h"
#include "Representations/Communication/TeamData.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Modeling/BallModel.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Modeling/TeamBallModel.h"
#include "Tools/Module/Module.h"
#include <vector>

MODULE(BaselineTeamBehaviorControl,
{,
  REQUIRES(BallModel),
  REQUIRES(DefenderRole),
  REQUIRES(FrameInfo),
  REQUIRES(RobotInfo),
  REQUIRES(RobotPose),
  REQUIRES(TeamBallModel),
  REQUIRES(TeamData),
  PROVIDES(TeamBehaviorStatus),
  LOADS_PARAMETERS(
  {,
    (float) hysteresis, /**< The current ball player's distance to the ball counts this much less (mm). */
    (int) ballSeenTimeout, /**< A robot's own ball estimate is used if it saw the ball this recently (ms). */
    (float) unknownBallDistance, /**< The distance of a robot that knows no ball (mm). */
  }),
});

class BaselineTeamBehaviorControl : public BaselineTeamBehaviorControlBase
{
  /** A field player that may play the ball or support. */
  struct Candidate
  {
    int number; /**< Its player number. */
    float ballDistance; /**< Its distance to the ball (mm). */
    bool isBallPlayer; /**< Whether it is the ball player now. */
  };

  void update(TeamBehaviorStatus& teamBehaviorStatus) override;

  /** The distance from a robot to a ball it saw at timeWhenLastSeen at a field position, else to the team ball. */
  float ballDistance(const Vector2f& robotPosition, const Vector2f& ballOnField, unsigned timeWhenLastSeen) const;

  /** The number of the ball player among the candidates (-1 if there are none). */
  int chooseBallPlayer(const std::vector<Candidate>& candidates) const;

  // Scratch of update(), kept between frames so that a frame allocates nothing.
  std::vector<Candidate> candidates;
  std::vector<int> fieldPlayers;
};
