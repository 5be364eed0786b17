/**
 * @file GameplayCard.cpp
 *
 * This file implements the card that plays in the ready and playing states. It chooses a deck
 * (gameplayCard.cfg) by the game situation: in ready the kick-off decks, or the penalty kick
 * decks before a penalty kick, depending on which team kicks; in playing the free kick or penalty
 * kick decks during a set play, and normalPlay otherwise. The arms are taken back on contact and
 * (except for the goalkeeper) near obstacles. The spoken count-downs of B-Human's card are only
 * given on a real robot, so they are not given here.
 *
 * @author mcsda
 */

#include "Platform/BHAssert.h"
#include "Representations/BehaviorControl/Skills.h"
#include "Representations/BehaviorControl/TeamBehaviorStatus.h"
#include "Representations/Communication/GameInfo.h"
#include "Representations/Communication/TeamInfo.h"
#include "Representations/Infrastructure/FrameInfo.h"
#include "Tools/BehaviorControl/Framework/Card/Card.h"
#include "Tools/BehaviorControl/Framework/Card/Dealer.h"

CARD(GameplayCard,
{,
  CALLS(ArmContact),
  CALLS(ArmObstacleAvoidance),
  CALLS(CountDownHalfTime),
  CALLS(TeamCountdown),
  REQUIRES(FrameInfo),
  REQUIRES(GameInfo),
  REQUIRES(OwnTeamInfo),
  REQUIRES(OpponentTeamInfo),
  REQUIRES(TeamBehaviorStatus),
  LOADS_PARAMETERS(
  {,
    (DeckOfCards<CardRegistry>) ownKickoff, /**< Ready, the own team kicks off. */
    (DeckOfCards<CardRegistry>) opponentKickoff, /**< Ready, the opponent team kicks off. */
    (DeckOfCards<CardRegistry>) ownFreeKick, /**< Playing, a free kick for the own team. */
    (DeckOfCards<CardRegistry>) opponentFreeKick, /**< Playing, a free kick for the opponent team. */
    (DeckOfCards<CardRegistry>) normalPlay, /**< Playing, no set play. */
    (DeckOfCards<CardRegistry>) ownPenaltyKick, /**< A penalty kick for the own team (ready and playing). */
    (DeckOfCards<CardRegistry>) opponentPenaltyKick, /**< A penalty kick for the opponent team (ready and playing). */
  }),
});

class GameplayCard : public GameplayCardBase
{
  bool preconditions() const override
  {
    return theGameInfo.state == STATE_READY || theGameInfo.state == STATE_PLAYING;
  }

  bool postconditions() const override
  {
    return theGameInfo.state != STATE_READY && theGameInfo.state != STATE_PLAYING;
  }

  void execute() override
  {
    theArmContactSkill();
    if(!theTeamBehaviorStatus.role.isGoalkeeper())
      theArmObstacleAvoidanceSkill();

    const bool ownKick = theGameInfo.kickingTeam == theOwnTeamInfo.teamNumber;
    if(theGameInfo.state == STATE_READY)
    {
      if(theGameInfo.setPlay == SET_PLAY_PENALTY_KICK)
        play(ownKick ? ownPenaltyKick : opponentPenaltyKick, ownKick ? "ownPenaltyKick" : "opponentPenaltyKick");
      else
        play(ownKick ? ownKickoff : opponentKickoff, ownKick ? "ownKickoff" : "opponentKickoff");
    }
    else
    {
      ASSERT(theGameInfo.state == STATE_PLAYING);
      if(theGameInfo.setPlay == SET_PLAY_PENALTY_KICK)
        play(ownKick ? ownPenaltyKick : opponentPenaltyKick, ownKick ? "ownPenaltyKick" : "opponentPenaltyKick");
      else if(theGameInfo.setPlay != SET_PLAY_NONE)
        play(ownKick ? ownFreeKick : opponentFreeKick, ownKick ? "ownFreeKick" : "opponentFreeKick");
      else
        play(normalPlay, "normalPlay");
    }
  }

  void reset() override
  {
    dealer.reset();
  }

  /** Plays a card from a deck and names the deck as the state of this card. */
  void play(const DeckOfCards<CardRegistry>& deck, const char* name)
  {
    dealer.deal(deck)->call();
    setState(name);
  }

  PriorityListDealer dealer; /**< Chooses the card to play from the current deck. */
};

MAKE_CARD(GameplayCard);
