/**
 * @file SideBySideTest.cpp
 *
 * Several robots in one process: each has its own settings, configuration search path,
 * blackboard, module graph and parameters (and card and skill registries). Two robots run
 * interleaved in one thread and concurrently on two threads, and each computes exactly what it
 * would compute alone: no hidden global state ties them together.
 */

#include "Unit/Tools/FrameworkTestSupport.h"
#include "Tools/BehaviorControl/Framework/Card/Card.h"
#include "Tools/BehaviorControl/Framework/Card/Dealer.h"
#include "Tools/BehaviorControl/Framework/Skill/Skill.h"
#include "Tools/Global.h"
#include "Tools/Module/Blackboard.h"
#include "Tools/Module/Module.h"
#include "Tools/Module/ModuleManager.h"
#include "Tools/Settings.h"
#include <gtest/gtest.h>
#include <exception>
#include <memory>
#include <string>
#include <thread>
#include <vector>

using FrameworkTest::writeFile;

STREAMABLE(TestFwSbsCount, {, (long long)(0) value, });
STREAMABLE(TestFwSbsScaled, {, (long long)(0) value, });
STREAMABLE(TestFwSbsSum, {, (long long)(0) value, (int)(0) frames, });

MODULE(TestFwSbsCounter,
{,
  PROVIDES(TestFwSbsCount),
  LOADS_PARAMETERS(
  {,
    (int) step,
  }),
});
class TestFwSbsCounter : public TestFwSbsCounterBase
{
  void update(TestFwSbsCount& count) override { count.value += step; }
};
MAKE_MODULE(TestFwSbsCounter, modeling);

MODULE(TestFwSbsScaler,
{,
  REQUIRES(TestFwSbsCount),
  PROVIDES(TestFwSbsScaled),
  LOADS_PARAMETERS(
  {,
    (int) factor,
  }),
});
class TestFwSbsScaler : public TestFwSbsScalerBase
{
  void update(TestFwSbsScaled& scaled) override { scaled.value = theTestFwSbsCount.value * factor; }
};
MAKE_MODULE(TestFwSbsScaler, modeling);

/** Runs before TestFwSbsScaler (USES does not order), so it sums the previous frames' values. */
MODULE(TestFwSbsObserver,
{,
  REQUIRES(TestFwSbsCount),
  USES(TestFwSbsScaled),
  PROVIDES(TestFwSbsSum),
});
class TestFwSbsObserver : public TestFwSbsObserverBase
{
  void update(TestFwSbsSum& sum) override
  {
    sum.value += theTestFwSbsScaled.value;
    ++sum.frames;
  }
};
MAKE_MODULE(TestFwSbsObserver, behaviorControl);

namespace
{
  /**
   * A configuration shared by all robots: the default parameters in Scenarios/Default and, for the
   * heads Alpha and Beta, their own counter steps.
   */
  void writeConfig(const TemporaryFolder& dir)
  {
    writeFile(dir / "Config/Scenarios/Default/threads.cfg",
      "defaultRepresentations = [];\n"
      "threads = [\n"
      "  {\n"
      "    name = Cognition; priority = 1; debugReceiverSize = 0; debugSenderSize = 0; debugSenderInfrastructureSize = 0;\n"
      "    executionUnit = Cognition;\n"
      "    representationProviders = [\n"
      "      {representation = TestFwSbsSum; provider = TestFwSbsObserver;},\n"
      "      {representation = TestFwSbsCount; provider = TestFwSbsCounter;},\n"
      "      {representation = TestFwSbsScaled; provider = TestFwSbsScaler;},\n"
      "    ];\n"
      "  },\n"
      "];\n");
    writeFile(dir / "Config/Scenarios/Default/testFwSbsCounter.cfg", "step = 1;\n");
    writeFile(dir / "Config/Scenarios/Default/testFwSbsScaler.cfg", "factor = 3;\n");
    writeFile(dir / "Config/Robots/Alpha/Head/testFwSbsCounter.cfg", "step = 2;\n");
    writeFile(dir / "Config/Robots/Beta/Head/testFwSbsCounter.cfg", "step = 5;\n");
    writeFile(dir / "Config/Locations/Hall/testFwSbsScaler.cfg", "factor = 7;\n");
  }

  /** One robot: its context, blackboard and module graph. */
  class Robot
  {
  public:
    Robot(const std::string& configDirectory, const std::string& head, const std::string& location) : configDirectory(configDirectory)
    {
      settings.headName = head;
      settings.location = location;
      Global::Scope global(settings, configDirectory);
      std::string path;
      const ThreadsConfiguration configuration = ModuleManager::loadConfiguration(path);
      manager = std::make_unique<ModuleManager>(configuration, path);
      manager->instantiate(blackboard);
    }

    void frame()
    {
      Global::Scope global(settings, configDirectory);
      manager->execute(blackboard);
    }

    long long count() const { return static_cast<const TestFwSbsCount&>(blackboard["TestFwSbsCount"]).value; }
    long long scaled() const { return static_cast<const TestFwSbsScaled&>(blackboard["TestFwSbsScaled"]).value; }
    long long sum() const { return static_cast<const TestFwSbsSum&>(blackboard["TestFwSbsSum"]).value; }
    int frames() const { return static_cast<const TestFwSbsSum&>(blackboard["TestFwSbsSum"]).frames; }

    std::vector<std::string> order() const
    {
      std::vector<std::string> names;
      for(const ModuleManager::Node& node : manager->getNodes())
        names.push_back(node.descriptor->name);
      return names;
    }

  private:
    Settings settings;
    std::string configDirectory;
    Blackboard blackboard;
    std::unique_ptr<ModuleManager> manager;
  };

  /** What a robot with these parameters has computed after n frames. */
  void expectResult(const Robot& robot, long long n, long long step, long long factor)
  {
    EXPECT_EQ(robot.frames(), n);
    EXPECT_EQ(robot.count(), n * step);
    EXPECT_EQ(robot.scaled(), n * step * factor);
    // The observer runs before the scaler: it sums the values of frames 0 .. n - 1.
    EXPECT_EQ(robot.sum(), step * factor * n * (n - 1) / 2);
  }
}

TEST(SideBySideTest, OneRobotAlone)
{
  TemporaryFolder dir;
  writeConfig(dir);
  Robot robot(dir / "Config", "Default", "Default");
  EXPECT_EQ(robot.order(), (std::vector<std::string>{"TestFwSbsCounter", "TestFwSbsObserver", "TestFwSbsScaler"}));
  for(int i = 0; i < 10; ++i)
    robot.frame();
  expectResult(robot, 10, 1, 3);
}

TEST(SideBySideTest, TwoRobotsInterleavedInOneThread)
{
  TemporaryFolder dir;
  writeConfig(dir);
  Robot alpha(dir / "Config", "Alpha", "Default");
  Robot beta(dir / "Config", "Beta", "Hall");
  for(int i = 0; i < 100; ++i)
  {
    alpha.frame();
    beta.frame();
  }
  expectResult(alpha, 100, 2, 3);
  expectResult(beta, 100, 5, 7);
  for(int i = 0; i < 3; ++i)
    alpha.frame();
  expectResult(alpha, 103, 2, 3);
  expectResult(beta, 100, 5, 7);
}

TEST(SideBySideTest, RobotsOfDifferentConfigurationFolders)
{
  TemporaryFolder first;
  TemporaryFolder second;
  writeConfig(first);
  writeConfig(second);
  writeFile(second / "Config/Scenarios/Default/testFwSbsScaler.cfg", "factor = 11;\n");
  Robot a(first / "Config", "Default", "Default");
  Robot b(second / "Config", "Default", "Default");
  for(int i = 0; i < 20; ++i)
  {
    b.frame();
    a.frame();
    a.frame();
  }
  expectResult(a, 40, 1, 3);
  expectResult(b, 20, 1, 11);
}

TEST(SideBySideTest, TwoRobotsOnTwoThreads)
{
  TemporaryFolder dir;
  writeConfig(dir);
  constexpr int frames = 20000;
  struct Result
  {
    long long count = 0;
    long long scaled = 0;
    long long sum = 0;
    int frames = 0;
    std::string error;
  };
  Result results[2];
  auto run = [&](int index, const char* head, const char* location) {
    try
    {
      Robot robot(dir / "Config", head, location);
      for(int i = 0; i < frames; ++i)
        robot.frame();
      results[index] = {robot.count(), robot.scaled(), robot.sum(), robot.frames(), ""};
    }
    catch(const std::exception& e)
    {
      results[index].error = e.what();
    }
  };
  std::thread alpha(run, 0, "Alpha", "Default");
  std::thread beta(run, 1, "Beta", "Hall");
  alpha.join();
  beta.join();
  ASSERT_EQ(results[0].error, "");
  ASSERT_EQ(results[1].error, "");
  const long long n = frames;
  EXPECT_EQ(results[0].frames, frames);
  EXPECT_EQ(results[0].count, n * 2);
  EXPECT_EQ(results[0].scaled, n * 2 * 3);
  EXPECT_EQ(results[0].sum, 2 * 3 * n * (n - 1) / 2);
  EXPECT_EQ(results[1].frames, frames);
  EXPECT_EQ(results[1].count, n * 5);
  EXPECT_EQ(results[1].scaled, n * 5 * 7);
  EXPECT_EQ(results[1].sum, 5 * 7 * n * (n - 1) / 2);
}

TEST(SideBySideTest, RobotsBuiltInOneThreadRunOnOthers)
{
  TemporaryFolder dir;
  writeConfig(dir);
  Robot alpha(dir / "Config", "Alpha", "Default");
  Robot beta(dir / "Config", "Beta", "Hall");
  std::thread first([&] {
    for(int i = 0; i < 5000; ++i)
      alpha.frame();
  });
  std::thread second([&] {
    for(int i = 0; i < 7000; ++i)
      beta.frame();
  });
  first.join();
  second.join();
  expectResult(alpha, 5000, 2, 3);
  expectResult(beta, 7000, 5, 7);
}

// Behaviour side by side: cards and skills of two robots on two threads.

STREAMABLE(TestFwSbsPerception, {, (int)(2000) distance, });
STREAMABLE(TestFwSbsOutput, {, (int)(0) chases, (int)(0) idles, (int)(0) lastTarget, (int)(0) resets, });

namespace Skills
{
  SKILL_INTERFACE(TestFwSbsMove, (int) target);
}

SKILL_IMPLEMENTATION(TestFwSbsMoveImpl,
{,
  IMPLEMENTS(TestFwSbsMove),
  MODIFIES(TestFwSbsOutput),
});
class TestFwSbsMoveImpl : public TestFwSbsMoveImplBase
{
  void execute(const TestFwSbsMove& p) override
  {
    (p.target >= 0 ? theTestFwSbsOutput.chases : theTestFwSbsOutput.idles) += 1;
    theTestFwSbsOutput.lastTarget = p.target;
  }
  void reset(const TestFwSbsMove&) override { ++theTestFwSbsOutput.resets; }
};
MAKE_SKILL_IMPLEMENTATION(TestFwSbsMoveImpl);

CARD(TestFwSbsChaseCard,
{,
  CALLS(TestFwSbsMove),
  USES(TestFwSbsPerception), // not REQUIRES: that would become a requirement of BehaviorControl
  DEFINES_PARAMETERS(
  {,
    (int)(1000) maxDistance,
  }),
});
class TestFwSbsChaseCard : public TestFwSbsChaseCardBase
{
  bool preconditions() const override { return theTestFwSbsPerception.distance < maxDistance; }
  void execute() override { theTestFwSbsMoveSkill(theTestFwSbsPerception.distance); }
};
MAKE_CARD(TestFwSbsChaseCard);

CARD(TestFwSbsIdleCard,
{,
  CALLS(TestFwSbsMove),
});
class TestFwSbsIdleCard : public TestFwSbsIdleCardBase
{
  bool preconditions() const override { return true; }
  void execute() override { theTestFwSbsMoveSkill(-1); }
};
MAKE_CARD(TestFwSbsIdleCard);

namespace
{
  struct BehaviorResult
  {
    TestFwSbsOutput output;
    std::string error;
  };

  /** A robot whose ball is near in every period-th frame, with its own registries. */
  BehaviorResult runBehavior(int period, int distance, int frames)
  {
    BehaviorResult result;
    try
    {
      Settings settings;
      Global::Scope global(settings, std::string(MCSDA_SOURCE_DIR) + "/Config");
      Blackboard blackboard;
      Blackboard::Scope blackboardScope(blackboard);
      SkillRegistry skills({}, "skills.cfg");
      SkillRegistry::Scope skillScope(skills);
      CardRegistry cards;
      CardRegistry::Scope cardScope(cards);
      DeckOfCards<CardRegistry> deck;
      deck.cards = {"TestFwSbsChaseCard", "TestFwSbsIdleCard"};
      PriorityListDealer dealer;
      TestFwSbsPerception& perception = blackboard.alloc<TestFwSbsPerception>("TestFwSbsPerception");
      for(int i = 0; i < frames; ++i)
      {
        perception.distance = i % period == 0 ? distance : 2000;
        const unsigned time = 1000 + static_cast<unsigned>(i) * 12;
        skills.preProcess(time);
        cards.preProcess(time);
        dealer.deal(deck)->call();
        cards.postProcess();
        skills.postProcess();
      }
      result.output = blackboard.alloc<TestFwSbsOutput>("TestFwSbsOutput");
    }
    catch(const std::exception& e)
    {
      result.error = e.what();
    }
    return result;
  }

  void expectBehavior(const BehaviorResult& result, int period, int distance, int frames)
  {
    ASSERT_EQ(result.error, "");
    const int chases = (frames + period - 1) / period;
    EXPECT_EQ(result.output.chases, chases);
    EXPECT_EQ(result.output.idles, frames - chases);
    EXPECT_EQ(result.output.lastTarget, (frames - 1) % period == 0 ? distance : -1);
    EXPECT_EQ(result.output.resets, 1) << "the skill runs in every frame";
  }
}

TEST(SideBySideTest, BehaviorOfTwoRobotsOnTwoThreads)
{
  constexpr int frames = 5000;
  BehaviorResult first;
  BehaviorResult second;
  std::thread a([&] { first = runBehavior(3, 300, frames); });
  std::thread b([&] { second = runBehavior(7, 700, frames); });
  a.join();
  b.join();
  expectBehavior(first, 3, 300, frames);
  expectBehavior(second, 7, 700, frames);
  // The same robot alone computes the same.
  const BehaviorResult alone = runBehavior(3, 300, frames);
  expectBehavior(alone, 3, 300, frames);
}
