/**
 * @file Modules/BehaviorControl/OpponentDefenderObserver/OpponentDefenderObserver.h
 *
 * Watches the opponent team's defender and turns what it does into demonstrations for MCSDA's
 * imitation step. Heuristic (documented in Docs/MCSDA.md):
 * - Identification: the candidates are the robots in the opponent half of the ObstacleModel (field
 *   positions through RobotPose) told opponents, and, with resolveWithTeamData, those too far away
 *   to be told apart (someRobot) unless a teammate's message (TeamData) places it within
 *   teammateDistance. The candidate closest to the opponent goal centre is its goalkeeper if it
 *   is an opponent within keeperDistance (with requireGoalkeeper, nothing is identified without
 *   it); the next one must be keeperGap farther out, or the goalkeeper may have come out. The
 *   defender guards the line from the ball to its goal: of the other candidates within
 *   bandDistance of that line (the defender, supporters waiting between the ball and the goal,
 *   the striker at the ball), it is the one nearest to the goal, if it is a told opponent within
 *   maxLineDistance of the line and every other one in the band is goalGap farther from the goal.
 * - Tracking and evidence: every obstacle that is not a teammate is followed from frame to frame
 *   in the odometry frame (so that the observer's own localisation jitter does not enter) by
 *   nearest-neighbour association, also beyond the range in which robots are told apart; a track
 *   ends when another obstacle is about as close (ambiguous) or when it is unseen for lostTimeout.
 *   Each track accumulates evidence, the time the identification rule pointed at it less
 *   contraryEvidenceWeight times the time it pointed at another robot, which decays with
 *   evidenceTimeConstant; the defender is the track with at least minEvidence that has
 *   evidenceDominance times the evidence of every other track (a robot that the rule points at
 *   for a moment, while the defender walks to its new position, does not take over).
 * - Recognition: the demonstrations are cut into the own defender's decision periods
 *   (DefenderAction::decisionPeriod, DefenderActionProvider's parameter). The velocity of a period is the least-squares slope of the track's
 *   positions over a window that extends windowMargin before and after the period (a longer
 *   window averages the time-correlated obstacle error out; being centred on the period, it
 *   gives the period's mean velocity also while the defender accelerates). Turned into the
 *   opponent's own frame (a half turn), a speed below standSpeed is stand, otherwise the
 *   dominant axis gives moveUp (towards the goal it attacks) / moveDown, moveLeft / moveRight.
 * - Confidence: a period yields a demonstration only if the estimate is farther than a margin
 *   from every class border (standMargin inside the stand circle, moveMargin outside it and
 *   from the 45-degree borders), the same track is the defender's throughout the window with at
 *   least minSamples observations, the identification rule itself pointed at it in at least the
 *   share minIdentified of the observations, and the game was PLAYING throughout the period.
 * - Mapping: the opponent's action is mapped to ours with actionMapping, its state (positions of
 *   itself and the ball, ball velocity, at the period's start) is expressed in its own frame when
 *   mirrorState is set: the paper's manual mapping, kept in the .cfg.
 * - Parameters out of range: the constructor reports each through the error output and clips it
 *   into its range (distances, speeds, durations and margins >= 0, evidenceDominance >= 1,
 *   minSamples >= 2, minIdentified within [0, 1]); an actionMapping without one entry per action
 *   is reported and replaced by the identity mapping.
 *
 * @author mcsda
 */

#pragma once

#include "Representations/BehaviorControl/DefenderAction.h"
#include "Representations/BehaviorControl/DefenderDemonstrations.h"
#include "Representations/BehaviorControl/FieldBall.h"
#include "Representations/Communication/GameInfo.h"
#include "Representations/Communication/TeamData.h"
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
  REQUIRES(DefenderAction),
  REQUIRES(FieldBall),
  REQUIRES(FieldDimensions),
  REQUIRES(FrameInfo),
  REQUIRES(GameInfo),
  REQUIRES(ObstacleModel),
  REQUIRES(OdometryData),
  REQUIRES(RobotPose),
  REQUIRES(TeamData),
  PROVIDES(DefenderDemonstrations),
  LOADS_PARAMETERS(
  {,
    (float) standSpeed, /**< Slower than this (mm/s) is stand. */
    (float) keeperDistance, /**< An opponent this close to its goal centre is its goalkeeper (mm). */
    (bool) requireGoalkeeper, /**< Identify only while the goalkeeper is seen too (then the defender is in range as well). */
    (bool) resolveWithTeamData, /**< A robot too far away to be told apart is an opponent unless a teammate's message places it there. */
    (float) teammateDistance, /**< A robot this close to a teammate's communicated position is that teammate (mm). */
    (int) teammateTimeout, /**< Teammates' messages count this long (ms). */
    (float) keeperGap, /**< The next robot must be this much farther from the goal centre than the goalkeeper (mm). */
    (float) maxLineDistance, /**< The defender stands at most this far from the line between the ball and its goal (mm). */
    (float) bandDistance, /**< The robots this close to that line compete for being the defender (mm). */
    (float) goalGap, /**< The defender is this much nearer to the goal centre than every other robot in the band (mm). */
    (float) associationDistance, /**< The track follows the nearest non-teammate obstacle within this distance of its last position (mm). */
    (float) ambiguityDistance, /**< Another obstacle closer than the associated one plus this makes the association ambiguous (mm). */
    (float) evidenceTimeConstant, /**< The evidence of a track (the time the rule pointed at it) decays with this time constant (s). */
    (float) contraryEvidenceWeight, /**< A track loses this much evidence per second in which the rule points at another robot. */
    (float) minEvidence, /**< The defender's track needs this much evidence (s). */
    (float) evidenceDominance, /**< And this many times the evidence of every other track. */
    (int) lostTimeout, /**< After this long without an associated observation, the track ends (ms). */
    (int) windowMargin, /**< The fit window extends this long before and after the period (ms). */
    (int) minSamples, /**< Observations of the track needed in the fit window. */
    (int) maxGap, /**< The track may start or end at most this long inside the window, or miss this long inside it (ms). */
    (float) minIdentified, /**< The share of the window's observations in which the identification rule itself pointed at the track, needed. */
    (float) standMargin, /**< Stand only if the estimated speed is below standSpeed minus this (mm/s). */
    (float) moveMargin, /**< A move only if the estimate is this far beyond standSpeed and from the 45-degree borders (mm/s). */
    (int) ballSeenTimeout, /**< The own ball is used if seen this recently, else the team ball (ms). */
    (bool) mirrorState, /**< Express the opponent's state in its own frame. */
    (std::vector<DefenderAction::Action>) actionMapping, /**< For each action of the opponent (in its frame, by enum order), ours. */
  }),
});

class OpponentDefenderObserver : public OpponentDefenderObserverBase
{
public:
  /** Parameters out of range are reported and clipped into it (see the file's comment). */
  OpponentDefenderObserver();

  /** The mapping if it has one entry per action, else the identity mapping (the module and the evaluation's ground truth use this). */
  static std::vector<DefenderAction::Action> usableActionMapping(const std::vector<DefenderAction::Action>& mapping);

  /**
   * The action for a velocity in the acting robot's own frame.
   * @param standSpeed Below this speed: stand.
   */
  static DefenderAction::Action classify(const Vector2f& velocity, float standSpeed);

  /**
   * How far a velocity is from the border of its class (mm/s): for stand, standSpeed minus the
   * speed; for a move, the smaller of the speed minus standSpeed and the distance from the
   * nearer 45-degree line.
   */
  static float classMargin(const Vector2f& velocity, float standSpeed);

  /** The distance of a point from the segment a-b. */
  static float distanceToSegment(const Vector2f& point, const Vector2f& a, const Vector2f& b);

  /** The least-squares slope of positions over times (ms): a velocity in mm/s. */
  static Vector2f fitVelocity(const std::vector<unsigned>& times, const std::vector<Vector2f>& positions);

  /** The least-squares line through positions over times (ms), evaluated at a time. */
  static Vector2f fitPosition(const std::vector<unsigned>& times, const std::vector<Vector2f>& positions, unsigned time);

private:
  /** One observation of the tracked robot. */
  struct Observation
  {
    unsigned time;
    Vector2f inOdometry; /**< Its position in the odometry frame (mm). */
    int track; /**< The number of the track it belongs to. */
    bool identified; /**< The identification rule pointed at it in this frame. */
  };

  /** A decision period waiting for the end of its fit window. */
  struct Period
  {
    unsigned start;
    unsigned end;
    bool playing; /**< PLAYING throughout. */
    DefenderFeatures features; /**< Our-frame state at the start (the robot's position is filled in from the fit). */
    float distance; /**< The mean distance of the observer to the track in the period (mm). */
  };

  void update(DefenderDemonstrations& demonstrations) override;

  /** The opponent defender by the identification rule, if the rule applies now (index into the obstacles; obstaclesOnField filled). */
  int identify() const;

  /** Follows the track to this frame's obstacles; returns whether it was observed. */
  bool track();

  /** Whether a teammate's message places it near this field position (teammatesNow holds where they are). */
  bool nearTeammate(const Vector2f& onField) const;

  /** The demonstration of a period whose fit window has ended, if it is certain enough. */
  bool recognise(const Period& period, DefenderDemonstration& demonstration) const;

  DefenderFeatures ballFeatures() const;

  void beginPeriod();

  /** A robot followed in the odometry frame. */
  struct Track
  {
    int number;
    Vector2f inOdometry;
    Vector2f onField;
    unsigned lastSeen;
    float evidence; /**< The decayed time the identification rule pointed at it (s). */
    int obstacle; /**< Its obstacle in this frame, -1 if none. */
  };
  std::vector<Track> tracks; /**< All robots in sight that are not teammates. */

  /** A robot that identify() considers. */
  struct Candidate
  {
    int index;
    Vector2f onField;
    float toGoal;
    bool known;
  };
  // Scratch of identify() and track(), kept between frames so that a frame allocates nothing.
  std::vector<Vector2f> obstaclesOnField; /**< Each obstacle of this frame in the field frame (through RobotPose), filled by track(). */
  std::vector<Vector2f> obstaclesInOdometry; /**< ... and in the odometry frame. */
  mutable std::vector<Candidate> identifyCandidates;
  mutable std::vector<Vector2f> teammatesNow; /**< Where the teammates that count are by their messages, filled by identify(). */
  std::vector<int> trackCandidates;
  std::vector<Vector2f> trackInOdometry;
  std::vector<char> trackTaken;
  std::vector<Track> keptTracks;
  unsigned lastTrackUpdate = 0;
  bool tracking = false; /**< A track is the defender's by its evidence. */
  int trackNumber = 0; /**< The number of the newest track. */
  Vector2f lastInOdometry = Vector2f::Zero();
  Vector2f lastOnField = Vector2f::Zero();
  std::vector<Observation> observations; /**< The last few seconds. */
  std::vector<Period> pending;
  unsigned periodStart = 0;
  bool started = false;
  bool periodPlaying = false;
  DefenderFeatures startFeatures;
  float distanceSum = 0.f; /**< Of the observations in the current period. */
  int distanceCount = 0;
};
