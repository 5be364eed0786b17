/**
 * @file ArmObstacleAvoidance.cpp
 *
 * This file implements the skills that take an arm back while the robot walks past an obstacle on
 * that side. Whether the robot is upright is taken from the executed motion phase (this host has
 * no fall-down state).
 *
 * @author mcsda
 */

#include "Representations/BehaviorControl/Skills.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Modeling/ObstacleModel.h"
#include "Representations/MotionControl/MotionInfo.h"
#include "Representations/MotionControl/MotionRequest.h"
#include "Tools/Module/ParameterRulesRegistry.h"

SKILL_IMPLEMENTATION(ArmObstacleAvoidanceImpl,
{,
  IMPLEMENTS(ArmObstacleAvoidance),
  IMPLEMENTS(ArmObstacleAvoidanceSingleArm),
  CALLS(KeyFrameSingleArm),
  REQUIRES(FrameInfo),
  REQUIRES(MotionInfo),
  USES(MotionRequest),
  REQUIRES(ObstacleModel),
  LOADS_PARAMETERS(
  {,
    (int) stayBackTime, /**< How long an arm stays back after the obstacle has left the range (ms). */
    (int) deadTime, /**< How long an arm stays in front after it came back (ms). */
    (float) distance, /**< Only obstacles closer than this are avoided (mm). */
  }),
});

class ArmObstacleAvoidanceImpl : public ArmObstacleAvoidanceImplBase
{
  void execute(const ArmObstacleAvoidance&) override
  {
    bool onSide[Arms::numOfArms];
    obstaclesOnSides(onSide); // one pass over the obstacles for both arms
    setRequest(Arms::left, onSide[Arms::left]);
    setRequest(Arms::right, onSide[Arms::right]);
  }

  void reset(const ArmObstacleAvoidance&) override
  {
    timeWhenShouldBeBack[Arms::left] = timeWhenShouldBeBack[Arms::right] = 0;
    timeWhenActionEnded[Arms::left] = timeWhenActionEnded[Arms::right] = theFrameInfo.time;
  }

  void execute(const ArmObstacleAvoidanceSingleArm& p) override
  {
    bool onSide[Arms::numOfArms];
    obstaclesOnSides(onSide);
    setRequest(p.arm, onSide[p.arm]);
  }

  void reset(const ArmObstacleAvoidanceSingleArm& p) override
  {
    timeWhenShouldBeBack[p.arm] = 0;
    timeWhenActionEnded[p.arm] = theFrameInfo.time;
  }

  /** Whether the robot is on its feet (neither falling nor getting up). */
  bool isUpright() const
  {
    return theMotionInfo.executedPhase != MotionPhase::fall && theMotionInfo.executedPhase != MotionPhase::getUp;
  }

  /** obstacleOnSide: whether the robot walks and an obstacle is close on the side of the arm (obstaclesOnSides()). */
  void setRequest(Arms::Arm arm, bool obstacleOnSide)
  {
    if(!isUpright())
      timeWhenShouldBeBack[arm] = 0;
    else if(obstacleOnSide && theFrameInfo.getTimeSince(timeWhenActionEnded[arm]) >= deadTime)
      timeWhenShouldBeBack[arm] = theFrameInfo.time;
    else if(!theMotionRequest.isWalking())
      timeWhenShouldBeBack[arm] = 0;

    if(timeWhenShouldBeBack[arm] != 0 && theFrameInfo.getTimeSince(timeWhenShouldBeBack[arm]) < stayBackTime)
    {
      theKeyFrameSingleArmSkill(ArmKeyFrameRequest::back, arm);
      timeWhenActionEnded[arm] = 0;
    }
    else if(timeWhenActionEnded[arm] == 0)
      timeWhenActionEnded[arm] = theFrameInfo.time;
  }

  /** For each arm, whether the robot walks and an obstacle (its left edge, centre or right edge) is close on the arm's side. */
  void obstaclesOnSides(bool (&onSide)[Arms::numOfArms]) const
  {
    onSide[Arms::left] = onSide[Arms::right] = false;
    if(theMotionInfo.executedPhase != MotionPhase::walk)
      return;
    const float range = sqr(distance);
    for(const Obstacle& obstacle : theObstacleModel.obstacles)
      for(const Vector2f* point : {&obstacle.left, &obstacle.center, &obstacle.right})
        if(point->squaredNorm() < range)
        {
          const float angle = point->angle();
          onSide[Arms::left] = onSide[Arms::left] || angle > pi_8;
          onSide[Arms::right] = onSide[Arms::right] || -angle > pi_8;
        }
  }

  unsigned timeWhenShouldBeBack[Arms::numOfArms] = {0, 0}; /**< When an obstacle last required the arm to go back. */
  unsigned timeWhenActionEnded[Arms::numOfArms] = {0, 0}; /**< When the arm last came back to the front (0: it is back). */
};

MAKE_SKILL_IMPLEMENTATION(ArmObstacleAvoidanceImpl);

MAKE_PARAMETER_RULES(ArmObstacleAvoidanceImpl, ArmObstacleAvoidanceImplSkill::Parameters, parameters, rules)
{
  rules.nonNegative("stayBackTime", parameters.stayBackTime);
  rules.nonNegative("deadTime", parameters.deadTime);
  rules.nonNegative("distance", parameters.distance);
}
