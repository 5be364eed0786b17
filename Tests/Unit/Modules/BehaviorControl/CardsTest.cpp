/**
 * @file CardsTest.cpp
 *
 * The system, code release and baseline cards with the shipped decks (gameControlCard.cfg,
 * gameplayCard.cfg): which card the root card plays in which game situation, what the cards
 * request, and the states of CodeReleaseKickAtGoalCard (played on its own).
 */

#include "Unit/Modules/BehaviorControl/BehaviorTestBase.h"

class CardsTest : public BehaviorTestBase
{
protected:
  /** Plays the root card for one frame. */
  void playRoot(unsigned time)
  {
    play("GameControlCard", time);
  }

  /** The card played right below a card in the last frame ("" if none). */
  std::string childOf(const char* cardName) const
  {
    for(std::size_t i = 0; i + 1 < cards.activations.size(); ++i)
      if(std::string(cards.activations[i].card) == cardName && cards.activations[i + 1].depth == cards.activations[i].depth + 1)
        return cards.activations[i + 1].card;
    return "";
  }
};

TEST_F(CardsTest, AllCardsExistAndTheirSkillsAreImplemented)
{
  for(const char* name : {"GameControlCard", "GameplayCard", "InitialCard", "SetCard", "FinishedCard", "FallenCard",
        "AfterInterceptBallCard", "LookAroundAfterPenaltyCard", "CodeReleaseKickAtGoalCard",
        "CodeReleasePositionForKickOffCard", "BaselineGoalkeeperCard", "BaselineDefenderCard", "BaselineStrikerCard",
        "BaselineSupporterCard", "BaselinePositionForKickOffCard"})
    EXPECT_NE(cards.getCard(name), nullptr) << name;
  EXPECT_NO_THROW(skills.checkImplemented());
}

TEST_F(CardsTest, InitialStandsHighAndLooksStraight)
{
  theGameInfo.state = STATE_INITIAL;
  playRoot(100);
  EXPECT_EQ(childOf("GameControlCard"), "InitialCard");
  EXPECT_EQ(theBehaviorStatus.activity, BehaviorStatus::initial);
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::stand);
  EXPECT_TRUE(theMotionRequest.standHigh);
  EXPECT_EQ(theHeadMotionRequest.mode, HeadMotionRequest::panTiltMode);
  EXPECT_FLOAT_EQ(theHeadMotionRequest.pan, 0.f);
  EXPECT_FLOAT_EQ(theHeadMotionRequest.tilt, 0.f);
  EXPECT_NEAR(theHeadMotionRequest.speed, 150_deg, 1e-5f);
}

TEST_F(CardsTest, ReadyDealsTheKickoffDecks)
{
  theGameInfo.state = STATE_READY;
  theGameInfo.kickingTeam = static_cast<uint8_t>(theOwnTeamInfo.teamNumber);
  playRoot(100);
  EXPECT_EQ(childOf("GameControlCard"), "GameplayCard");
  EXPECT_EQ(stateOf("GameplayCard"), "ownKickoff");
  EXPECT_EQ(childOf("GameplayCard"), "BaselinePositionForKickOffCard");
  EXPECT_EQ(theBehaviorStatus.activity, BehaviorStatus::codeReleasePositionForKickOff);
  // The robot at the centre spot walks to its kick-off pose (WalkToKickoffPose looks around).
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::walkToPose);
  EXPECT_EQ(theHeadMotionRequest.mode, HeadMotionRequest::panTiltMode);

  theGameInfo.kickingTeam = static_cast<uint8_t>(theOpponentTeamInfo.teamNumber);
  playRoot(200);
  EXPECT_EQ(stateOf("GameplayCard"), "opponentKickoff");
  EXPECT_EQ(childOf("GameplayCard"), "BaselinePositionForKickOffCard");

  theGameInfo.setPlay = SET_PLAY_PENALTY_KICK;
  playRoot(300);
  EXPECT_EQ(stateOf("GameplayCard"), "opponentPenaltyKick");
  theGameInfo.kickingTeam = static_cast<uint8_t>(theOwnTeamInfo.teamNumber);
  playRoot(400);
  EXPECT_EQ(stateOf("GameplayCard"), "ownPenaltyKick");
}

TEST_F(CardsTest, PlayingDealsNormalPlayOrTheSetPlayDecks)
{
  theGameInfo.state = STATE_PLAYING;
  playRoot(100);
  EXPECT_EQ(childOf("GameControlCard"), "GameplayCard");
  EXPECT_EQ(stateOf("GameplayCard"), "normalPlay");
  // Player 3 without a role: the catch-all supporter card.
  EXPECT_EQ(childOf("GameplayCard"), "BaselineSupporterCard");
  EXPECT_EQ(theBehaviorStatus.activity, BehaviorStatus::supporter);

  theGameInfo.setPlay = SET_PLAY_CORNER_KICK;
  theGameInfo.kickingTeam = static_cast<uint8_t>(theOwnTeamInfo.teamNumber);
  playRoot(200);
  EXPECT_EQ(stateOf("GameplayCard"), "ownFreeKick");
  EXPECT_EQ(childOf("GameplayCard"), "BaselineSupporterCard");
  theTeamBehaviorStatus.role.role = PlayerRole::ballPlayer;
  playRoot(250);
  EXPECT_EQ(childOf("GameplayCard"), "BaselineStrikerCard");
  theTeamBehaviorStatus.role.role = PlayerRole::none;
  theGameInfo.kickingTeam = static_cast<uint8_t>(theOpponentTeamInfo.teamNumber);
  playRoot(300);
  EXPECT_EQ(stateOf("GameplayCard"), "opponentFreeKick");
  theGameInfo.setPlay = SET_PLAY_PENALTY_KICK;
  playRoot(400);
  EXPECT_EQ(stateOf("GameplayCard"), "opponentPenaltyKick");
  EXPECT_EQ(childOf("GameplayCard"), "CodeReleasePositionForKickOffCard");
}

TEST_F(CardsTest, GameplayTakesTheArmsBackExceptForTheGoalkeeper)
{
  theGameInfo.state = STATE_PLAYING;
  theMotionInfo.executedPhase = MotionPhase::walk;
  theMotionRequest.motion = MotionRequest::walkToPose;
  Obstacle obstacle;
  obstacle.center = obstacle.left = obstacle.right = Vector2f(100.f, 250.f);
  theObstacleModel.obstacles.push_back(obstacle);
  playRoot(1000);
  playRoot(2000);
  EXPECT_EQ(theArmMotionRequest.armMotion[Arms::left], ArmMotionRequest::keyFrame);

  theTeamBehaviorStatus.role.role = PlayerRole::goalkeeper;
  playRoot(2100);
  EXPECT_EQ(theArmMotionRequest.armMotion[Arms::left], ArmMotionRequest::none);
}

TEST_F(CardsTest, SetStandsHighAndLooksAroundOrAtTheKickOffPoint)
{
  theGameInfo.state = STATE_SET;
  playRoot(100);
  EXPECT_EQ(childOf("GameControlCard"), "SetCard");
  EXPECT_EQ(theBehaviorStatus.activity, BehaviorStatus::set);
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::stand);
  EXPECT_TRUE(theMotionRequest.standHigh);
  EXPECT_EQ(theHeadMotionRequest.mode, HeadMotionRequest::panTiltMode);

  theRobotPose = Pose2f(0.f, -1000.f, 0.f);
  theTeamBehaviorStatus.role.role = PlayerRole::ballPlayer;
  playRoot(200);
  EXPECT_EQ(theHeadMotionRequest.mode, HeadMotionRequest::targetOnGroundMode);
  EXPECT_EQ(theHeadMotionRequest.target, Vector3f(1000.f, 0.f, 50.f));

  theGameInfo.setPlay = SET_PLAY_PENALTY_KICK;
  theGameInfo.kickingTeam = static_cast<uint8_t>(theOpponentTeamInfo.teamNumber);
  theTeamBehaviorStatus.role.role = PlayerRole::goalkeeper;
  theRobotPose = Pose2f(0.f, -4500.f, 0.f);
  playRoot(300);
  EXPECT_EQ(theHeadMotionRequest.mode, HeadMotionRequest::targetOnGroundMode);
  EXPECT_NEAR(theHeadMotionRequest.target.x(), theFieldDimensions.xPosOwnPenaltyMark + 4500.f, 1e-2f);

  theGameInfo.gamePhase = GAME_PHASE_PENALTYSHOOT;
  playRoot(400);
  EXPECT_EQ(theHeadMotionRequest.mode, HeadMotionRequest::panTiltMode);
  EXPECT_FLOAT_EQ(theHeadMotionRequest.tilt, 0.38f);
}

TEST_F(CardsTest, FinishedStands)
{
  theGameInfo.state = STATE_FINISHED;
  playRoot(100);
  EXPECT_EQ(childOf("GameControlCard"), "FinishedCard");
  EXPECT_EQ(theBehaviorStatus.activity, BehaviorStatus::finished);
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::stand);
  EXPECT_FALSE(theMotionRequest.standHigh);
}

TEST_F(CardsTest, FallenRobotGetsUpFirst)
{
  theGameInfo.state = STATE_PLAYING;
  theMotionInfo.executedPhase = MotionPhase::fall;
  playRoot(100);
  EXPECT_EQ(childOf("GameControlCard"), "FallenCard");
  EXPECT_EQ(theBehaviorStatus.activity, BehaviorStatus::fallen);
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::getUp);
  theMotionInfo.executedPhase = MotionPhase::getUp;
  playRoot(200);
  EXPECT_EQ(childOf("GameControlCard"), "FallenCard");
  theMotionInfo.executedPhase = MotionPhase::stand;
  playRoot(300);
  EXPECT_EQ(childOf("GameControlCard"), "GameplayCard");
}

TEST_F(CardsTest, RobotLooksAroundRightAfterAPenalty)
{
  theGameInfo.state = STATE_PLAYING;
  theExtendedGameInfo.timeSinceLastPenaltyEnded = 0;
  playRoot(100);
  EXPECT_EQ(childOf("GameControlCard"), "LookAroundAfterPenaltyCard");
  EXPECT_EQ(theBehaviorStatus.activity, BehaviorStatus::lookAroundAfterPenalty);
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::stand);
  EXPECT_EQ(theHeadMotionRequest.mode, HeadMotionRequest::panTiltMode);
  theExtendedGameInfo.timeSinceLastPenaltyEnded = 300;
  playRoot(400);
  EXPECT_EQ(childOf("GameControlCard"), "LookAroundAfterPenaltyCard");
  theExtendedGameInfo.timeSinceLastPenaltyEnded = 600;
  playRoot(700);
  EXPECT_EQ(childOf("GameControlCard"), "GameplayCard");
}

TEST_F(CardsTest, AfterADiveTheInterceptionIsFinished)
{
  theGameInfo.state = STATE_PLAYING;
  theMotionRequest.motion = MotionRequest::keyframeMotion;
  theMotionRequest.keyframeMotionRequest.keyframeMotion = KeyframeMotionRequest::genuflectStandDefender;
  playRoot(100);
  EXPECT_EQ(childOf("GameControlCard"), "AfterInterceptBallCard");
  EXPECT_EQ(theBehaviorStatus.activity, BehaviorStatus::afterInterceptBall);
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::keyframeMotion);
  playRoot(2200);
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::getUp);
  // The skill is done once the get-up motion runs; the card is left in the next frame.
  theMotionInfo.executedPhase = MotionPhase::getUp;
  playRoot(2300);
  EXPECT_EQ(childOf("GameControlCard"), "AfterInterceptBallCard");
  playRoot(2400);
  EXPECT_EQ(childOf("GameControlCard"), "FallenCard");
}

TEST_F(CardsTest, PenalizedRobotPlaysNoGameControlCard)
{
  theRobotInfo.penalty = PENALTY_SPL_PLAYER_PUSHING;
  EXPECT_FALSE(cards.getCard("GameControlCard")->preconditions());
  EXPECT_TRUE(cards.getCard("GameControlCard")->postconditions());
  theRobotInfo.penalty = PENALTY_NONE;
  EXPECT_TRUE(cards.getCard("GameControlCard")->preconditions());
}

TEST_F(CardsTest, KickAtGoalStartsGoesToTheBallAndSearchesItWhenLost)
{
  // The card is no longer in the shipped decks; it is played on its own.
  theGameInfo.state = STATE_PLAYING;
  theRobotPose = Pose2f(0.f, 0.f, -1500.f);
  seeBall(Vector2f(500.f, 0.f));

  play("CodeReleaseKickAtGoalCard", 1000);
  EXPECT_EQ(stateOf("CodeReleaseKickAtGoalCard"), "start");
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::stand);
  EXPECT_FLOAT_EQ(theHeadMotionRequest.tilt, 0.38f);
  play("CodeReleaseKickAtGoalCard", 1900);
  EXPECT_EQ(stateOf("CodeReleaseKickAtGoalCard"), "start");

  // After the initial wait, the ball is seen: go to it and kick towards the opponent goal.
  play("CodeReleaseKickAtGoalCard", 2100);
  EXPECT_EQ(stateOf("CodeReleaseKickAtGoalCard"), "goToBallAndKick");
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::walkToBallAndKick);
  EXPECT_EQ(theMotionRequest.kickType, KickInfo::walkForwardsLeft);
  EXPECT_NEAR(theMotionRequest.targetDirection, Vector2f(theFieldDimensions.xPosOpponentGroundLine, 1500.f).angle(), 1e-5f);
  EXPECT_TRUE(theMotionRequest.alignPrecisely);
  EXPECT_EQ(theBehaviorStatus.activity, BehaviorStatus::codeReleaseKickAtGoal);

  // The ball is lost (not seen for 7 s): turn on the spot looking ahead.
  loseBall(6000);
  play("CodeReleaseKickAtGoalCard", 2200);
  EXPECT_EQ(stateOf("CodeReleaseKickAtGoalCard"), "goToBallAndKick");
  loseBall(7100);
  play("CodeReleaseKickAtGoalCard", 2300);
  EXPECT_EQ(stateOf("CodeReleaseKickAtGoalCard"), "searchForBall");
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::walkAtRelativeSpeed);
  expectPose(theMotionRequest.walkSpeed, Pose2f(0.8f, 0.f, 0.f));
  EXPECT_FLOAT_EQ(theHeadMotionRequest.tilt, 0.38f);
  loseBall(8000);
  play("CodeReleaseKickAtGoalCard", 2400);
  EXPECT_EQ(stateOf("CodeReleaseKickAtGoalCard"), "searchForBall");

  // Seen again.
  seeBall(Vector2f(2000.f, 300.f));
  play("CodeReleaseKickAtGoalCard", 2500);
  EXPECT_EQ(stateOf("CodeReleaseKickAtGoalCard"), "goToBallAndKick");
  EXPECT_EQ(theMotionRequest.motion, MotionRequest::walkToBallAndKick);
}
