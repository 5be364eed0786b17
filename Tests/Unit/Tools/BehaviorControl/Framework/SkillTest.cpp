/**
 * @file SkillTest.cpp
 *
 * Skills: SKILL_INTERFACE without and with parameters (defaults), SKILL_IMPLEMENTATION
 * implementing two interfaces, MODIFIES writing a representation on the blackboard, CALLS
 * between skills and from cards, isDone()/isAborted(), reset(p) when the skill was not executed
 * in the previous frame, checkImplemented(), and the choice between two implementations of one
 * interface (skills.cfg) with its errors.
 * The second implementation of TestFwSkChoice is registered only inside the tests that need it,
 * so that every other skill registry of the test program sees one implementation only.
 * Registered implementations and cards only USE representations: whatever they REQUIRE becomes a
 * requirement of the BehaviorControl module, and other tests of this program build the Default
 * scenario's module graph, which has no provider for the test representations.
 */

#include "Unit/Tools/FrameworkTestSupport.h"
#include "Tools/BehaviorControl/Framework/Card/Card.h"
#include "Tools/BehaviorControl/Framework/Card/Dealer.h"
#include "Tools/BehaviorControl/Framework/Skill/Skill.h"
#include "Tools/Global.h"
#include "Tools/Math/Pose2f.h"
#include "Tools/Module/Blackboard.h"
#include "Tools/Settings.h"
#include <gtest/gtest.h>
#include <algorithm>
#include <cctype>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

using FrameworkTest::contains;
using FrameworkTest::errorOf;
using FrameworkTest::readCfg;

STREAMABLE(TestFwSkMotionRequest,
{
  ENUM(TestFwSkMotion,
  {,
    none,
    stand,
    walk,
    kick,
  }),

  (TestFwSkMotion)(none) motion,
  (Pose2f) speed,
  (float)(0.f) x,
  (std::string) said,
  (int)(0) choice,
});

STREAMABLE(TestFwSkInput,
{,
  (bool)(false) aborted,
  (bool)(false) ballSeen,
});

namespace Skills
{
  SKILL_INTERFACE(TestFwSkStop);
  SKILL_INTERFACE(TestFwSkWalk, (const Pose2f&) speed, (float)(1.f) x);
  SKILL_INTERFACE(TestFwSkSay, (const std::string&) text, (int)(1) repeat, (bool)(false) loud);
  SKILL_INTERFACE(TestFwSkKick, (Angle) direction, (float)(100.f) power);
  SKILL_INTERFACE(TestFwSkUnimplemented, (int) value);
  SKILL_INTERFACE(TestFwSkChoice, (int)(0) value);
}

namespace TestFwSk
{
  struct Counts
  {
    int walkResets = 0;
    float walkResetX = 0.f;
    int walkPre = 0;
    int walkPost = 0;
    int framePre = 0;
    int framePost = 0;
    int kickResets = 0;
  };
  Counts counts;
}

SKILL_IMPLEMENTATION(TestFwSkWalkImpl,
{,
  IMPLEMENTS(TestFwSkWalk),
  IMPLEMENTS(TestFwSkStop),
  USES(TestFwSkInput),
  MODIFIES(TestFwSkMotionRequest),
  DEFINES_PARAMETERS(
  {,
    (float)(2.f) factor,
  }),
});
class TestFwSkWalkImpl : public TestFwSkWalkImplBase
{
  void execute(const TestFwSkWalk& p) override
  {
    theTestFwSkMotionRequest.motion = TestFwSkMotionRequest::walk;
    theTestFwSkMotionRequest.speed = p.speed;
    theTestFwSkMotionRequest.x = p.x * factor;
  }
  bool isDone(const TestFwSkWalk& p) const override { return p.speed.translation.x() >= 100.f; }
  bool isAborted(const TestFwSkWalk&) const override { return theTestFwSkInput.aborted; }
  void reset(const TestFwSkWalk& p) override
  {
    ++TestFwSk::counts.walkResets;
    TestFwSk::counts.walkResetX = p.x;
  }
  void preProcess(const TestFwSkWalk&) override { ++TestFwSk::counts.walkPre; }
  void postProcess(const TestFwSkWalk&) override { ++TestFwSk::counts.walkPost; }

  void execute(const TestFwSkStop&) override
  {
    theTestFwSkMotionRequest.motion = TestFwSkMotionRequest::stand;
    theTestFwSkMotionRequest.speed = Pose2f();
  }

  void preProcess() override { ++TestFwSk::counts.framePre; }
  void postProcess() override { ++TestFwSk::counts.framePost; }
};
MAKE_SKILL_IMPLEMENTATION(TestFwSkWalkImpl);

SKILL_IMPLEMENTATION(TestFwSkSayImpl,
{,
  IMPLEMENTS(TestFwSkSay),
  MODIFIES(TestFwSkMotionRequest),
});
class TestFwSkSayImpl : public TestFwSkSayImplBase
{
  void execute(const TestFwSkSay& p) override
  {
    std::string text;
    for(int i = 0; i < p.repeat; ++i)
      text += p.text;
    if(p.loud)
      std::transform(text.begin(), text.end(), text.begin(), [](char c) { return static_cast<char>(std::toupper(static_cast<unsigned char>(c))); });
    theTestFwSkMotionRequest.said = text;
  }
};
MAKE_SKILL_IMPLEMENTATION(TestFwSkSayImpl);

SKILL_IMPLEMENTATION(TestFwSkKickImpl,
{,
  IMPLEMENTS(TestFwSkKick),
  CALLS(TestFwSkWalk),
  CALLS(TestFwSkSay),
  MODIFIES(TestFwSkMotionRequest),
});
class TestFwSkKickImpl : public TestFwSkKickImplBase
{
  void execute(const TestFwSkKick& p) override
  {
    theTestFwSkWalkSkill(Pose2f(p.direction, p.power, 0.f), 0.5f);
    theTestFwSkSaySkill("kick", 2);
    theTestFwSkMotionRequest.motion = TestFwSkMotionRequest::kick;
  }
  bool isDone(const TestFwSkKick&) const override { return theTestFwSkWalkSkill.isDone(); }
  bool isAborted(const TestFwSkKick&) const override { return theTestFwSkWalkSkill.isAborted(); }
  void reset(const TestFwSkKick&) override { ++TestFwSk::counts.kickResets; }
};
MAKE_SKILL_IMPLEMENTATION(TestFwSkKickImpl);

SKILL_IMPLEMENTATION(TestFwSkChoiceA,
{,
  IMPLEMENTS(TestFwSkChoice),
  MODIFIES(TestFwSkMotionRequest),
});
class TestFwSkChoiceA : public TestFwSkChoiceABase
{
  void execute(const TestFwSkChoice& p) override { theTestFwSkMotionRequest.choice = 100 + p.value; }
};
MAKE_SKILL_IMPLEMENTATION(TestFwSkChoiceA);

/** Registered only while a ScopedChoiceB exists. */
SKILL_IMPLEMENTATION(TestFwSkChoiceB,
{,
  IMPLEMENTS(TestFwSkChoice),
  REQUIRES(TestFwSkInput),
  MODIFIES(TestFwSkMotionRequest),
});
class TestFwSkChoiceB : public TestFwSkChoiceBBase
{
  void execute(const TestFwSkChoice& p) override { theTestFwSkMotionRequest.choice = 200 + p.value; }
};

/** A card that kicks when the ball is seen. */
CARD(TestFwSkKickCard,
{,
  CALLS(TestFwSkKick),
  USES(TestFwSkInput),
});
class TestFwSkKickCard : public TestFwSkKickCardBase
{
  bool preconditions() const override { return theTestFwSkInput.ballSeen; }
  bool postconditions() const override { return !theTestFwSkInput.ballSeen; }
  void execute() override { theTestFwSkKickSkill(30_deg); }
};
MAKE_CARD(TestFwSkKickCard);

CARD(TestFwSkStandCard,
{,
  CALLS(TestFwSkStop),
  CALLS(TestFwSkSay),
});
class TestFwSkStandCard : public TestFwSkStandCardBase
{
  bool preconditions() const override { return true; }
  void execute() override
  {
    theTestFwSkStopSkill();
    theTestFwSkSaySkill("stand", 1, true);
  }
};
MAKE_CARD(TestFwSkStandCard);

namespace
{
  /** Registers TestFwSkChoiceB for its lifetime. */
  class ScopedChoiceB
  {
  public:
    ScopedChoiceB() { SkillImplementationDescriptor::all().push_back(&descriptor); }
    ~ScopedChoiceB()
    {
      auto& all = SkillImplementationDescriptor::all();
      all.erase(std::remove(all.begin(), all.end(), &descriptor), all.end());
    }
    ScopedChoiceB(const ScopedChoiceB&) = delete;
    ScopedChoiceB& operator=(const ScopedChoiceB&) = delete;

  private:
    SkillImplementationDescriptor descriptor{"TestFwSkChoiceB", []() -> SkillImplementationBase* { return new TestFwSkChoiceB; },
      [](const SkillImplementationBase& other) -> SkillImplementationBase* { return new TestFwSkChoiceB(static_cast<const TestFwSkChoiceB&>(other)); }, &TestFwSkChoiceB::getSkillInfo, &TestFwSkChoiceB::getImplements};
  };

  STREAMABLE(TestFwSkImplementationChoice,
  {,
    (std::string) skill,
    (std::string) implementation,
  });

  STREAMABLE(TestFwSkSkillsCfg,
  {,
    (std::vector<TestFwSkImplementationChoice>) skillImplementations,
  });

  /** The map that SkillRegistry expects, from skills.cfg text. */
  std::map<std::string, std::string> readSkillsCfg(const std::string& text)
  {
    TestFwSkSkillsCfg cfg;
    readCfg(text, cfg, "skills.cfg");
    std::map<std::string, std::string> chosen;
    for(const TestFwSkImplementationChoice& entry : cfg.skillImplementations)
      chosen[entry.skill] = entry.implementation;
    return chosen;
  }

  class SkillTest : public ::testing::Test
  {
  protected:
    Settings settings;
    Global::Scope global{settings, std::string(MCSDA_SOURCE_DIR) + "/Config"};
    Blackboard blackboard;
    Blackboard::Scope blackboardScope{blackboard};
    SkillRegistry skills{{}, "skills.cfg"};
    SkillRegistry::Scope skillScope{skills};
    unsigned time = 0;

    void SetUp() override { TestFwSk::counts = TestFwSk::Counts(); }

    TestFwSkMotionRequest& motionRequest() { return blackboard.alloc<TestFwSkMotionRequest>("TestFwSkMotionRequest"); }
    TestFwSkInput& input() { return blackboard.alloc<TestFwSkInput>("TestFwSkInput"); }

    void beginFrame()
    {
      time += 10;
      skills.preProcess(time);
    }
    void endFrame() { skills.postProcess(); }

    Skills::TestFwSkWalkSkill& walk() { return skills.getSkill<Skills::TestFwSkWalkSkill>("TestFwSkWalk"); }
    Skills::TestFwSkKickSkill& kick() { return skills.getSkill<Skills::TestFwSkKickSkill>("TestFwSkKick"); }
  };
}

TEST_F(SkillTest, InterfaceTypes)
{
  static_assert(std::is_empty_v<Skills::TestFwSkStop>);
  static_assert(std::is_same_v<decltype(Skills::TestFwSkWalk::speed), Pose2f>, "const and reference are stripped");
  static_assert(std::is_same_v<decltype(Skills::TestFwSkWalk::x), float>);
  static_assert(std::is_same_v<decltype(Skills::TestFwSkSay::text), std::string>);
  static_assert(std::is_same_v<decltype(Skills::TestFwSkKick::direction), Angle>);
  static_assert(std::is_base_of_v<SkillInterfaceOf<Skills::TestFwSkWalk>, Skills::TestFwSkWalkSkill>);
  static_assert(std::is_base_of_v<SkillImplementationOf<Skills::TestFwSkWalk>, TestFwSkWalkImpl>);
  static_assert(std::is_base_of_v<SkillImplementationOf<Skills::TestFwSkStop>, TestFwSkWalkImpl>);
  static_assert(std::is_base_of_v<TestFwSkWalkImplSkill::Parameters, TestFwSkWalkImpl>);
  Skills::TestFwSkWalkSkill& skill = walk();
  EXPECT_EQ(skill.skillName, "TestFwSkWalk");
  EXPECT_TRUE(skill.hasImplementation());
  EXPECT_EQ(&skill, &walk()) << "one interface object per registry";
}

TEST_F(SkillTest, ImplementsTwoInterfaces)
{
  const SkillImplementationDescriptor* descriptor = nullptr;
  for(const SkillImplementationDescriptor* d : SkillImplementationDescriptor::all())
    if(std::string(d->name) == "TestFwSkWalkImpl")
      descriptor = d;
  ASSERT_NE(descriptor, nullptr);
  std::vector<SkillImplementsEntry> implemented;
  descriptor->getImplements(implemented);
  ASSERT_EQ(implemented.size(), 2u);
  EXPECT_STREQ(implemented[0].skill, "TestFwSkWalk");
  EXPECT_STREQ(implemented[1].skill, "TestFwSkStop");
  std::vector<ModuleBase::Info> info;
  descriptor->getInfo(info);
  ASSERT_EQ(info.size(), 2u);
  EXPECT_EQ(info[0].kind, ModuleBase::Info::used);
  EXPECT_STREQ(info[0].representation, "TestFwSkInput");
  EXPECT_EQ(info[1].kind, ModuleBase::Info::modified);
  EXPECT_STREQ(info[1].representation, "TestFwSkMotionRequest");

  beginFrame();
  walk()(Pose2f(0.f, 50.f, 0.f));
  EXPECT_EQ(motionRequest().motion, TestFwSkMotionRequest::walk);
  skills.getSkill<Skills::TestFwSkStopSkill>("TestFwSkStop")();
  EXPECT_EQ(motionRequest().motion, TestFwSkMotionRequest::stand);
  EXPECT_EQ(motionRequest().speed.translation, Vector2f::Zero());
  endFrame();
}

TEST_F(SkillTest, ImplementationInfo)
{
  std::vector<ModuleBase::Info> info;
  TestFwSkChoiceB::getSkillInfo(info);
  ASSERT_EQ(info.size(), 2u);
  EXPECT_EQ(info[0].kind, ModuleBase::Info::required);
  EXPECT_STREQ(info[0].representation, "TestFwSkInput");
  EXPECT_EQ(info[1].kind, ModuleBase::Info::modified);

  std::vector<ModuleBase::Info> all;
  SkillRegistry::collectInfo(all);
  for(const ModuleBase::Info& i : all)
    EXPECT_FALSE(i.kind == ModuleBase::Info::required && std::string(i.representation).compare(0, 6, "TestFw") == 0)
      << "registered test skills must not require " << i.representation << " (see the file comment)";
  {
    ScopedChoiceB registration;
    std::vector<ModuleBase::Info> withB;
    SkillRegistry::collectInfo(withB);
    EXPECT_EQ(withB.size(), all.size() + 2);
  }
}

TEST_F(SkillTest, ParametersAndDefaults)
{
  beginFrame();
  walk()(Pose2f(10_deg, 20.f, -30.f));
  EXPECT_FLOAT_EQ(motionRequest().speed.rotation, 10_deg);
  EXPECT_EQ(motionRequest().speed.translation, Vector2f(20.f, -30.f));
  EXPECT_FLOAT_EQ(motionRequest().x, 2.f) << "x defaults to 1, times the parameter factor 2";
  walk()(Pose2f(), 3.f);
  EXPECT_FLOAT_EQ(motionRequest().x, 6.f);

  Skills::TestFwSkSaySkill& say = skills.getSkill<Skills::TestFwSkSaySkill>("TestFwSkSay");
  say("ab");
  EXPECT_EQ(motionRequest().said, "ab");
  say("ab", 3);
  EXPECT_EQ(motionRequest().said, "ababab");
  say("ab", 2, true);
  EXPECT_EQ(motionRequest().said, "ABAB");
  endFrame();
}

TEST_F(SkillTest, ModifiesWritesTheRepresentationOnTheCurrentBlackboard)
{
  beginFrame();
  walk()(Pose2f(0.f, 1.f, 2.f));
  endFrame();
  ASSERT_TRUE(blackboard.exists("TestFwSkMotionRequest"));
  const auto& request = static_cast<const TestFwSkMotionRequest&>(blackboard["TestFwSkMotionRequest"]);
  EXPECT_EQ(request.motion, TestFwSkMotionRequest::walk);
  EXPECT_EQ(request.speed.translation, Vector2f(1.f, 2.f));

  // Another robot's registry writes to its own blackboard.
  Blackboard other;
  {
    Blackboard::Scope scope(other);
    SkillRegistry otherSkills({}, "skills.cfg");
    SkillRegistry::Scope skillScope(otherSkills);
    otherSkills.preProcess(10);
    otherSkills.getSkill<Skills::TestFwSkStopSkill>("TestFwSkStop")();
    otherSkills.postProcess();
  }
  EXPECT_EQ(static_cast<const TestFwSkMotionRequest&>(other["TestFwSkMotionRequest"]).motion, TestFwSkMotionRequest::stand);
  EXPECT_EQ(request.motion, TestFwSkMotionRequest::walk);
}

TEST_F(SkillTest, CallsBetweenSkills)
{
  beginFrame();
  kick()(45_deg);
  endFrame();
  EXPECT_EQ(motionRequest().motion, TestFwSkMotionRequest::kick);
  EXPECT_FLOAT_EQ(motionRequest().speed.rotation, 45_deg);
  EXPECT_EQ(motionRequest().speed.translation, Vector2f(100.f, 0.f));
  EXPECT_FLOAT_EQ(motionRequest().x, 1.f);
  EXPECT_EQ(motionRequest().said, "kickkick");
}

TEST_F(SkillTest, IsDoneAndIsAborted)
{
  EXPECT_FALSE(walk().isDone()) << "never called";
  EXPECT_FALSE(walk().isAborted());
  EXPECT_FALSE(kick().isDone());
  beginFrame();
  walk()(Pose2f(0.f, 50.f, 0.f));
  EXPECT_FALSE(walk().isDone());
  walk()(Pose2f(0.f, 150.f, 0.f));
  EXPECT_TRUE(walk().isDone()) << "isDone() asks the implementation with the last parameters";
  EXPECT_FALSE(walk().isAborted());
  input().aborted = true;
  EXPECT_TRUE(walk().isAborted());
  input().aborted = false;
  endFrame();

  beginFrame();
  kick()(0.f, 50.f);
  EXPECT_FALSE(kick().isDone());
  kick()(0.f);
  EXPECT_TRUE(kick().isDone()) << "forwarded from the walk skill it called";
  input().aborted = true;
  EXPECT_TRUE(kick().isAborted());
  endFrame();

  // A skill without isDone()/isAborted() overrides.
  Skills::TestFwSkSaySkill& say = skills.getSkill<Skills::TestFwSkSaySkill>("TestFwSkSay");
  EXPECT_FALSE(say.isDone());
  EXPECT_FALSE(say.isAborted());
}

TEST_F(SkillTest, ResetWhenNotExecutedInThePreviousFrame)
{
  beginFrame();
  walk()(Pose2f(), 4.f);
  EXPECT_EQ(TestFwSk::counts.walkResets, 1);
  EXPECT_FLOAT_EQ(TestFwSk::counts.walkResetX, 4.f) << "reset() gets the parameters of the call";
  walk()(Pose2f(), 5.f);
  EXPECT_EQ(TestFwSk::counts.walkResets, 1) << "second call in the same frame";
  endFrame();
  beginFrame();
  walk()(Pose2f(), 6.f);
  EXPECT_EQ(TestFwSk::counts.walkResets, 1) << "executed in the previous frame";
  endFrame();
  beginFrame();
  endFrame();
  beginFrame();
  walk()(Pose2f(), 7.f);
  EXPECT_EQ(TestFwSk::counts.walkResets, 2);
  EXPECT_FLOAT_EQ(TestFwSk::counts.walkResetX, 7.f);
  endFrame();
  EXPECT_EQ(TestFwSk::counts.walkPre, 4);
  EXPECT_EQ(TestFwSk::counts.walkPost, 4);

  // Skills called by skills: the inner one is executed whenever the outer one is.
  beginFrame();
  kick()(0.f);
  endFrame();
  beginFrame();
  kick()(0.f);
  endFrame();
  EXPECT_EQ(TestFwSk::counts.kickResets, 1);
  EXPECT_EQ(TestFwSk::counts.walkResets, 2) << "walk was executed in the previous frame";
}

TEST_F(SkillTest, FramePreAndPostProcess)
{
  const int pre = TestFwSk::counts.framePre;
  beginFrame();
  endFrame();
  beginFrame();
  endFrame();
  EXPECT_EQ(TestFwSk::counts.framePre - pre, 2);
  EXPECT_EQ(TestFwSk::counts.framePost, 2);
  EXPECT_EQ(skills.frame, 2u);
  EXPECT_EQ(skills.currentFrameTime, 20u);
}

TEST_F(SkillTest, CheckImplementedNamesTheUnimplementedSkill)
{
  SkillRegistry own({}, "skills.cfg");
  SkillRegistry::Scope scope(own);
  const std::string before = errorOf<std::runtime_error>([&] { own.checkImplemented(); });
  EXPECT_FALSE(contains(before, "TestFwSk")) << before;
  Skills::TestFwSkUnimplementedSkill& skill = own.getSkill<Skills::TestFwSkUnimplementedSkill>("TestFwSkUnimplemented");
  EXPECT_FALSE(skill.hasImplementation());
  const std::string message = errorOf<std::runtime_error>([&] { own.checkImplemented(); });
  EXPECT_TRUE(contains(message, "skills called but not implemented: ")) << message;
  EXPECT_TRUE(contains(message, "TestFwSkUnimplemented")) << message;
  EXPECT_FALSE(contains(message, "TestFwSkWalk")) << message;
  EXPECT_FALSE(skill.isDone());

  // Calling it is an error, not a crash.
  own.preProcess(10);
  const std::string call = errorOf<std::logic_error>([&] { skill(3); });
  EXPECT_TRUE(contains(call, "TestFwSkUnimplemented")) << call;
  own.postProcess();
}

TEST_F(SkillTest, SkillUsedWithTwoTypes)
{
  walk();
  const std::string message = errorOf<std::logic_error>([&] { skills.getSkill<Skills::TestFwSkSaySkill>("TestFwSkWalk"); });
  EXPECT_EQ(message, "skill 'TestFwSkWalk' is used with two different types");
}

TEST_F(SkillTest, CardsCallSkills)
{
  CardRegistry cards;
  CardRegistry::Scope cardScope(cards);
  DeckOfCards<CardRegistry> deck;
  deck.cards = {"TestFwSkKickCard", "TestFwSkStandCard"};
  PriorityListDealer dealer;
  auto frame = [&] {
    beginFrame();
    cards.preProcess(time);
    CardBase* card = dealer.deal(deck);
    card->call();
    cards.postProcess();
    endFrame();
    return std::string(card->cardName);
  };
  EXPECT_EQ(frame(), "TestFwSkStandCard");
  EXPECT_EQ(motionRequest().motion, TestFwSkMotionRequest::stand);
  EXPECT_EQ(motionRequest().said, "STAND");
  input().ballSeen = true;
  EXPECT_EQ(frame(), "TestFwSkKickCard");
  EXPECT_EQ(motionRequest().motion, TestFwSkMotionRequest::kick);
  EXPECT_FLOAT_EQ(motionRequest().speed.rotation, 30_deg);
  EXPECT_EQ(motionRequest().speed.translation, Vector2f(100.f, 0.f)) << "the default power";
  EXPECT_EQ(motionRequest().said, "kickkick");
  EXPECT_TRUE(kick().isDone());
  input().ballSeen = false;
  EXPECT_EQ(frame(), "TestFwSkStandCard");
  EXPECT_EQ(motionRequest().motion, TestFwSkMotionRequest::stand);
}

TEST_F(SkillTest, SingleImplementationNeedsNoChoice)
{
  beginFrame();
  skills.getSkill<Skills::TestFwSkChoiceSkill>("TestFwSkChoice")(5);
  endFrame();
  EXPECT_EQ(motionRequest().choice, 105);
}

TEST_F(SkillTest, SkillsCfgChoosesOneOfTwoImplementations)
{
  ScopedChoiceB registration;
  for(const auto& [implementation, expected] : std::vector<std::pair<std::string, int>>{{"TestFwSkChoiceB", 207}, {"TestFwSkChoiceA", 107}})
  {
    const std::map<std::string, std::string> chosen =
      readSkillsCfg("skillImplementations = [\n  {skill = TestFwSkChoice; implementation = " + implementation + ";},\n];\n");
    ASSERT_EQ(chosen.size(), 1u);
    Blackboard other;
    Blackboard::Scope scope(other);
    SkillRegistry registry(chosen, "skills.cfg");
    SkillRegistry::Scope skillScope(registry);
    registry.preProcess(10);
    registry.getSkill<Skills::TestFwSkChoiceSkill>("TestFwSkChoice")(7);
    registry.postProcess();
    EXPECT_EQ(static_cast<const TestFwSkMotionRequest&>(other["TestFwSkMotionRequest"]).choice, expected) << implementation;
  }
}

TEST_F(SkillTest, AmbiguousAndUnlistedIsAnError)
{
  ScopedChoiceB registration;
  Blackboard other;
  Blackboard::Scope scope(other);
  const std::string message = errorOf<std::runtime_error>([] { SkillRegistry registry({}, "Config/Scenarios/Default/BehaviorControl/skills.cfg"); });
  EXPECT_EQ(message, "Config/Scenarios/Default/BehaviorControl/skills.cfg: skill 'TestFwSkChoice' has several implementations (TestFwSkChoiceA, "
                     "TestFwSkChoiceB); choose one in skillImplementations");
}

TEST_F(SkillTest, ListingAnUnambiguousSkillIsAnError)
{
  Blackboard other;
  Blackboard::Scope scope(other);
  const std::string message = errorOf<std::runtime_error>([] {
    SkillRegistry registry(readSkillsCfg("skillImplementations = [{skill = TestFwSkChoice; implementation = TestFwSkChoiceA;}];"), "skills.cfg");
  });
  EXPECT_EQ(message, "skills.cfg: skill 'TestFwSkChoice' has only one implementation; it must not be listed");
}

TEST_F(SkillTest, ListingUnknownSkillsOrImplementationsIsAnError)
{
  ScopedChoiceB registration;
  Blackboard other;
  Blackboard::Scope scope(other);
  EXPECT_EQ(errorOf<std::runtime_error>([] { SkillRegistry registry({{"TestFwSkChoice", "TestFwSkWalkImpl"}}, "skills.cfg"); }),
    "skills.cfg: 'TestFwSkWalkImpl' does not implement skill 'TestFwSkChoice'");
  EXPECT_EQ(errorOf<std::runtime_error>([] { SkillRegistry registry({{"TestFwSkChoice", "TestFwSkChoiceC"}}, "skills.cfg"); }),
    "skills.cfg: 'TestFwSkChoiceC' does not implement skill 'TestFwSkChoice'");
  EXPECT_EQ(errorOf<std::runtime_error>([] {
    SkillRegistry registry({{"TestFwSkChoice", "TestFwSkChoiceA"}, {"TestFwSkNoSuchSkill", "X"}}, "skills.cfg");
  }),
    "skills.cfg: skill 'TestFwSkNoSuchSkill' has no implementation");
  EXPECT_EQ(errorOf<std::runtime_error>([] { SkillRegistry registry({{"TestFwSkUnimplemented", "X"}}, "skills.cfg"); }),
    "skills.cfg: skill 'TestFwSkUnimplemented' has no implementation");
}

TEST_F(SkillTest, MalformedSkillsCfg)
{
  const std::string message = errorOf<ConfigError>([] { readSkillsCfg("skillImplementations = [{skill = TestFwSkChoice;}];"); });
  EXPECT_EQ(message, "skills.cfg:1: missing attribute 'skillImplementations[0].implementation'");
}
