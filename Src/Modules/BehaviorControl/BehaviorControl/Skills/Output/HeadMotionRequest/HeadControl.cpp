/**
 * @file HeadControl.cpp
 *
 * This file implements the skills that move the head (all Look* skills). LookForward, LookAtAngles,
 * LookAtPoint, LookAtBall and LookAtGlobalBall write the same requests as B-Human's. Two are
 * simpler here: LookActive has no library that chooses interesting points to look at; it looks at
 * the ball when the ball is known and otherwise sweeps the head from side to side. There is no
 * measured head joint angle either, so LookLeftAndRight (and the sweep) turn at the side when the
 * head must have reached it at the requested speed.
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/FieldBall.h"
#include "Representations/BehaviorControl/Skills.h"
#include "Representations/Configuration/BallSpecification.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Modeling/BallModel.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Modeling/TeamBallModel.h"
#include "Representations/MotionControl/HeadMotionRequest.h"
#include <algorithm>
#include <cmath>

SKILL_IMPLEMENTATION(HeadControl,
{,
  IMPLEMENTS(LookActive),
  IMPLEMENTS(LookAtAngles),
  IMPLEMENTS(LookAtBall),
  IMPLEMENTS(LookAtGlobalBall),
  IMPLEMENTS(LookAtPoint),
  IMPLEMENTS(LookForward),
  IMPLEMENTS(LookLeftAndRight),
  REQUIRES(BallModel),
  REQUIRES(BallSpecification),
  REQUIRES(FieldBall),
  REQUIRES(FrameInfo),
  REQUIRES(RobotPose),
  REQUIRES(TeamBallModel),
  MODIFIES(HeadMotionRequest),
  DEFINES_PARAMETERS(
  {,
    (int)(2000) ownBallTimeout, /**< LookAtBall uses the team ball (or looks around) if the own ball has not been seen for this time (ms). */
    (int)(500) ownBallDisappearedTimeout, /**< LookAtBall uses the team ball (or looks around) if the own ball has been missing for this time (ms). */
    (Angle)(60_deg) lookActiveMaxPan, /**< The pan angle at which LookActive's sweep turns. */
    (Angle)(23_deg) lookActiveTilt, /**< The tilt angle of LookActive's sweep. */
    (Angle)(100_deg) lookActiveSpeed, /**< The head speed of LookActive's sweep. */
    (Angle)(120_deg) maxBallPan, /**< LookActive only looks at a ball within this angle to either side. */
  }),
});

class HeadControl : public HeadControlBase
{
  void execute(const LookActive& p) override
  {
    Vector2f ballRelative;
    if(!p.ignoreBall && getBall(p.onlyOwnBall, ballRelative) && std::abs(ballRelative.angle()) < maxBallPan)
    {
      setTargetOnGroundRequest(HeadMotionRequest::autoCamera, Vector3f(ballRelative.x(), ballRelative.y(), theBallSpecification.radius), 180_deg);
      lookActiveSweep.pan = clip<float>(ballRelative.angle(), -lookActiveMaxPan, lookActiveMaxPan);
      lookActiveSweep.lastTime = theFrameInfo.time;
    }
    else
      setPanTiltRequest(HeadMotionRequest::autoCamera, lookActiveSweep.update(lookActiveMaxPan, lookActiveSpeed, theFrameInfo.time), lookActiveTilt, lookActiveSpeed);
  }

  void execute(const LookAtAngles& p) override
  {
    setPanTiltRequest(p.camera, p.pan, p.tilt, p.speed, false, p.calibrationMode);
  }

  void execute(const LookAtBall& p) override
  {
    const bool useOwnEstimate = p.forceOwnEstimate || (theFieldBall.ballWasSeen(ownBallTimeout) && theFieldBall.timeSinceBallDisappeared <= ownBallDisappearedTimeout);
    if(useOwnEstimate)
    {
      const Vector2f ballRelative = p.mirrored ? Vector2f(theRobotPose.inversePose * (theRobotPose * theBallModel.estimate.position).rotated(pi)) : theBallModel.estimate.position;
      setTargetOnGroundRequest(HeadMotionRequest::autoCamera, Vector3f(ballRelative.x(), ballRelative.y(), theBallSpecification.radius), 180_deg);
    }
    else
      lookAtTeamBall(p.mirrored);
  }

  void execute(const LookAtGlobalBall& p) override
  {
    lookAtTeamBall(p.mirrored);
  }

  void execute(const LookAtPoint& p) override
  {
    setTargetOnGroundRequest(p.camera, p.target, p.speed);
  }

  void execute(const LookForward&) override
  {
    setPanTiltRequest(HeadMotionRequest::autoCamera, 0.f, 0.38f, 150_deg);
  }

  void execute(const LookLeftAndRight& p) override
  {
    setPanTiltRequest(HeadMotionRequest::autoCamera, lookLeftAndRight.update(p.maxPan, p.speed, theFrameInfo.time), p.tilt, p.speed);
  }

  void reset(const LookActive&) override
  {
    lookActiveSweep.start(true, theFrameInfo.time);
  }

  void reset(const LookAtAngles&) override {}
  void reset(const LookAtBall&) override {}
  void reset(const LookAtGlobalBall&) override {}
  void reset(const LookAtPoint&) override {}
  void reset(const LookForward&) override {}

  void reset(const LookLeftAndRight& p) override
  {
    lookLeftAndRight.start(p.startLeft, theFrameInfo.time);
  }

  /** Looks at the team ball, or looks around if there is none. */
  void lookAtTeamBall(bool mirrored)
  {
    if(theTeamBallModel.isValid)
    {
      const Vector2f ballRelative = theRobotPose.inversePose * (mirrored ? Vector2f(theTeamBallModel.position.rotated(pi)) : theTeamBallModel.position);
      setTargetOnGroundRequest(HeadMotionRequest::autoCamera, Vector3f(ballRelative.x(), ballRelative.y(), theBallSpecification.radius), 180_deg);
    }
    else
      setPanTiltRequest(HeadMotionRequest::autoCamera, lookActiveSweep.update(lookActiveMaxPan, lookActiveSpeed, theFrameInfo.time), lookActiveTilt, lookActiveSpeed);
  }

  /**
   * The ball position to look at for LookActive.
   * @param onlyOwnBall Ignore the team ball.
   * @param ballRelative Receives the position relative to the robot.
   * @return Whether a ball is known.
   */
  bool getBall(bool onlyOwnBall, Vector2f& ballRelative) const
  {
    if(theFieldBall.ballWasSeen(ownBallTimeout) && theFieldBall.timeSinceBallDisappeared <= ownBallDisappearedTimeout)
    {
      ballRelative = theBallModel.estimate.position;
      return true;
    }
    if(!onlyOwnBall && theTeamBallModel.isValid)
    {
      ballRelative = theRobotPose.inversePose * theTeamBallModel.position;
      return true;
    }
    return false;
  }

  void setPanTiltRequest(HeadMotionRequest::CameraControlMode camera, Angle pan, Angle tilt, Angle speed, bool stopAndGoMode = false, bool calibrationMode = false)
  {
    theHeadMotionRequest.mode = calibrationMode ? HeadMotionRequest::calibrationMode : HeadMotionRequest::panTiltMode;
    theHeadMotionRequest.cameraControlMode = camera;
    theHeadMotionRequest.pan = pan;
    theHeadMotionRequest.tilt = tilt;
    theHeadMotionRequest.speed = speed;
    theHeadMotionRequest.stopAndGoMode = stopAndGoMode;
  }

  void setTargetOnGroundRequest(HeadMotionRequest::CameraControlMode camera, const Vector3f& target, Angle speed)
  {
    theHeadMotionRequest.mode = HeadMotionRequest::targetOnGroundMode;
    theHeadMotionRequest.cameraControlMode = camera;
    theHeadMotionRequest.target = target;
    theHeadMotionRequest.speed = speed;
    theHeadMotionRequest.stopAndGoMode = false;
  }

  /** A head that turns from side to side; where it is is estimated from the speed. */
  struct Sweep
  {
    float sign = 1.f; /**< The side the head turns to: 1 left, -1 right. */
    Angle pan = 0.f; /**< The estimated pan angle. */
    unsigned lastTime = 0; /**< When the estimate was updated last. */

    void start(bool left, unsigned time)
    {
      sign = left ? 1.f : -1.f;
      lastTime = time;
    }

    /** Advances the estimate to the given time and returns the pan angle to request. */
    Angle update(Angle maxPan, Angle speed, unsigned time)
    {
      const float step = speed * static_cast<float>(time - lastTime) / 1000.f;
      lastTime = time;
      const float target = sign * maxPan;
      pan = pan < target ? std::min(target, pan + step) : std::max(target, pan - step);
      if(std::abs(pan - target) < 5_deg)
        sign = -sign;
      return sign * maxPan;
    }
  };

  Sweep lookLeftAndRight; /**< The state of LookLeftAndRight. */
  Sweep lookActiveSweep; /**< The state of LookActive's sweep. */
};

MAKE_SKILL_IMPLEMENTATION(HeadControl);
