/**
 * @file TeamData.h
 *
 * This file declares a representation of what the robot knows about its teammates from their
 * team messages.
 */

#pragma once

#include "Representations/BehaviorControl/BehaviorStatus.h"
#include "Representations/BehaviorControl/TeamBehaviorStatus.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Modeling/BallModel.h"
#include "Representations/Modeling/ObstacleModel.h"
#include "Representations/Modeling/RobotPose.h"
#include "Tools/Math/Eigen.h"
#include "Tools/Streams/AutoStreamable.h"
#include "Tools/Streams/Enum.h"
#include <vector>

/**
 * @struct Teammate
 * The last known state of one teammate.
 */
STREAMABLE(Teammate,
{
  ENUM(Status,
  {,
    PENALIZED, /**< Messages arrive, but the robot is penalized. */
    FALLEN, /**< The robot plays, but it has fallen or has no ground contact. */
    PLAYING, /**< The robot plays upright with ground contact. */
  });

  /**
   * Where the teammate probably is now: its communicated position moved towards its walk target
   * by half its speed times the time since its last message, but not beyond the target.
   * @param time The current time (in ms).
   * @return The estimated position (field coordinates, in mm).
   */
  Vector2f getEstimatedPosition(unsigned time) const,

  (int)(-1) number, /**< The player number. */
  (bool)(false) isGoalkeeper, /**< Whether the teammate is the goalkeeper. */
  (bool)(true) isPenalized, /**< Whether the teammate is penalized. */
  (bool)(true) isUpright, /**< Whether the teammate is upright. */
  (bool)(true) hasGroundContact, /**< Whether the teammate has ground contact. */
  (unsigned)(0) timeWhenLastUpright, /**< When the teammate was last upright (in ms). */
  (unsigned)(0) timeOfLastGroundContact, /**< When the teammate last had ground contact (in ms). */

  (unsigned)(0) timeWhenLastPacketSent, /**< When the teammate sent its last message (local time, in ms). */
  (unsigned)(0) timeWhenLastPacketReceived, /**< When its last message was received (in ms). */
  (Status)(PENALIZED) status, /**< The teammate's status. */
  (unsigned)(0) timeWhenStatusChanged, /**< When the status changed last (in ms). */
  (signed char)(0) sequenceNumber, /**< The sequence number of its last message. */
  (signed char)(0) returnSequenceNumber, /**< The last sequence number of ours that it received. */

  (RobotPose) theRobotPose, /**< Its pose (field coordinates). */
  (BallModel) theBallModel, /**< Its ball model (relative to it). */
  (FrameInfo) theFrameInfo, /**< Its frame time when it sent the message. */
  (ObstacleModel) theObstacleModel, /**< Its obstacles (relative to it). */
  (BehaviorStatus) theBehaviorStatus, /**< Its behavior status. */
  (TeamBehaviorStatus) theTeamBehaviorStatus, /**< Its team behavior status. */
});

/**
 * @struct TeamData
 * All teammates currently communicating with the robot.
 */
STREAMABLE(TeamData,
{,
  (std::vector<Teammate>) teammates, /**< The teammates (unordered, without the robot itself). */
  (int)(0) numberOfActiveTeammates, /**< The number of teammates that are not penalized. */
  (unsigned)(0) receivedMessages, /**< The number of team messages received from others. */
});
