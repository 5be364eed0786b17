/**
 * @file DealerTest.cpp
 *
 * Cards (CARD / MAKE_CARD), the card registry, decks (DeckOfCards) and the priority-list dealer:
 * priority order, preemption by earlier cards, postconditions, sticky decks, reset() of cards
 * that were not played in the previous frame, the activation graph and the errors.
 * The test cards only DEFINE parameters and only USE representations of this file, so that every
 * card registry of the test program can create them. They must not REQUIRE anything: the
 * requirements of all cards become requirements of the BehaviorControl module, and other tests
 * of this program build the Default scenario's module graph, which has no provider for them.
 */

#include "Unit/Tools/FrameworkTestSupport.h"
#include "Tools/BehaviorControl/Framework/Card/Card.h"
#include "Tools/BehaviorControl/Framework/Card/Dealer.h"
#include "Tools/BehaviorControl/Framework/Skill/Skill.h"
#include "Tools/Global.h"
#include "Tools/Module/Blackboard.h"
#include "Tools/Settings.h"
#include <gtest/gtest.h>
#include <string>
#include <thread>
#include <vector>

using FrameworkTest::contains;
using FrameworkTest::errorOf;
using FrameworkTest::readCfg;
using FrameworkTest::startsWith;

STREAMABLE(TestFwDlInput,
{,
  (int)(0) level,
});

namespace TestFwDl
{
  /** What the test sets and what the cards record. */
  struct Control
  {
    bool pre = false;
    bool post = false;
    int executed = 0;
    int resets = 0;
    unsigned lastFrameTime = 0;
  };
  Control control[4];
  int framePre = 0; /**< Calls of TestFwDlHookedCard's preProcess() ... */
  int framePost = 0; /**< ... and postProcess(). */
  std::vector<std::string> log;
  DeckOfCards<CardRegistry> subDeck;

  void clear()
  {
    for(Control& c : control)
      c = Control();
    log.clear();
    subDeck.sticky = false;
    subDeck.cards.clear();
  }
}

/** Cards 0 to 3: pre- and postconditions set by the test. */
#define TEST_FW_DL_CONTROLLED_CARD(Name, index) \
  CARD(Name, \
  {, \
    DEFINES_PARAMETERS( \
    {, \
      (int)(index) id, \
    }), \
  }); \
  class Name : public Name##Base \
  { \
    bool preconditions() const override { return TestFwDl::control[id].pre; } \
    bool postconditions() const override { return TestFwDl::control[id].post; } \
    void execute() override \
    { \
      ++TestFwDl::control[id].executed; \
      TestFwDl::control[id].lastFrameTime = CardRegistry::theInstance->currentFrameTime; \
      TestFwDl::log.push_back(#Name); \
    } \
    void reset() override { ++TestFwDl::control[id].resets; } \
  }; \
  MAKE_CARD(Name)

TEST_FW_DL_CONTROLLED_CARD(TestFwDlCardA, 0);
TEST_FW_DL_CONTROLLED_CARD(TestFwDlCardB, 1);
TEST_FW_DL_CONTROLLED_CARD(TestFwDlCardC, 2);
TEST_FW_DL_CONTROLLED_CARD(TestFwDlCardD, 3);

/** Preconditions from a representation; default postconditions (!preconditions()). */
CARD(TestFwDlLevelCard,
{,
  USES(TestFwDlInput),
  DEFINES_PARAMETERS(
  {,
    (int)(3) minLevel,
  }),
});
class TestFwDlLevelCard : public TestFwDlLevelCardBase
{
  bool preconditions() const override { return theTestFwDlInput.level > minLevel; }
  void execute() override { TestFwDl::log.push_back("Level"); }
};
MAKE_CARD(TestFwDlLevelCard);

/** Always dealable. */
CARD(TestFwDlFallbackCard,
{,
  USES(TestFwDlInput),
});
class TestFwDlFallbackCard : public TestFwDlFallbackCardBase
{
  bool preconditions() const override { return true; }
  bool postconditions() const override { return true; }
  void execute() override { TestFwDl::log.push_back("Fallback"); }
};
MAKE_CARD(TestFwDlFallbackCard);

/** Deals from TestFwDl::subDeck and plays the card it gets. */
CARD(TestFwDlParentCard,
{,
});
class TestFwDlParentCard : public TestFwDlParentCardBase
{
  PriorityListDealer dealer;

  bool preconditions() const override { return true; }
  bool postconditions() const override { return true; }
  void execute() override
  {
    setState("dealing");
    TestFwDl::log.push_back("Parent");
    dealer.deal(TestFwDl::subDeck)->call();
  }
  void reset() override { dealer.reset(); }
};
MAKE_CARD(TestFwDlParentCard);

STREAMABLE(TestFwDlOther,
{,
  (int)(0) level,
});

/** Overrides the frame hooks (private virtual in CardBase): the registry calls them every frame. */
CARD(TestFwDlHookedCard,
{,
});
class TestFwDlHookedCard : public TestFwDlHookedCardBase
{
  void execute() override {}
  void preProcess() override { ++TestFwDl::framePre; }
  void postProcess() override { ++TestFwDl::framePost; }
};
MAKE_CARD(TestFwDlHookedCard);

/** REQUIRES and USES; not registered (no MAKE_CARD), see the file comment. */
CARD(TestFwDlRequiringCard,
{,
  REQUIRES(TestFwDlInput),
  USES(TestFwDlOther),
});
class TestFwDlRequiringCard : public TestFwDlRequiringCardBase
{
public:
  void execute() override {}
  int sum() const { return theTestFwDlInput.level + theTestFwDlOther.level; }
  const TestFwDlInput* input() const { return &theTestFwDlInput; }
};

/** Neither pre- nor postconditions overridden; not registered (no MAKE_CARD). */
CARD(TestFwDlDefaultsCard,
{,
});
class TestFwDlDefaultsCard : public TestFwDlDefaultsCardBase
{
public:
  void execute() override {}
  bool pre() const { return preconditions(); }
  bool post() const { return postconditions(); }
};

namespace
{
  class DealerTest : public ::testing::Test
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
    DeckOfCards<CardRegistry> deck;
    PriorityListDealer dealer;
    unsigned time = 1000;

    void SetUp() override { TestFwDl::clear(); }
    void TearDown() override { TestFwDl::clear(); }

    /** One frame: deals from the deck, plays the card and returns its name. */
    std::string frame()
    {
      time += 10;
      skills.preProcess(time);
      cards.preProcess(time);
      CardBase* card = dealer.deal(deck);
      card->call();
      cards.postProcess();
      skills.postProcess();
      return card->cardName;
    }

    void setDeck(const std::vector<std::string>& names, bool sticky = false)
    {
      deck.cards = names;
      deck.sticky = sticky;
    }

    TestFwDl::Control& a = TestFwDl::control[0];
    TestFwDl::Control& b = TestFwDl::control[1];
    TestFwDl::Control& c = TestFwDl::control[2];
    TestFwDl::Control& d = TestFwDl::control[3];
  };
}

TEST_F(DealerTest, EveryRegisteredCardIsCreated)
{
  for(const char* name : {"TestFwDlCardA", "TestFwDlCardB", "TestFwDlCardC", "TestFwDlCardD", "TestFwDlLevelCard", "TestFwDlFallbackCard", "TestFwDlParentCard"})
  {
    const CardBase* card = cards.getCard(name);
    ASSERT_NE(card, nullptr) << name;
    EXPECT_STREQ(card->cardName, name);
    EXPECT_TRUE(CardRegistry::isKnown(name)) << name;
    EXPECT_TRUE(contains(CardRegistry::listOfNames(), name)) << name;
  }
  EXPECT_EQ(cards.getCard("TestFwDlNoSuchCard"), nullptr);
  EXPECT_FALSE(CardRegistry::isKnown("TestFwDlNoSuchCard"));

  // Another registry has its own cards.
  CardRegistry other;
  EXPECT_NE(other.getCard("TestFwDlCardA"), nullptr);
  EXPECT_NE(other.getCard("TestFwDlCardA"), cards.getCard("TestFwDlCardA"));
}

TEST_F(DealerTest, CardInfoListsRequirements)
{
  std::vector<ModuleBase::Info> info;
  CardRegistry::collectInfo(info);
  int used = 0;
  for(const ModuleBase::Info& i : info)
  {
    if(std::string(i.representation) == "TestFwDlInput" && i.kind == ModuleBase::Info::used)
      ++used;
    EXPECT_FALSE(i.kind == ModuleBase::Info::required && std::string(i.representation).compare(0, 6, "TestFw") == 0)
      << "registered test cards must not require " << i.representation << " (see the file comment)";
  }
  EXPECT_EQ(used, 2) << "TestFwDlLevelCard and TestFwDlFallbackCard USE it";

  std::vector<ModuleBase::Info> requiring;
  TestFwDlRequiringCard::getCardInfo(requiring);
  ASSERT_EQ(requiring.size(), 2u);
  EXPECT_EQ(requiring[0].kind, ModuleBase::Info::required);
  EXPECT_STREQ(requiring[0].representation, "TestFwDlInput");
  EXPECT_EQ(requiring[1].kind, ModuleBase::Info::used);
  EXPECT_STREQ(requiring[1].representation, "TestFwDlOther");
}

TEST_F(DealerTest, RequiresAndUsesReferToTheCurrentBlackboard)
{
  TestFwDlRequiringCard card;
  blackboard.alloc<TestFwDlInput>("TestFwDlInput").level = 9;
  blackboard.alloc<TestFwDlOther>("TestFwDlOther").level = 4;
  EXPECT_EQ(card.sum(), 13);
  EXPECT_EQ(card.input(), &blackboard.alloc<TestFwDlInput>("TestFwDlInput"));
}

TEST_F(DealerTest, DefaultPreAndPostconditions)
{
  TestFwDlDefaultsCard card;
  EXPECT_FALSE(card.pre()) << "preconditions() is false unless overridden";
  EXPECT_TRUE(card.post()) << "postconditions() is !preconditions() unless overridden";
}

TEST_F(DealerTest, FirstCardWhosePreconditionsHoldInPriorityOrder)
{
  setDeck({"TestFwDlCardA", "TestFwDlCardB", "TestFwDlCardC"});
  b.pre = true;
  c.pre = true;
  EXPECT_EQ(frame(), "TestFwDlCardB");
  EXPECT_EQ(b.executed, 1);
  EXPECT_EQ(c.executed, 0);
  b.pre = false;
  b.post = true;
  EXPECT_EQ(frame(), "TestFwDlCardC");
  c.pre = false;
  c.post = true;
  a.pre = true;
  EXPECT_EQ(frame(), "TestFwDlCardA");
  EXPECT_EQ(TestFwDl::log, (std::vector<std::string>{"TestFwDlCardB", "TestFwDlCardC", "TestFwDlCardA"}));
}

TEST_F(DealerTest, EarlierCardPreemptsWhenNotSticky)
{
  setDeck({"TestFwDlCardA", "TestFwDlCardB", "TestFwDlCardC"});
  b.pre = true;
  b.post = false;
  EXPECT_EQ(frame(), "TestFwDlCardB");
  a.pre = true;
  EXPECT_EQ(frame(), "TestFwDlCardA") << "A's preconditions hold: it preempts B although B's postconditions are false";
}

TEST_F(DealerTest, LaterCardOnlyAfterThePostconditionsOfTheCurrentCard)
{
  setDeck({"TestFwDlCardA", "TestFwDlCardB", "TestFwDlCardC"});
  b.pre = true;
  EXPECT_EQ(frame(), "TestFwDlCardB");
  b.pre = false;
  b.post = false;
  c.pre = true;
  for(int i = 0; i < 3; ++i)
    EXPECT_EQ(frame(), "TestFwDlCardB") << "B keeps playing while its postconditions are false";
  b.post = true;
  EXPECT_EQ(frame(), "TestFwDlCardC");
  EXPECT_EQ(b.executed, 4);
}

TEST_F(DealerTest, CurrentCardWithTruePostconditionsStaysIfItsPreconditionsHold)
{
  setDeck({"TestFwDlCardA", "TestFwDlCardB", "TestFwDlCardC"});
  b.pre = true;
  b.post = true;
  c.pre = true;
  EXPECT_EQ(frame(), "TestFwDlCardB");
  EXPECT_EQ(frame(), "TestFwDlCardB");
}

TEST_F(DealerTest, StickyKeepsTheCurrentCardUntilItsPostconditions)
{
  setDeck({"TestFwDlCardA", "TestFwDlCardB", "TestFwDlCardC"}, true);
  b.pre = true;
  EXPECT_EQ(frame(), "TestFwDlCardB");
  a.pre = true;
  for(int i = 0; i < 3; ++i)
    EXPECT_EQ(frame(), "TestFwDlCardB") << "sticky: A must not preempt";
  b.post = true;
  EXPECT_EQ(frame(), "TestFwDlCardA");
  EXPECT_EQ(a.executed, 1);
  // A is now sticky itself.
  a.pre = false;
  a.post = false;
  b.post = false;
  EXPECT_EQ(frame(), "TestFwDlCardA");
}

TEST_F(DealerTest, StickyDeckIgnoresAPreviousCardNotInTheDeck)
{
  setDeck({"TestFwDlCardA", "TestFwDlCardB"});
  a.pre = true;
  EXPECT_EQ(frame(), "TestFwDlCardA");
  setDeck({"TestFwDlCardC", "TestFwDlCardD"}, true);
  a.post = false;
  d.pre = true;
  EXPECT_EQ(frame(), "TestFwDlCardD");
}

TEST_F(DealerTest, DealerResetForgetsThePreviousCard)
{
  setDeck({"TestFwDlCardA", "TestFwDlCardB", "TestFwDlCardC"}, true);
  b.pre = true;
  EXPECT_EQ(frame(), "TestFwDlCardB");
  b.pre = false;
  b.post = false;
  c.pre = true;
  EXPECT_EQ(frame(), "TestFwDlCardB");
  dealer.reset();
  EXPECT_EQ(frame(), "TestFwDlCardC");
}

TEST_F(DealerTest, ResetIsCalledWhenNotPlayedInThePreviousFrame)
{
  setDeck({"TestFwDlCardA", "TestFwDlCardB"});
  b.pre = true;
  EXPECT_EQ(frame(), "TestFwDlCardB");
  EXPECT_EQ(b.resets, 1) << "first time played";
  EXPECT_EQ(frame(), "TestFwDlCardB");
  EXPECT_EQ(frame(), "TestFwDlCardB");
  EXPECT_EQ(b.resets, 1) << "played in every frame: no reset";
  a.pre = true;
  EXPECT_EQ(frame(), "TestFwDlCardA");
  a.pre = false;
  a.post = true;
  EXPECT_EQ(frame(), "TestFwDlCardB");
  EXPECT_EQ(b.resets, 2) << "not played in the previous frame";
  EXPECT_EQ(a.resets, 1);
  EXPECT_EQ(b.executed, 4);

  // A frame in which no card is played at all also counts.
  time += 10;
  cards.preProcess(time);
  cards.postProcess();
  EXPECT_EQ(frame(), "TestFwDlCardB");
  EXPECT_EQ(b.resets, 3);
}

TEST_F(DealerTest, CallingTwiceInOneFrameDoesNotReset)
{
  cards.preProcess(10);
  CardBase* card = cards.getCard("TestFwDlCardC");
  card->call();
  card->call();
  EXPECT_EQ(c.resets, 1);
  EXPECT_EQ(c.executed, 2);
  EXPECT_EQ(c.lastFrameTime, 10u);
  cards.postProcess();
}

TEST_F(DealerTest, NothingDealableThrows)
{
  setDeck({"TestFwDlCardA", "TestFwDlCardB"});
  const std::string message = errorOf<std::logic_error>([&] { frame(); });
  EXPECT_EQ(message, "no card of the deck [TestFwDlCardA, TestFwDlCardB] can be dealt");
  setDeck({});
  EXPECT_THROW(frame(), std::logic_error);
}

TEST_F(DealerTest, PreconditionsFromTheBlackboard)
{
  setDeck({"TestFwDlLevelCard", "TestFwDlFallbackCard"});
  TestFwDlInput& input = blackboard.alloc<TestFwDlInput>("TestFwDlInput");
  EXPECT_EQ(frame(), "TestFwDlFallbackCard");
  input.level = 4;
  EXPECT_EQ(frame(), "TestFwDlLevelCard");
  EXPECT_EQ(frame(), "TestFwDlLevelCard");
  input.level = 3;
  EXPECT_EQ(frame(), "TestFwDlFallbackCard") << "default postconditions: !preconditions()";
}

TEST_F(DealerTest, ActivationGraphOfNestedCards)
{
  setDeck({"TestFwDlParentCard"});
  TestFwDl::subDeck.cards = {"TestFwDlCardA", "TestFwDlCardB"};
  b.pre = true;
  EXPECT_EQ(frame(), "TestFwDlParentCard");
  ASSERT_EQ(cards.activations.size(), 2u);
  EXPECT_STREQ(cards.activations[0].card, "TestFwDlParentCard");
  EXPECT_EQ(cards.activations[0].depth, 0);
  EXPECT_STREQ(cards.activations[0].state, "dealing");
  EXPECT_STREQ(cards.activations[1].card, "TestFwDlCardB");
  EXPECT_EQ(cards.activations[1].depth, 1);
  EXPECT_EQ(cards.activations[1].state, nullptr);
  EXPECT_EQ(TestFwDl::log, (std::vector<std::string>{"Parent", "TestFwDlCardB"}));
  EXPECT_EQ(b.lastFrameTime, time);

  // The activations are those of the current frame only.
  b.pre = false;
  b.post = true;
  a.pre = true;
  frame();
  ASSERT_EQ(cards.activations.size(), 2u);
  EXPECT_STREQ(cards.activations[1].card, "TestFwDlCardA");
}

TEST_F(DealerTest, ParentResetResetsItsDealer)
{
  setDeck({"TestFwDlParentCard"});
  TestFwDl::subDeck.cards = {"TestFwDlCardA", "TestFwDlCardB"};
  TestFwDl::subDeck.sticky = true;
  a.pre = true;
  frame();
  EXPECT_EQ(TestFwDl::log.back(), "TestFwDlCardA");
  a.pre = false;
  a.post = false;
  b.pre = true;
  frame();
  EXPECT_EQ(TestFwDl::log.back(), "TestFwDlCardA") << "sticky sub-deck";
  // A frame without the parent: its reset() forgets the sub-dealer's card.
  time += 10;
  cards.preProcess(time);
  cards.postProcess();
  frame();
  EXPECT_EQ(TestFwDl::log.back(), "TestFwDlCardB");
}

TEST_F(DealerTest, DeckIndexingAndContains)
{
  setDeck({"TestFwDlCardA", "TestFwDlCardC"});
  EXPECT_EQ(deck[0], cards.getCard("TestFwDlCardA"));
  EXPECT_EQ(deck[1], cards.getCard("TestFwDlCardC"));
  EXPECT_TRUE(deck.contains(cards.getCard("TestFwDlCardC")));
  EXPECT_FALSE(deck.contains(cards.getCard("TestFwDlCardB")));
  setDeck({"TestFwDlNoSuchCard"});
  EXPECT_EQ(errorOf<std::logic_error>([&] { deck[0]; }), "card 'TestFwDlNoSuchCard' does not exist");
}

TEST_F(DealerTest, DeckFollowsNamesChangedInPlace)
{
  // The deck caches the looked-up cards; a name written over in place (same length, same buffer) must not keep the old card.
  setDeck({"TestFwDlCardA", "TestFwDlCardB"});
  EXPECT_EQ(deck[0], cards.getCard("TestFwDlCardA"));
  EXPECT_EQ(deck[1], cards.getCard("TestFwDlCardB"));
  deck.cards[0].back() = 'D';
  deck.cards[1] = "TestFwDlCardC";
  EXPECT_EQ(deck[0], cards.getCard("TestFwDlCardD"));
  EXPECT_EQ(deck[1], cards.getCard("TestFwDlCardC"));
  d.pre = true;
  EXPECT_EQ(frame(), "TestFwDlCardD");
}

TEST_F(DealerTest, OverriddenFrameHooksAreCalledEveryFrameAlsoInACopiedRegistry)
{
  TestFwDl::framePre = TestFwDl::framePost = 0;
  setDeck({"TestFwDlFallbackCard"});
  frame();
  frame();
  EXPECT_EQ(TestFwDl::framePre, 2);
  EXPECT_EQ(TestFwDl::framePost, 2);
  CardRegistry copy(cards);
  copy.preProcess(2000);
  copy.postProcess();
  EXPECT_EQ(TestFwDl::framePre, 3);
  EXPECT_EQ(TestFwDl::framePost, 3);
}

TEST_F(DealerTest, DeckIsReadFromCfg)
{
  STREAMABLE(Decks,
  {,
    (DeckOfCards<CardRegistry>) normalPlay,
    (DeckOfCards<CardRegistry>) ownKickoff,
  });
  Decks decks;
  readCfg("normalPlay = {\n  sticky = false;\n  cards = [\n    TestFwDlCardB,\n    TestFwDlCardA,\n  ];\n};\nownKickoff = {sticky = true; cards = [TestFwDlCardC];};\n",
    decks, "gameplayCard.cfg");
  EXPECT_FALSE(decks.normalPlay.sticky);
  EXPECT_EQ(decks.normalPlay.cards, (std::vector<std::string>{"TestFwDlCardB", "TestFwDlCardA"}));
  EXPECT_TRUE(decks.ownKickoff.sticky);
  EXPECT_EQ(decks.ownKickoff[0], cards.getCard("TestFwDlCardC"));
  const std::string text = FrameworkTest::writeCfg(decks);
  EXPECT_TRUE(contains(text, "normalPlay = {\n  sticky = false;\n  cards = [TestFwDlCardB, TestFwDlCardA];\n};\n")) << text;
}

TEST_F(DealerTest, UnknownCardNameInADeckIsAConfigError)
{
  STREAMABLE(Decks,
  {,
    (DeckOfCards<CardRegistry>) normalPlay,
  });
  Decks decks;
  const std::string message = errorOf<ConfigError>([&] {
    readCfg("normalPlay = {\n  sticky = false;\n  cards = [TestFwDlCardA, TestFwDlMisspelledCard];\n};\n", decks, "gameplayCard.cfg");
  });
  EXPECT_TRUE(startsWith(message, "gameplayCard.cfg:1: attribute 'normalPlay': unknown card 'TestFwDlMisspelledCard' (known cards: ")) << message;
  EXPECT_TRUE(contains(message, "TestFwDlCardA")) << message;
  EXPECT_TRUE(contains(message, "TestFwDlParentCard")) << message;

  const std::string malformed = errorOf<ConfigError>([&] { readCfg("normalPlay = {sticky = maybe; cards = TestFwDlCardA;};\n", decks, "gameplayCard.cfg"); });
  EXPECT_TRUE(contains(malformed, "gameplayCard.cfg:1: attribute 'normalPlay.sticky': 'maybe' is not a bool")) << malformed;
  EXPECT_TRUE(contains(malformed, "gameplayCard.cfg:1: attribute 'normalPlay.cards': expected an array [...], found a value")) << malformed;
}

TEST_F(DealerTest, RegistriesArePerThread)
{
  EXPECT_EQ(CardRegistry::theInstance, &cards);
  CardRegistry* seenOnOtherThread = &cards;
  std::thread thread([&] { seenOnOtherThread = CardRegistry::theInstance; });
  thread.join();
  EXPECT_EQ(seenOnOtherThread, nullptr);
  {
    CardRegistry other;
    CardRegistry::Scope scope(other);
    EXPECT_EQ(CardRegistry::theInstance, &other);
    setDeck({"TestFwDlCardA"});
    EXPECT_EQ(deck[0], other.getCard("TestFwDlCardA")) << "a deck resolves names in the current registry";
  }
  EXPECT_EQ(CardRegistry::theInstance, &cards);
}
