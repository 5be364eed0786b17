/**
 * @file InterceptBall.cpp
 *
 * This file implements the skills that stop a ball rolling towards the robot's y axis and that
 * finish such an interception after a dive. The method is chosen from the allowed ones by where
 * the ball will cross the y axis, as in B-Human: standing if it comes within 60 mm, a genuflect
 * from sitting within 150 mm, a genuflect within 230 mm, a keeper jump to that side within 500 mm,
 * and walking sideways onto the ball's line otherwise; a method is also used beyond its range if
 * no wider one is allowed. Dives are keyframe motions (only announced if diving is not allowed);
 * the robot gets up 2 s after a dive once the ball is no longer coming and then stands, which is
 * when the skill is done. Simpler than B-Human's: the annotations are not written.
 *
 * @author mcsda
 */

#include "Platform/BHAssert.h"
#include "Representations/BehaviorControl/FieldBall.h"
#include "Representations/BehaviorControl/Skills.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/MotionControl/MotionRequest.h"
#include "Tools/Math/BHMath.h"

SKILL_IMPLEMENTATION(InterceptBallImpl,
{,
  IMPLEMENTS(InterceptBall),
  IMPLEMENTS(AfterInterceptBall),
  CALLS(GetUpEngine),
  CALLS(KeyframeMotion),
  CALLS(LookAtBall),
  CALLS(LookForward),
  CALLS(Say),
  CALLS(Stand),
  CALLS(WalkToPoint),
  REQUIRES(FieldBall),
  REQUIRES(FrameInfo),
  USES(MotionRequest),
  DEFINES_PARAMETERS(
  {,
    (float)(60.f) standRadius, /**< Standing covers balls crossing this close to the robot (mm). */
    (float)(150.f) genuflectRadius, /**< The genuflect from sitting covers this range (mm). */
    (float)(230.f) genuflectStandRadius, /**< The genuflects from standing cover this range (mm). */
    (float)(500.f) jumpRadius, /**< The keeper jump covers this range (mm). */
  }),
});

class InterceptBallImpl : public InterceptBallImplBase
{
  /** The states of the skill. */
  enum State
  {
    stand, /**< Standing in the ball's way. */
    walk, /**< Walking sideways into the ball's way. */
    dive, /**< Executing a diving keyframe motion (diveMotion). */
    announce, /**< Saying what would be done instead of diving. */
    getUp, /**< Getting up after a dive. */
    done, /**< Standing after the interception. */
  };

  void execute(const InterceptBall& p) override
  {
    switch(state)
    {
      case stand:
      case walk:
        if(!ballIsComing())
          setState(done);
        else if(state == walk || !between<float>(crossingY(), -standRadius - 40.f, standRadius + 40.f) || !(p.interceptionMethods & bit(Interception::stand)))
          choose(p.interceptionMethods, p.allowDive);
        break;
      case dive:
        if(p.allowGetUp && stateTime() > 2000 && (diveMotion == KeyframeMotionRequest::keeperJumpLeft || !ballStillComing()))
          setState(getUp);
        break;
      case announce:
        setState(done);
        break;
      case getUp:
        if(theGetUpEngineSkill.isDone())
          setState(done);
        break;
      case done:
        break;
    }
    act();
  }

  void reset(const InterceptBall& p) override
  {
    choose(p.interceptionMethods, p.allowDive);
  }

  bool isDone(const InterceptBall&) const override
  {
    return state == done;
  }

  void execute(const AfterInterceptBall& p) override
  {
    if(state == dive && p.allowGetUp && stateTime() > 2000 && (diveMotion == KeyframeMotionRequest::keeperJumpLeft || !ballStillComing()))
      setState(getUp);
    else if(state == getUp && theGetUpEngineSkill.isDone())
      setState(done);
    if(state == done)
    {
      // After a dive, the robot stays in the get-up motion until it is upright.
      theLookForwardSkill();
      theGetUpEngineSkill();
    }
    else
      act();
  }

  void reset(const AfterInterceptBall&) override
  {
    diveMotion = theMotionRequest.keyframeMotionRequest.keyframeMotion;
    mirror = theMotionRequest.keyframeMotionRequest.mirror;
    setState(dive);
  }

  bool isDone(const AfterInterceptBall&) const override
  {
    return state == done;
  }

  /** Writes the requests of the current state. */
  void act()
  {
    switch(state)
    {
      case stand:
      case announce:
      case done:
        theLookAtBallSkill();
        theStandSkill();
        break;
      case walk:
        theLookAtBallSkill();
        theWalkToPointSkill(Pose2f(0.f, 0.f, crossingY()), 1.f, /* rough: */ false, /* disableObstacleAvoidance: */ false, /* disableAligning: */ true);
        break;
      case dive:
        if(diveMotion == KeyframeMotionRequest::keeperJumpLeft)
          theLookAtBallSkill();
        else
          theLookForwardSkill();
        theKeyframeMotionSkill(diveMotion, mirror);
        break;
      case getUp:
        theLookForwardSkill();
        theGetUpEngineSkill();
        break;
    }
  }

  /**
   * Chooses how to intercept the ball and enters the state for it.
   * @param methods The allowed methods (bit set of Interception::Method).
   * @param allowDive Whether dives may really be executed.
   */
  void choose(unsigned methods, bool allowDive)
  {
    ASSERT(methods != 0);
    const float y = crossingY();
    const bool left = y > 0.f;
    methods &= ~bit(left ? Interception::jumpRight : Interception::jumpLeft);
    ASSERT(methods != 0);
    // A method is taken if the ball crosses within its range or no wider method is allowed.
    const auto take = [&](Interception::Method method, bool inRange) {
      return (methods & bit(method)) && (inRange || methods < (bit(method) << 1));
    };

    if(take(Interception::stand, between<float>(y, -standRadius, standRadius)))
      enter(stand);
    else if(take(Interception::genuflectFromSitting, between<float>(y, -genuflectRadius, genuflectRadius)))
      enterDive(KeyframeMotionRequest::genuflectFromSitting, false, allowDive, "Genuflect");
    else if(take(Interception::genuflectStand, between<float>(y, -genuflectStandRadius, genuflectStandRadius)))
      enterDive(KeyframeMotionRequest::genuflectStand, !left, allowDive, "Genuflect");
    else if(take(Interception::genuflectStandDefender, between<float>(y, -genuflectStandRadius, genuflectStandRadius)))
      enterDive(KeyframeMotionRequest::genuflectStandDefender, !left, allowDive, "Genuflect");
    else if(take(Interception::jumpLeft, y < jumpRadius))
      enterDive(KeyframeMotionRequest::keeperJumpLeft, false, allowDive, "Jump left");
    else if(take(Interception::jumpRight, y > -jumpRadius))
      enterDive(KeyframeMotionRequest::keeperJumpLeft, true, allowDive, "Jump right");
    else
    {
      ASSERT(methods & bit(Interception::walk));
      enter(walk);
    }
  }

  /** Enters a state unless the robot is in it already. */
  void enter(State newState)
  {
    if(state != newState || !started)
      setState(newState);
  }

  /** Dives, or says so if diving is not allowed. */
  void enterDive(KeyframeMotionRequest::KeyframeMotionID motion, bool mirrored, bool allowDive, const char* announcement)
  {
    diveMotion = motion;
    mirror = mirrored;
    if(allowDive)
      setState(dive);
    else
    {
      theSaySkill(announcement);
      setState(announce);
    }
  }

  void setState(State newState)
  {
    state = newState;
    stateStart = theFrameInfo.time;
    started = true;
  }

  int stateTime() const
  {
    return theFrameInfo.getTimeSince(stateStart);
  }

  /** Where the ball will cross the robot's y axis (y coordinate, robot-relative). */
  float crossingY() const
  {
    return theFieldBall.intersectionPositionWithOwnYAxis.y();
  }

  /** Whether the ball has been seen and will cross the y axis soon. */
  bool ballIsComing() const
  {
    return theFieldBall.ballWasSeen(300) && between<float>(theFieldBall.timeUntilIntersectsOwnYAxis, 0.1f, 3.5f);
  }

  /** Whether the ball still comes into the range of the current (genuflect) dive. */
  bool ballStillComing() const
  {
    const float range = diveMotion == KeyframeMotionRequest::genuflectFromSitting ? 180.f : 250.f;
    return between<float>(crossingY(), -range, range) && ballIsComing();
  }

  State state = done; /**< The current state. */
  unsigned stateStart = 0; /**< When the current state was entered. */
  bool started = false; /**< Whether a state was entered since the skill was created. */
  KeyframeMotionRequest::KeyframeMotionID diveMotion = KeyframeMotionRequest::genuflectStand; /**< The dive of the state dive. */
  bool mirror = false; /**< Whether the dive is mirrored. */
};

MAKE_SKILL_IMPLEMENTATION(InterceptBallImpl);
