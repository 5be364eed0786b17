/**
 * @file Modules/BehaviorControl/OpponentDefenderObserver/OpponentDefenderObserver.h
 *
 * Watches the opponent team's defender and turns what it does into demonstrations for MCSDA's
 * imitation step. Heuristic (documented in Docs/MCSDA.md):
 * - Identification: among the opponents in the ObstacleModel (field positions through RobotPose)
 *   in their own half, the one closest to the opponent goal centre is its goalkeeper if it is
 *   within keeperDistance of it; the defender is the closest of the others that stands within
 *   maxLineDistance of the line from the ball to that goal (where a defender guards). With
 *   requireGoalkeeper, only while the goalkeeper is seen as well (an observer that far forward
 *   sees the defender too). The rule is applied
 *   in every frame; when its answer jumps by more than trackingDistance, another robot fits it
 *   now, and the current period does not count. Unseen for lostTimeout, the defender is lost.
 * - Recognition: over each decision period the tracked positions, in the odometry frame (so that
 *   the observer's own localisation jitter does not enter), are fitted by a straight line (least
 *   squares); its slope, turned into the field frame, is the velocity. Turned into the opponent's own frame (a half
 *   turn), a speed below standSpeed is stand, otherwise the dominant axis gives moveUp (towards
 *   the goal it attacks) / moveDown, moveLeft / moveRight.
 * - Mapping: the opponent's action is mapped to ours with actionMapping, its state (positions of
 *   itself and the ball, ball velocity, at the period's start) is expressed in its own frame when
 *   mirrorState is set: the paper's manual mapping, kept in the .cfg.
 * Only periods of the PLAYING state count; periods in which the defender was not tracked
 * throughout, or with fewer than minSamples observations, give no demonstration.
 *
 * @author mcsda
 */

#pragma once

#include "Representations/BehaviorControl/DefenderDemonstrations.h"
#include "Representations/BehaviorControl/FieldBall.h"
#include "Representations/Communication/GameInfo.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Modeling/BallModel.h"
#include "Representations/Modeling/ObstacleModel.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/MotionControl/OdometryData.h"
#include "Tools/Module/Module.h"
#include <vector>

MODULE(OpponentDefenderObserver,
{,
  REQUIRES(BallModel),
  REQUIRES(FieldBall),
  REQUIRES(FieldDimensions),
  REQUIRES(FrameInfo),
  REQUIRES(GameInfo),
  REQUIRES(ObstacleModel),
  REQUIRES(OdometryData),
  REQUIRES(RobotPose),
  PROVIDES(DefenderDemonstrations),
  LOADS_PARAMETERS(
  {,
    (int) decisionPeriod, /**< The length of a demonstration (ms), as the defender's decision period. */
    (float) standSpeed, /**< Slower than this (mm/s) is stand. */
    (float) keeperDistance, /**< An opponent this close to its goal centre is its goalkeeper (mm). */
    (bool) requireGoalkeeper, /**< Identify only while the goalkeeper is seen too (then the defender is in range as well). */
    (float) maxLineDistance, /**< The defender stands at most this far from the line between the ball and its goal (mm). */
    (float) trackingDistance, /**< A larger jump of the identified defender between frames is another robot (mm). */
    (int) lostTimeout, /**< After this long without seeing it, the defender is identified again (ms). */
    (int) minSamples, /**< Observations needed in a period. */
    (int) ballSeenTimeout, /**< The own ball is used if seen this recently, else the team ball (ms). */
    (bool) mirrorState, /**< Express the opponent's state in its own frame. */
    (std::vector<DefenderAction::Action>) actionMapping, /**< For each action of the opponent (in its frame, by enum order), ours. */
  }),
});

class OpponentDefenderObserver : public OpponentDefenderObserverBase
{
public:
  /**
   * The action for a velocity in the acting robot's own frame.
   * @param standSpeed Below this speed: stand.
   */
  static DefenderAction::Action classify(const Vector2f& velocity, float standSpeed);

  /** The distance of a point from the segment a-b. */
  static float distanceToSegment(const Vector2f& point, const Vector2f& a, const Vector2f& b);

  /** The least-squares slope of positions over times (ms): a velocity in mm/s. */
  static Vector2f fitVelocity(const std::vector<unsigned>& times, const std::vector<Vector2f>& positions);

private:
  void update(DefenderDemonstrations& demonstrations) override;

  /** The opponent defender's field position now, if it is seen (tracked or newly identified). */
  bool findDefender(Vector2f& position, Vector2f& inOdometry);

  void startPeriod();

  bool tracking = false;
  Vector2f lastPosition = Vector2f::Zero();
  unsigned timeWhenLastSeen = 0;
  unsigned periodStart = 0;
  bool periodValid = false;
  DefenderFeatures startFeatures; /**< Our-frame state at the period's start. */
  std::vector<unsigned> times;
  std::vector<Vector2f> positions;
  float distanceSum = 0.f; /**< Of the observations in the period. */
};
