/**
 * @file CabslCardTest.cpp
 *
 * Option-style cards (CabslCard.h): the initial state, transitions after state_time, a goto that
 * runs the target state's action in the same frame without its transition, common_transition
 * preempting the state's transition, option_time, goto to the current state (state_time goes
 * on, as in CABSL), and reset() back to the initial state when the card was not played in the
 * previous frame. CabslCard.h defines the macros option, state(, action, transition, ..., so
 * it is included last and this file uses no such identifiers.
 */

#include "Tools/BehaviorControl/Framework/Card/Card.h"
#include "Tools/BehaviorControl/Framework/Card/Dealer.h"
#include "Tools/BehaviorControl/Framework/Skill/Skill.h"
#include "Tools/Global.h"
#include "Tools/Module/Blackboard.h"
#include "Tools/Settings.h"
#include <gtest/gtest.h>
#include <string>
#include <vector>

#include "Tools/BehaviorControl/Framework/Card/CabslCard.h"

namespace TestFwCc
{
  std::string log; /**< "." per frame, then one letter per action executed. */
  bool abort = false; /**< Makes the common transition go to state aborted. */
  bool back = false; /**< Makes state walk go back to the initial state. */
  bool walkNow = false; /**< Makes the initial state go to walk at once. */
  int stateTime = -1; /**< state_time as seen by the last action. */
  int optionTime = -1; /**< option_time as seen by the last frame. */

  void clear()
  {
    log.clear();
    abort = back = walkNow = false;
    stateTime = optionTime = -1;
  }
}

CARD(TestFwCcOptionCard,
{,
  DEFINES_PARAMETERS(
  {,
    (int)(100) waitTime,
    (int)(1000) giveUpTime,
  }),
});
class TestFwCcOptionCard : public TestFwCcOptionCardBase
{
  bool preconditions() const override { return true; }
  bool postconditions() const override { return true; }

  option
  {
    TestFwCc::log += ".";
    TestFwCc::optionTime = option_time;

    common_transition
    {
      if(TestFwCc::abort)
        goto aborted;
      if(option_time >= giveUpTime)
        goto gaveUp;
    }

    initial_state(start)
    {
      transition
      {
        if(TestFwCc::walkNow || state_time >= waitTime)
          goto walk;
      }
      action
      {
        TestFwCc::log += "s";
        TestFwCc::stateTime = state_time;
      }
    }

    state(walk)
    {
      transition
      {
        if(TestFwCc::back)
          goto start;
        if(state_time >= 2 * waitTime)
          goto kick;
      }
      action
      {
        TestFwCc::log += "w";
        TestFwCc::stateTime = state_time;
      }
    }

    state(kick)
    {
      transition
      {
        goto walk;
      }
      action
      {
        TestFwCc::log += "k";
        TestFwCc::stateTime = state_time;
      }
    }

    state(aborted)
    {
      transition
      {
        // Never reached while the common transition goes here.
        goto start;
      }
      action
      {
        TestFwCc::log += "a";
        TestFwCc::stateTime = state_time;
      }
    }

    state(gaveUp)
    {
      action
      {
        TestFwCc::log += "g";
        TestFwCc::stateTime = state_time;
      }
    }
  }
};
MAKE_CARD(TestFwCcOptionCard);

/** The initial state need not be the first one; no common transition. */
CARD(TestFwCcSecondInitialCard,
{,
});
class TestFwCcSecondInitialCard : public TestFwCcSecondInitialCardBase
{
  bool preconditions() const override { return false; }

  option
  {
    state(other)
    {
      action
      {
        TestFwCc::log += "o";
      }
    }

    initial_state(first)
    {
      transition
      {
        if(state_time > 0)
          goto other;
      }
      action
      {
        TestFwCc::log += "f";
      }
    }
  }
};
MAKE_CARD(TestFwCcSecondInitialCard);

namespace
{
  class CabslCardTest : public ::testing::Test
  {
  protected:
    Settings settings;
    Global::Scope global{settings, std::string(MCSDA_SOURCE_DIR) + "/Config"};
    Blackboard blackboard;
    Blackboard::Scope blackboardScope{blackboard};
    SkillRegistry skills{{}, "skills.cfg"};
    SkillRegistry::Scope skillScope{skills};
    CardRegistry cards;
    CardRegistry::Scope cardScope{cards};

    void SetUp() override { TestFwCc::clear(); }
    void TearDown() override { TestFwCc::clear(); }

    /** Plays the card in a frame at the given time; returns the letters its actions logged. */
    std::string play(unsigned time, const char* card = "TestFwCcOptionCard")
    {
      TestFwCc::log.clear();
      skills.preProcess(time);
      cards.preProcess(time);
      cards.getCard(card)->call();
      cards.postProcess();
      skills.postProcess();
      return TestFwCc::log;
    }

    /** A frame in which the card is not played. */
    void skip(unsigned time)
    {
      skills.preProcess(time);
      cards.preProcess(time);
      cards.postProcess();
      skills.postProcess();
    }

    /** The state of the card in the activation graph of the last frame. */
    std::string currentState(const char* card = "TestFwCcOptionCard") const
    {
      for(const CardActivation& activation : cards.activations)
        if(std::string(activation.card) == card)
          return activation.state ? activation.state : "<none>";
      return "<not played>";
    }
  };
}

TEST_F(CabslCardTest, StartsInTheInitialState)
{
  EXPECT_EQ(play(1000), ".s");
  EXPECT_EQ(currentState(), "start");
  EXPECT_EQ(TestFwCc::stateTime, 0);
  EXPECT_EQ(TestFwCc::optionTime, 0);
  ASSERT_EQ(cards.activations.size(), 1u);
  EXPECT_EQ(cards.activations[0].depth, 0);
}

TEST_F(CabslCardTest, TransitionAfterStateTime)
{
  EXPECT_EQ(play(1000), ".s");
  EXPECT_EQ(play(1050), ".s");
  EXPECT_EQ(TestFwCc::stateTime, 50);
  EXPECT_EQ(play(1099), ".s");
  EXPECT_EQ(TestFwCc::stateTime, 99);
  EXPECT_EQ(currentState(), "start");
  EXPECT_EQ(play(1100), ".w") << "the target's action runs in the frame of the transition";
  EXPECT_EQ(currentState(), "walk");
  EXPECT_EQ(TestFwCc::stateTime, 0) << "state_time restarts in the new state";
  EXPECT_EQ(TestFwCc::optionTime, 100);
  EXPECT_EQ(play(1150), ".w");
  EXPECT_EQ(TestFwCc::stateTime, 50);
}

TEST_F(CabslCardTest, GotoSkipsTheTargetsTransition)
{
  play(1000);
  play(1100);
  ASSERT_EQ(currentState(), "walk");
  EXPECT_EQ(play(1300), ".k") << "walk -> kick after 200 ms";
  EXPECT_EQ(currentState(), "kick");
  // kick's transition (goto walk) was not evaluated in the frame kick was entered; now it is.
  EXPECT_EQ(play(1310), ".w");
  EXPECT_EQ(currentState(), "walk");
  EXPECT_EQ(TestFwCc::stateTime, 0);
  // A backward goto (walk -> start) runs start's action only, start's transition is skipped
  // although its condition holds.
  TestFwCc::back = true;
  TestFwCc::walkNow = true;
  EXPECT_EQ(play(1320), ".s");
  EXPECT_EQ(currentState(), "start");
  TestFwCc::back = false;
  EXPECT_EQ(play(1330), ".w");
}

TEST_F(CabslCardTest, CommonTransitionPreempts)
{
  play(1000);
  TestFwCc::walkNow = true;
  TestFwCc::abort = true;
  EXPECT_EQ(play(1010), ".a") << "the common transition goes first; start's transition is not evaluated";
  EXPECT_EQ(currentState(), "aborted");
  EXPECT_EQ(TestFwCc::stateTime, 0);
  EXPECT_EQ(play(1020), ".a") << "aborted's own transition is not evaluated after the common transition";
  EXPECT_EQ(currentState(), "aborted");
  TestFwCc::abort = false;
  EXPECT_EQ(play(1030), ".s") << "now aborted's transition (goto start) runs";
}

TEST_F(CabslCardTest, GotoTheCurrentStateDoesNotRestartStateTime)
{
  play(1000);
  TestFwCc::abort = true;
  EXPECT_EQ(play(1010), ".a");
  EXPECT_EQ(TestFwCc::stateTime, 0);
  EXPECT_EQ(play(1060), ".a");
  EXPECT_EQ(TestFwCc::stateTime, 50) << "the common transition stays in aborted: state_time goes on (CABSL)";
  EXPECT_EQ(play(1110), ".a");
  EXPECT_EQ(TestFwCc::stateTime, 100);
}

TEST_F(CabslCardTest, OptionTime)
{
  EXPECT_EQ(play(5000), ".s");
  play(5100);
  EXPECT_EQ(currentState(), "walk");
  play(5300);
  EXPECT_EQ(currentState(), "kick");
  play(5400);
  EXPECT_EQ(TestFwCc::optionTime, 400) << "option_time counts from the start of the option, across states";
  EXPECT_EQ(play(5999), ".k") << "walk -> kick after 200 ms in walk";
  EXPECT_EQ(play(6000), ".g") << "giveUpTime reached";
  EXPECT_EQ(TestFwCc::optionTime, 1000);
  EXPECT_EQ(currentState(), "gaveUp");
}

TEST_F(CabslCardTest, ResetWhenNotPlayedInThePreviousFrame)
{
  play(1000);
  play(1100);
  ASSERT_EQ(currentState(), "walk");
  // Played in consecutive frames: the state is kept.
  EXPECT_EQ(play(1150), ".w");
  skip(1160);
  EXPECT_EQ(currentState(), "<not played>");
  EXPECT_EQ(play(1170), ".s") << "back in the initial state";
  EXPECT_EQ(currentState(), "start");
  EXPECT_EQ(TestFwCc::stateTime, 0);
  EXPECT_EQ(TestFwCc::optionTime, 0) << "option_time restarts";
  EXPECT_EQ(play(1269), ".s");
  EXPECT_EQ(TestFwCc::optionTime, 99);
  EXPECT_EQ(play(1270), ".w");

  // Also a gaveUp option starts over.
  play(2170);
  EXPECT_EQ(currentState(), "gaveUp");
  skip(2180);
  EXPECT_EQ(play(2190), ".s");
  EXPECT_EQ(TestFwCc::optionTime, 0);
}

TEST_F(CabslCardTest, InitialStateNeedNotBeFirst)
{
  EXPECT_EQ(play(100, "TestFwCcSecondInitialCard"), "f");
  EXPECT_EQ(currentState("TestFwCcSecondInitialCard"), "first");
  EXPECT_EQ(play(100, "TestFwCcSecondInitialCard"), "f") << "same time: state_time is 0";
  EXPECT_EQ(play(101, "TestFwCcSecondInitialCard"), "o") << "the goto jumps back to an earlier state";
  EXPECT_EQ(currentState("TestFwCcSecondInitialCard"), "other");
  EXPECT_EQ(play(102, "TestFwCcSecondInitialCard"), "o");
}

TEST_F(CabslCardTest, OptionCardIsDealtLikeAnyCard)
{
  DeckOfCards<CardRegistry> deck;
  deck.cards = {"TestFwCcSecondInitialCard", "TestFwCcOptionCard"};
  PriorityListDealer dealer;
  cards.preProcess(10);
  CardBase* card = dealer.deal(deck);
  EXPECT_STREQ(card->cardName, "TestFwCcOptionCard");
  card->call();
  cards.postProcess();
  EXPECT_EQ(TestFwCc::log, ".s");
}
