/**
 * @file BehaviorTestBase.h
 *
 * The set-up shared by the tests of the skills and cards: one robot's context (settings, the
 * shipped Config folder), its blackboard, its skill and card registries, the representations the
 * behaviour reads and writes, and a function that runs one behaviour frame.
 */

#pragma once

#include "Representations/BehaviorControl/FieldBall.h"
#include "Representations/BehaviorControl/Skills.h"
#include "Representations/BehaviorControl/TeamBehaviorStatus.h"
#include "Representations/Communication/GameInfo.h"
#include "Representations/Communication/RobotInfo.h"
#include "Representations/Communication/TeamData.h"
#include "Representations/Communication/TeamInfo.h"
#include "Representations/Configuration/BallSpecification.h"
#include "Representations/Configuration/FieldDimensions.h"
#include "Representations/Infrastructure/ExtendedGameInfo.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Representations/Modeling/BallModel.h"
#include "Representations/Modeling/ObstacleModel.h"
#include "Representations/Modeling/RobotPose.h"
#include "Representations/Modeling/TeamBallModel.h"
#include "Representations/MotionControl/ArmMotionRequest.h"
#include "Representations/MotionControl/HeadMotionRequest.h"
#include "Representations/MotionControl/MotionInfo.h"
#include "Representations/MotionControl/MotionRequest.h"
#include "Tools/BehaviorControl/Framework/Card/Card.h"
#include "Tools/BehaviorControl/Framework/Skill/Skill.h"
#include "Tools/Global.h"
#include "Tools/Module/Blackboard.h"
#include "Tools/Settings.h"
#include <gtest/gtest.h>
#include <string>

class BehaviorTestBase : public ::testing::Test
{
protected:
  BehaviorTestBase()
  {
    skills.checkImplemented();
    theFieldDimensions.load();
    theOwnTeamInfo.teamNumber = 5;
    theOpponentTeamInfo.teamNumber = 7;
    theExtendedGameInfo.timeSinceLastPenaltyEnded = 100000;
    theFrameInfo.time = 10000;
  }

  /** The interface of a skill, as a card with CALLS would get it. */
  template<typename T> T& skill(const char* name)
  {
    return skills.getSkill<T>(name);
  }

  /**
   * Runs one behaviour frame at a time (ms): frame start, the calls in f, frame end. As B-Human's
   * BehaviorControl does, the arms are reset to the motion's default at the start of the frame.
   */
  template<typename F> void frame(unsigned time, F&& f)
  {
    theFrameInfo.time = time;
    theArmMotionRequest.armMotion[Arms::left] = theArmMotionRequest.armMotion[Arms::right] = ArmMotionRequest::none;
    skills.preProcess(time);
    cards.preProcess(time);
    f();
    cards.postProcess();
    skills.postProcess();
  }

  /** Plays a card for one frame. */
  void play(const char* cardName, unsigned time)
  {
    CardBase* card = cards.getCard(cardName);
    ASSERT_NE(card, nullptr) << cardName;
    frame(time, [card] { card->call(); });
  }

  /** The state of a card in the last frame ("" if it was not played or has no state). */
  std::string stateOf(const char* cardName) const
  {
    for(const CardActivation& activation : cards.activations)
      if(std::string(activation.card) == cardName)
        return activation.state ? activation.state : "";
    return "";
  }

  /** Whether a card was played in the last frame. */
  bool wasPlayed(const char* cardName) const
  {
    for(const CardActivation& activation : cards.activations)
      if(std::string(activation.card) == cardName)
        return true;
    return false;
  }

  /** Lets the robot see the ball at a position relative to it (own estimate, field ball). */
  void seeBall(const Vector2f& relative)
  {
    theBallModel.estimate.position = relative;
    theBallModel.timeWhenLastSeen = theFrameInfo.time;
    theFieldBall.positionRelative = relative;
    theFieldBall.endPositionRelative = relative;
    theFieldBall.positionOnField = theRobotPose * relative;
    theFieldBall.endPositionOnField = theFieldBall.positionOnField;
    theFieldBall.timeSinceBallWasSeen = 0;
    theFieldBall.timeSinceBallDisappeared = 0;
  }

  /** Lets the robot lose the ball for some time (ms). */
  void loseBall(int time)
  {
    theFieldBall.timeSinceBallWasSeen = time;
    theFieldBall.timeSinceBallDisappeared = time;
  }

  Settings settings;
  const std::string configDirectory = std::string(MCSDA_SOURCE_DIR) + "/Config";
  Global::Scope globalScope{settings, configDirectory};
  Blackboard blackboard;
  Blackboard::Scope blackboardScope{blackboard};
  SkillRegistry skills{{}, "skills.cfg"};
  SkillRegistry::Scope skillScope{skills};
  CardRegistry cards;
  CardRegistry::Scope cardScope{cards};

  // What the behaviour reads.
  FrameInfo& theFrameInfo = blackboard.alloc<FrameInfo>("FrameInfo");
  FieldBall& theFieldBall = blackboard.alloc<FieldBall>("FieldBall");
  BallModel& theBallModel = blackboard.alloc<BallModel>("BallModel");
  TeamBallModel& theTeamBallModel = blackboard.alloc<TeamBallModel>("TeamBallModel");
  RobotPose& theRobotPose = blackboard.alloc<RobotPose>("RobotPose");
  ObstacleModel& theObstacleModel = blackboard.alloc<ObstacleModel>("ObstacleModel");
  TeamData& theTeamData = blackboard.alloc<TeamData>("TeamData");
  MotionInfo& theMotionInfo = blackboard.alloc<MotionInfo>("MotionInfo");
  GameInfo& theGameInfo = blackboard.alloc<GameInfo>("GameInfo");
  OwnTeamInfo& theOwnTeamInfo = blackboard.alloc<OwnTeamInfo>("OwnTeamInfo");
  OpponentTeamInfo& theOpponentTeamInfo = blackboard.alloc<OpponentTeamInfo>("OpponentTeamInfo");
  RobotInfo& theRobotInfo = blackboard.alloc<RobotInfo>("RobotInfo");
  ExtendedGameInfo& theExtendedGameInfo = blackboard.alloc<ExtendedGameInfo>("ExtendedGameInfo");
  TeamBehaviorStatus& theTeamBehaviorStatus = blackboard.alloc<TeamBehaviorStatus>("TeamBehaviorStatus");
  FieldDimensions& theFieldDimensions = blackboard.alloc<FieldDimensions>("FieldDimensions");
  BallSpecification& theBallSpecification = blackboard.alloc<BallSpecification>("BallSpecification");

  // What the behaviour writes.
  MotionRequest& theMotionRequest = blackboard.alloc<MotionRequest>("MotionRequest");
  HeadMotionRequest& theHeadMotionRequest = blackboard.alloc<HeadMotionRequest>("HeadMotionRequest");
  ArmMotionRequest& theArmMotionRequest = blackboard.alloc<ArmMotionRequest>("ArmMotionRequest");
  BehaviorStatus& theBehaviorStatus = blackboard.alloc<BehaviorStatus>("BehaviorStatus");
};

/** Expects two poses to be equal up to small rounding errors. */
inline void expectPose(const Pose2f& actual, const Pose2f& expected)
{
  EXPECT_NEAR(actual.rotation, expected.rotation, 1e-4f);
  EXPECT_NEAR(actual.translation.x(), expected.translation.x(), 1e-2f);
  EXPECT_NEAR(actual.translation.y(), expected.translation.y(), 1e-2f);
}
