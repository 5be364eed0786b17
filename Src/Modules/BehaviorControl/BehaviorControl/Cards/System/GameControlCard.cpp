/**
 * @file GameControlCard.cpp
 *
 * This file implements the root card of the behaviour: while the robot is not penalized, it
 * plays the first card of its deck (gameControlCard.cfg) that can be dealt.
 *
 * @author mcsda
 */

#include "Representations/Communication/RobotInfo.h"
#include "Tools/BehaviorControl/Framework/Card/Card.h"
#include "Tools/BehaviorControl/Framework/Card/Dealer.h"

CARD(GameControlCard,
{,
  REQUIRES(RobotInfo),
  LOADS_PARAMETERS(
  {,
    (DeckOfCards<CardRegistry>) deck, /**< The cards to choose from, highest priority first. */
  }),
});

class GameControlCard : public GameControlCardBase
{
  bool preconditions() const override
  {
    return theRobotInfo.penalty == PENALTY_NONE;
  }

  bool postconditions() const override
  {
    return theRobotInfo.penalty != PENALTY_NONE;
  }

  void execute() override
  {
    dealer.deal(deck)->call();
  }

  void reset() override
  {
    dealer.reset();
  }

  PriorityListDealer dealer; /**< Chooses the card to play from the deck. */
};

MAKE_CARD(GameControlCard);
