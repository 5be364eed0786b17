/**
 * @file Skills.h
 *
 * This file declares the skill interfaces that cards and other skills can call, with the
 * parameter lists of B-Human's 2021 code release. The implementations live in
 * Modules/BehaviorControl/BehaviorControl/Skills/; not every interface has one, and calling one
 * without an implementation fails when the behaviour is built.
 *
 * @author mcsda
 */

#pragma once

#include "Modules/BehaviorControl/BehaviorControl/Skills/Head/HeadOrientation.h"
#include "Representations/BehaviorControl/BehaviorStatus.h"
#include "Representations/Configuration/CalibrationRequest.h"
#include "Representations/Configuration/KickInfo.h"
#include "Representations/MotionControl/ArmKeyFrameRequest.h"
#include "Representations/MotionControl/HeadMotionRequest.h"
#include "Representations/MotionControl/KeyframeMotionRequest.h"
#include "Representations/MotionControl/MotionRequest.h"
#include "Tools/BehaviorControl/Framework/Skill/Skill.h"
#include "Tools/BehaviorControl/Interception.h"
#include "Tools/Math/Angle.h"
#include "Tools/Math/Eigen.h"
#include "Tools/Math/Pose2f.h"
#include "Tools/Range.h"
#include "Tools/RobotParts/Arms.h"
#include <limits>
#include <string>

namespace Skills
{
  /** Switches off the stiffness of all joints. */
  SKILL_INTERFACE(PlayDead);

  /**
   * Stands still.
   * @param high Stand with stretched knees
   */
  SKILL_INTERFACE(Stand, (bool)(false) high);

  /**
   * Walks at a given speed.
   * @param speed Rotation in rad/s, translation in mm/s
   */
  SKILL_INTERFACE(WalkAtAbsoluteSpeed, (const Pose2f&) speed);

  /**
   * Walks at a speed given as fractions of the maximum speed.
   * @param speed Each component in [0, 1] of the respective maximum
   */
  SKILL_INTERFACE(WalkAtRelativeSpeed, (const Pose2f&) speed);

  /**
   * Walks to a pose relative to the robot.
   * @param target The pose in robot coordinates
   * @param speed Fractions of the maximum speed in [0, 1]
   * @param obstacleAvoidance What the walk has to avoid on the way
   * @param keepTargetRotation Turn towards the target rotation all the way instead of letting the walk plan it
   */
  SKILL_INTERFACE(WalkToPose, (const Pose2f&) target, (const Pose2f&) speed, (const MotionRequest::ObstacleAvoidance&) obstacleAvoidance, (bool) keepTargetRotation);

  /**
   * Lets the motion walk to the ball and kick it.
   * @param targetDirection Direction (robot coordinates) in which the ball should roll
   * @param kickType The kick to execute
   * @param alignPrecisely Align more exactly than by default
   * @param kickPower Strength of the kick in [0, 1]
   * @param speed Fractions of the maximum walking speed in [0, 1]
   * @param obstacleAvoidance What the walk has to avoid on the way
   * @param preStepAllowed Whether the in-walk kick may use a pre-step
   * @param turnKickAllowed Whether a forward kick may be executed without facing the kick direction
   * @param directionPrecision The tolerated deviation of the ball direction (both 0: the motion decides)
   */
  SKILL_INTERFACE(WalkToBallAndKick, (Angle) targetDirection, (KickInfo::KickType) kickType, (bool) alignPrecisely, (float) kickPower, (const Pose2f&) speed, (const MotionRequest::ObstacleAvoidance&) obstacleAvoidance, (bool)(true) preStepAllowed, (bool)(true) turnKickAllowed, (const Rangea&)(Rangea(0_deg, 0_deg)) directionPrecision);

  /**
   * Lets the motion dribble the ball.
   * @param targetDirection Direction (robot coordinates) in which the ball should roll
   * @param speed Fractions of the maximum walking speed in [0, 1]
   * @param obstacleAvoidance What the walk has to avoid on the way
   * @param alignPrecisely Align more exactly than by default
   * @param kickPower Strength of the dribble kicks in [0, 1]
   * @param preStepAllowed Whether the in-walk kick may use a pre-step
   * @param turnKickAllowed Whether a forward kick may be executed without facing the kick direction
   * @param directionPrecision The tolerated deviation of the ball direction (both 0: the motion decides)
   */
  SKILL_INTERFACE(Dribble, (Angle) targetDirection, (const Pose2f&) speed, (const MotionRequest::ObstacleAvoidance&) obstacleAvoidance, (bool)(false) alignPrecisely, (float)(1.f) kickPower, (bool)(true) preStepAllowed, (bool)(true) turnKickAllowed, (const Rangea&)(Rangea(0_deg, 0_deg)) directionPrecision);

  /** Gets up after a fall. */
  SKILL_INTERFACE(GetUpEngine);

  /**
   * Executes a keyframe motion.
   * @param id Which motion
   * @param mirror Execute it mirrored (left and right swapped)
   */
  SKILL_INTERFACE(KeyframeMotion, (KeyframeMotionRequest::KeyframeMotionID) id, (bool)(false) mirror);

  /**
   * Executes an arm keyframe motion with both arms.
   * @param motion Which motion
   * @param fast Skip the interpolation between the keyframes
   */
  SKILL_INTERFACE(KeyFrameArms, (ArmKeyFrameRequest::ArmKeyFrameId) motion, (bool)(false) fast);

  /**
   * Executes an arm keyframe motion with one arm.
   * @param motion Which motion
   * @param arm Which arm
   * @param fast Skip the interpolation between the keyframes
   */
  SKILL_INTERFACE(KeyFrameSingleArm, (ArmKeyFrameRequest::ArmKeyFrameId) motion, (Arms::Arm) arm, (bool)(false) fast);

  /**
   * Points at a point with the arm on its side.
   * @param localPoint The point in robot coordinates
   */
  SKILL_INTERFACE(PointAt, (const Vector3f&) localPoint);

  /**
   * Points at a point with a given arm.
   * @param localPoint The point in robot coordinates
   * @param arm The arm to point with
   */
  SKILL_INTERFACE(PointAtWithArm, (const Vector3f&) localPoint, (Arms::Arm) arm);

  /** Takes an arm back when it is touched. */
  SKILL_INTERFACE(ArmContact);

  /**
   * Takes one arm back when it is touched.
   * @param arm The arm
   */
  SKILL_INTERFACE(ArmContactSingleArm, (Arms::Arm) arm);

  /** Takes the arms back when walking close past obstacles. */
  SKILL_INTERFACE(ArmObstacleAvoidance);

  /**
   * Takes one arm back when walking close past obstacles.
   * @param arm The arm
   */
  SKILL_INTERFACE(ArmObstacleAvoidanceSingleArm, (Arms::Arm) arm);

  /**
   * Looks around at the places of interest.
   * @param withBall The ball has to stay in view
   * @param ignoreBall Do not look at the ball at all
   * @param onlyOwnBall Consider the own ball estimate only, not the team's
   * @param fixTilt Keep the tilt fixed
   */
  SKILL_INTERFACE(LookActive, (bool)(false) withBall, (bool)(false) ignoreBall, (bool)(false) onlyOwnBall, (bool)(false) fixTilt);

  /**
   * Turns the head to given joint angles.
   * @param pan The pan angle
   * @param tilt The tilt angle
   * @param speed The maximum head speed (rad/s)
   * @param camera The camera the angles refer to
   * @param calibrationMode Send the angles unclipped and uninterpolated (calibrationMode instead of panTiltMode)
   */
  SKILL_INTERFACE(LookAtAngles, (Angle) pan, (Angle) tilt, (float)(180_deg) speed, (HeadMotionRequest::CameraControlMode)(HeadMotionRequest::autoCamera) camera, (bool)(false) calibrationMode);

  /**
   * Keeps the ball in the middle of a camera image.
   * @param mirrored Look at the ball mirrored about the field centre
   * @param forceOwnEstimate Use the own ball estimate only, not the team ball
   */
  SKILL_INTERFACE(LookAtBall, (bool)(false) mirrored, (bool)(false) forceOwnEstimate);

  /**
   * Keeps the team ball in the middle of a camera image.
   * @param mirrored Look at the ball mirrored about the field centre
   */
  SKILL_INTERFACE(LookAtGlobalBall, (bool)(false) mirrored);

  /**
   * Looks at a point relative to the robot.
   * @param target The point in robot coordinates
   * @param camera The camera that should see it
   * @param speed The maximum head speed (rad/s)
   */
  SKILL_INTERFACE(LookAtPoint, (const Vector3f&) target, (HeadMotionRequest::CameraControlMode)(HeadMotionRequest::autoCamera) camera, (Angle)(180_deg) speed);

  /** Looks straight ahead. */
  SKILL_INTERFACE(LookForward);

  /**
   * Turns the head from one side to the other and back.
   * @param startLeft Begin with the left side
   * @param maxPan The pan angle of both turning points
   * @param tilt The tilt angle throughout
   * @param speed The maximum head speed (rad/s)
   */
  SKILL_INTERFACE(LookLeftAndRight, (bool)(true) startLeft, (Angle)(50_deg) maxPan, (Angle)(23_deg) tilt, (Angle)(100_deg) speed);

  /**
   * Moves the head over a grid of orientations around an original one.
   * @param original The orientation in the centre of the grid
   * @param maximum The largest deviation from it in either direction
   * @param panStep The pan distance between grid points
   * @param tiltStep The tilt distance between grid points
   * @param waitInPosition How long to stay at each grid point (ms)
   * @param speed The maximum head speed (rad/s)
   */
  SKILL_INTERFACE(PanAndTiltGrid, (const HeadOrientation&) original, (const HeadOrientation&) maximum, (const Angle&) panStep, (const Angle&) tiltStep, (int) waitInPosition, (Angle)(100_deg) speed);

  /**
   * Sets the pass target in the BehaviorStatus.
   * @param passTarget The player number to pass to (-1: none)
   * @param ballTarget Where the ball should end up (robot coordinates)
   */
  SKILL_INTERFACE(PassTarget, (int) passTarget, (const Vector2f&)(Vector2f::Zero()) ballTarget);

  /**
   * Sets the activity in the BehaviorStatus.
   * @param activity The activity
   */
  SKILL_INTERFACE(Activity, (BehaviorStatus::Activity) activity);

  /**
   * Adds an annotation to the log when it differs from the previous one.
   * @param annotation The text
   */
  SKILL_INTERFACE(Annotation, (const std::string&) annotation);

  /**
   * Plays a sound file when it differs from the previous one.
   * @param name The file name
   */
  SKILL_INTERFACE(PlaySound, (const std::string&) name);

  /**
   * Says a text when it differs from the previous one.
   * @param text The text
   * @param speed The speech rate (1: normal)
   */
  SKILL_INTERFACE(Say, (const std::string&) text, (float)(1.f) speed);

  /** Counts down the last seconds of a half. */
  SKILL_INTERFACE(CountDownHalfTime);

  /** Says what the team agreed to say. */
  SKILL_INTERFACE(TeamSpeaker);

  /**
   * Passes something to say on to the team.
   * @param index The index of the phrase (-1: nothing)
   * @param timestamp When to say it
   */
  SKILL_INTERFACE(TeamPropagator, (const char&)(-1) index, (const unsigned int&)(0) timestamp);

  /**
   * Counts down the time until the ball is free after the opponent's kick-off.
   * @param stateTime The time since the playing state started (ms)
   */
  SKILL_INTERFACE(TeamCountdown, (const int&)(0) stateTime);

  /**
   * Moves the head while walking to the ball.
   * @param distanceToTarget The distance to the kick pose
   * @param lookAtKickTarget Whether the kick target may be looked at
   * @param kickTargetRelative The kick target (robot coordinates), if it may be looked at
   */
  SKILL_INTERFACE(GoToBallHeadControl, (float) distanceToTarget, (bool)(false) lookAtKickTarget, (Vector2f)(Vector2f::Zero()) kickTargetRelative);

  /** Replays recorded walk phases. */
  SKILL_INTERFACE(ReplayWalk);

  /**
   * Walks to a target pose, planning a path around obstacles when it is far.
   * @param target The pose in robot coordinates
   * @param speed Fraction of the maximum speed in [0, 1]
   * @param rough Ignore obstacles that keep the robot from reaching the target
   * @param disableObstacleAvoidance Do not avoid robots and other dynamic obstacles
   * @param disableAligning Do not turn towards the target while walking
   * @param disableStanding Keep walking on the spot at the target instead of standing
   */
  SKILL_INTERFACE(WalkToPoint, (const Pose2f&) target, (float)(1.f) speed,
                  (bool)(false) rough, (bool)(false) disableObstacleAvoidance, (bool)(false) disableAligning,
                  (bool)(false) disableStanding);

  /**
   * Walks to a field position, deflected by a potential field.
   * @param target The position in field coordinates
   * @param playerNumber The teammate to support (-1: none)
   * @param straight Walk straight (ballFactor, useRotation and rotation are ignored)
   * @param ballFactor How much to turn towards the ball on the way, in [0, 1]
   * @param useRotation Turn to rotation near the target instead of to the ball
   * @param rotation The rotation (robot coordinates) used with useRotation
   */
  SKILL_INTERFACE(WalkPotentialField, (const Vector2f&) target, (int) playerNumber, (bool)(false) straight, (float)(0.5f) ballFactor, (bool)(false) useRotation, (float)(0.f) rotation);

  /**
   * Walks to the kick-off pose in the ready state.
   * @param target The pose in field coordinates
   */
  SKILL_INTERFACE(WalkToKickoffPose, (const Pose2f&) target);

  /**
   * Turns on the spot.
   * @param angle The angle relative to the rotation when the skill started
   * @param margin Done when the remaining angle is smaller
   */
  SKILL_INTERFACE(TurnAngle, (Angle) angle, (Angle)(5_deg) margin);

  /**
   * Turns on the spot to face a point.
   * @param target The point in robot coordinates
   * @param margin Done when the remaining angle is smaller
   */
  SKILL_INTERFACE(TurnToPoint, (const Vector2f&) target, (Angle)(5_deg) margin);

  /**
   * Goes to the ball and dribbles it.
   * @param targetDirection Direction (robot coordinates) in which the ball should roll
   * @param alignPrecisely Align more exactly than by default
   * @param kickPower Strength of the dribble kicks in [0, 1]
   * @param preStepAllowed Whether the in-walk kick may use a pre-step
   * @param turnKickAllowed Whether a forward kick may be executed without facing the kick direction
   * @param directionPrecision The tolerated deviation of the ball direction (both 0: the motion decides)
   */
  SKILL_INTERFACE(GoToBallAndDribble, (Angle) targetDirection, (bool)(false) alignPrecisely, (float)(1.f) kickPower, (bool)(true) preStepAllowed, (bool)(true) turnKickAllowed, (const Rangea&)(Rangea(0_deg, 0_deg)) directionPrecision);

  /**
   * Goes to the ball and kicks it.
   * @param targetDirection Direction (robot coordinates) in which the ball should roll
   * @param kickType The kick to execute
   * @param alignPrecisely Align more exactly than by default
   * @param length How far the ball should roll (mm; only some kicks can be dosed)
   * @param preStepAllowed Whether the in-walk kick may use a pre-step
   * @param turnKickAllowed Whether a forward kick may be executed without facing the kick direction
   * @param speed Fractions of the maximum walking speed in [0, 1]
   * @param directionPrecision The tolerated deviation of the ball direction (both 0: the motion decides)
   */
  SKILL_INTERFACE(GoToBallAndKick, (Angle) targetDirection, (KickInfo::KickType) kickType, (bool)(true) alignPrecisely, (float)(std::numeric_limits<float>::max()) length, (bool)(true) preStepAllowed, (bool)(true) turnKickAllowed, (const Pose2f&)(Pose2f(1.f, 1.f, 1.f)) speed, (const Rangea&)(Rangea(0_deg, 0_deg)) directionPrecision);

  /**
   * Walks carefully to a kick pose and kicks from there (penalty striker).
   * @param kickPose The pose to kick from (robot coordinates)
   * @param kickType The kick to execute
   * @param walkSpeed Fraction of the maximum speed in [0, 1]
   */
  SKILL_INTERFACE(PenaltyStrikerGoToBallAndKick, (const Pose2f&) kickPose, (KickInfo::KickType) kickType, (float) walkSpeed);

  /**
   * Stops a rolling ball before it passes the robot's y axis.
   * @param interceptionMethods The allowed methods, a bit set of Interception::Method
   * @param allowGetUp Get up afterwards
   * @param allowDive Really dive (otherwise only say what would be done)
   */
  SKILL_INTERFACE(InterceptBall, (unsigned) interceptionMethods, (bool)(true) allowGetUp, (bool)(true) allowDive);

  /**
   * Finishes an interception that ended on the ground.
   * @param allowGetUp Get up (otherwise the skill never ends)
   */
  SKILL_INTERFACE(AfterInterceptBall, (bool)(true) allowGetUp);

  /**
   * Stores where the robot walks to and how fast in the BehaviorStatus.
   * @param target The walk target (robot coordinates)
   * @param speed Fraction of the maximum speed in [0, 1]
   */
  SKILL_INTERFACE(RecordTargetAndSpeed, (const Vector2f) target, (float)(1.f) speed);

  /**
   * Calibrates the robot.
   * @param request What to calibrate
   */
  SKILL_INTERFACE(CalibrateRobot, (const CalibrationRequest&) request);

  /** Requests a reload of the joint calibration. */
  SKILL_INTERFACE(ReloadJointCalibration);
}
