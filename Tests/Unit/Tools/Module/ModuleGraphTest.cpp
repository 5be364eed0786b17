/**
 * @file ModuleGraphTest.cpp
 *
 * MODULE / MAKE_MODULE and the ModuleManager: provider selection from a threads configuration
 * (built in code or read from threads.cfg text), execution order (REQUIRES orders, USES does
 * not), values flowing across modules over several frames, defaultRepresentations, and the
 * errors for a missing provider, an unknown module, a module that does not provide the
 * representation, two providers and cycles. Also parameters (DEFINES_PARAMETERS defaults,
 * LOADS_PARAMETERS from <lowerFirst(name)>.cfg) and lowerFirstName.
 */

#include "Unit/Tools/FrameworkTestSupport.h"
#include "Tools/Global.h"
#include "Tools/Module/Module.h"
#include "Tools/Module/ModuleManager.h"
#include "Tools/Range.h"
#include "Tools/Settings.h"
#include <gtest/gtest.h>
#include <string>
#include <utility>
#include <vector>

using FrameworkTest::contains;
using FrameworkTest::errorOf;
using FrameworkTest::readCfg;
using FrameworkTest::writeFile;

STREAMABLE(TestFwMgA, {, (int)(0) value, });
STREAMABLE(TestFwMgB, {, (int)(0) value, });
STREAMABLE(TestFwMgC, {, (int)(0) value, });
STREAMABLE(TestFwMgD, {, (int)(0) value, });
STREAMABLE(TestFwMgE, {, (int)(0) value, });
STREAMABLE(TestFwMgF, {, (int)(0) value, });
STREAMABLE(TestFwMgG, {, (int)(0) value, (std::string) label, });
STREAMABLE(TestFwMgH, {, (int)(0) value, });
STREAMABLE(TestFwMgI, {, (int)(0) value, });
STREAMABLE(TestFwMgDefault, {, (int)(42) value, });
STREAMABLE(TestFwMgNoProvider, {, (int)(0) value, });
STREAMABLE(TestFwMgCycleRepA, {, (int)(0) value, });
STREAMABLE(TestFwMgCycleRepB, {, (int)(0) value, });
STREAMABLE(TestFwMgCycleRepTail, {, (int)(0) value, });
STREAMABLE(TestFwMgRingRepX, {, (int)(0) value, });
STREAMABLE(TestFwMgRingRepY, {, (int)(0) value, });
STREAMABLE(TestFwMgRingRepZ, {, (int)(0) value, });

namespace
{
  /** The order in which the test modules' update methods ran. */
  std::vector<std::string> updateLog;
}

MODULE(TestFwMgAProvider,
{,
  REQUIRES(TestFwMgB),
  PROVIDES(TestFwMgA),
  DEFINES_PARAMETERS(
  {,
    (int)(5) add,
    (Rangef)(-2000.f, 2000.f) yRange,
    (unsigned char)(7) small,
    (std::vector<int>)({1, 2}) list,
  }),
});
class TestFwMgAProvider : public TestFwMgAProviderBase
{
  void update(TestFwMgA& a) override
  {
    updateLog.push_back("A");
    a.value = theTestFwMgB.value + add;
  }
};
MAKE_MODULE(TestFwMgAProvider, modeling);

MODULE(TestFwMgBProvider,
{,
  PROVIDES(TestFwMgB),
});
class TestFwMgBProvider : public TestFwMgBProviderBase
{
  void update(TestFwMgB& b) override
  {
    updateLog.push_back("B");
    ++b.value;
  }
};
MAKE_MODULE(TestFwMgBProvider, perception);

MODULE(TestFwMgAltBProvider,
{,
  PROVIDES(TestFwMgB),
});
class TestFwMgAltBProvider : public TestFwMgAltBProviderBase
{
  void update(TestFwMgB& b) override
  {
    updateLog.push_back("AltB");
    b.value += 100;
  }
};
MAKE_MODULE(TestFwMgAltBProvider, perception);

MODULE(TestFwMgCUser,
{,
  USES(TestFwMgA),
  PROVIDES(TestFwMgC),
});
class TestFwMgCUser : public TestFwMgCUserBase
{
  void update(TestFwMgC& c) override
  {
    updateLog.push_back("C");
    c.value = theTestFwMgA.value;
  }
};
MAKE_MODULE(TestFwMgCUser, behaviorControl);

MODULE(TestFwMgSelf,
{,
  REQUIRES(TestFwMgD),
  PROVIDES(TestFwMgD),
  PROVIDES_WITHOUT_MODIFY(TestFwMgE),
});
class TestFwMgSelf : public TestFwMgSelfBase
{
  void update(TestFwMgD& d) override
  {
    updateLog.push_back("D");
    EXPECT_EQ(&d, &theTestFwMgD) << "the required and the provided object are the same";
    d.value = theTestFwMgD.value + 2;
  }
  void update(TestFwMgE& e) override
  {
    updateLog.push_back("E");
    e.value = theTestFwMgD.value * 10;
  }
};
MAKE_MODULE(TestFwMgSelf, modeling);

MODULE(TestFwMgNeedsMissing,
{,
  REQUIRES(TestFwMgNoProvider),
  REQUIRES(TestFwMgDefault),
  PROVIDES(TestFwMgF),
});
class TestFwMgNeedsMissing : public TestFwMgNeedsMissingBase
{
  void update(TestFwMgF& f) override
  {
    updateLog.push_back("F");
    f.value = theTestFwMgDefault.value + theTestFwMgNoProvider.value;
  }
};
MAKE_MODULE(TestFwMgNeedsMissing, modeling);

MODULE(TestFwMgLoader,
{,
  USES(TestFwMgA),
  PROVIDES(TestFwMgG),
  LOADS_PARAMETERS(
  {,
    (int) gain,
    (std::string) label,
    (Angle)(1_deg) angle,
  }),
});
class TestFwMgLoader : public TestFwMgLoaderBase
{
  void update(TestFwMgG& g) override
  {
    updateLog.push_back("G");
    g.value = gain;
    g.label = label;
  }
};
MAKE_MODULE(TestFwMgLoader, infrastructure);

MODULE(TestFwMgTwoReps,
{,
  PROVIDES(TestFwMgH),
  PROVIDES(TestFwMgI),
});
class TestFwMgTwoReps : public TestFwMgTwoRepsBase
{
  void update(TestFwMgH& h) override
  {
    updateLog.push_back("H");
    ++h.value;
  }
  void update(TestFwMgI& i) override
  {
    updateLog.push_back("I");
    ++i.value;
  }
};
MAKE_MODULE(TestFwMgTwoReps, modeling);

/** Requires a representation that another selected module could provide but is not selected for. */
MODULE(TestFwMgNeedsH,
{,
  REQUIRES(TestFwMgH),
  PROVIDES(TestFwMgC),
});
class TestFwMgNeedsH : public TestFwMgNeedsHBase
{
  void update(TestFwMgC& c) override { c.value = theTestFwMgH.value; }
};
MAKE_MODULE(TestFwMgNeedsH, modeling);

MODULE(TestFwMgCycleA,
{,
  REQUIRES(TestFwMgCycleRepB),
  PROVIDES(TestFwMgCycleRepA),
});
class TestFwMgCycleA : public TestFwMgCycleABase
{
  void update(TestFwMgCycleRepA&) override {}
};
MAKE_MODULE(TestFwMgCycleA, modeling);

MODULE(TestFwMgCycleB,
{,
  REQUIRES(TestFwMgCycleRepA),
  PROVIDES(TestFwMgCycleRepB),
});
class TestFwMgCycleB : public TestFwMgCycleBBase
{
  void update(TestFwMgCycleRepB&) override {}
};
MAKE_MODULE(TestFwMgCycleB, modeling);

/** Depends on the cycle but is not part of it (and sorts before its modules). */
MODULE(TestFwMgCycle0Tail,
{,
  REQUIRES(TestFwMgCycleRepA),
  PROVIDES(TestFwMgCycleRepTail),
});
class TestFwMgCycle0Tail : public TestFwMgCycle0TailBase
{
  void update(TestFwMgCycleRepTail&) override {}
};
MAKE_MODULE(TestFwMgCycle0Tail, modeling);

MODULE(TestFwMgRingX,
{,
  REQUIRES(TestFwMgRingRepZ),
  PROVIDES(TestFwMgRingRepX),
});
class TestFwMgRingX : public TestFwMgRingXBase
{
  void update(TestFwMgRingRepX&) override {}
};
MAKE_MODULE(TestFwMgRingX, modeling);

MODULE(TestFwMgRingY,
{,
  REQUIRES(TestFwMgRingRepX),
  PROVIDES(TestFwMgRingRepY),
});
class TestFwMgRingY : public TestFwMgRingYBase
{
  void update(TestFwMgRingRepY&) override {}
};
MAKE_MODULE(TestFwMgRingY, modeling);

MODULE(TestFwMgRingZ,
{,
  REQUIRES(TestFwMgRingRepY),
  PROVIDES(TestFwMgRingRepZ),
});
class TestFwMgRingZ : public TestFwMgRingZBase
{
  void update(TestFwMgRingRepZ&) override {}
};
MAKE_MODULE(TestFwMgRingZ, modeling);

/** Its requirement of TestFwMgB comes from the extra info function (3rd argument of MAKE_MODULE). */
MODULE(TestFwMgExtra,
{,
  PROVIDES(TestFwMgH),
});
class TestFwMgExtra : public TestFwMgExtraBase
{
  void update(TestFwMgH& h) override
  {
    updateLog.push_back("X");
    h.value = Blackboard::getInstance().alloc<TestFwMgB>("TestFwMgB").value;
  }
};
static void testFwMgExtraInfo(std::vector<ModuleBase::Info>& info)
{
  info.push_back({ModuleBase::Info::required, "TestFwMgB", nullptr, nullptr});
}
MAKE_MODULE(TestFwMgExtra, behaviorControl, testFwMgExtraInfo);

namespace
{
  using Providers = std::vector<std::pair<std::string, std::string>>;

  /** A configuration with one thread (representation -> provider in the order given). */
  ThreadsConfiguration configuration(const Providers& providers, const std::vector<std::string>& defaults = {}, const std::string& threadName = "Cognition")
  {
    ThreadsConfiguration config;
    config.defaultRepresentations = defaults;
    config.threads.resize(1);
    config.threads[0].name = threadName;
    for(const auto& [representation, provider] : providers)
    {
      RepresentationProvider entry;
      entry.representation = representation;
      entry.provider = provider;
      config.threads[0].representationProviders.push_back(entry);
    }
    return config;
  }

  std::vector<std::string> moduleNames(const ModuleManager& manager)
  {
    std::vector<std::string> names;
    for(const ModuleManager::Node& node : manager.getNodes())
      names.push_back(node.descriptor->name);
    return names;
  }

  template<typename T> T& rep(Blackboard& blackboard, const char* name)
  {
    return static_cast<T&>(blackboard[name]);
  }

  class ModuleGraphTest : public ::testing::Test
  {
  protected:
    void SetUp() override { updateLog.clear(); }
  };
}

TEST_F(ModuleGraphTest, ModulesAreRegistered)
{
  const ModuleDescriptor* descriptor = ModuleDescriptor::find("TestFwMgAProvider");
  ASSERT_NE(descriptor, nullptr);
  EXPECT_STREQ(descriptor->name, "TestFwMgAProvider");
  EXPECT_EQ(descriptor->category, ModuleBase::modeling);
  EXPECT_EQ(ModuleDescriptor::find("TestFwMgCUser")->category, ModuleBase::behaviorControl);
  EXPECT_EQ(ModuleDescriptor::find("NoSuchTestFwModule"), nullptr);
  const std::vector<ModuleBase::Info> info = descriptor->getInfo();
  ASSERT_EQ(info.size(), 2u);
  EXPECT_EQ(info[0].kind, ModuleBase::Info::required);
  EXPECT_STREQ(info[0].representation, "TestFwMgB");
  EXPECT_EQ(info[1].kind, ModuleBase::Info::provided);
  EXPECT_STREQ(info[1].representation, "TestFwMgA");
  EXPECT_NE(info[1].update, nullptr);

  const std::vector<ModuleBase::Info> self = ModuleDescriptor::find("TestFwMgSelf")->getInfo();
  ASSERT_EQ(self.size(), 3u);
  EXPECT_EQ(self[2].kind, ModuleBase::Info::providedWithoutModify);
  const std::vector<ModuleBase::Info> uses = ModuleDescriptor::find("TestFwMgCUser")->getInfo();
  ASSERT_EQ(uses.size(), 2u);
  EXPECT_EQ(uses[0].kind, ModuleBase::Info::used);

  const std::vector<ModuleBase::Info> extra = ModuleDescriptor::find("TestFwMgExtra")->getInfo();
  ASSERT_EQ(extra.size(), 2u);
  EXPECT_EQ(extra[1].kind, ModuleBase::Info::required);
  EXPECT_STREQ(extra[1].representation, "TestFwMgB");
}

TEST_F(ModuleGraphTest, RequiresOrdersRegardlessOfConfigurationOrder)
{
  ModuleManager manager(configuration({{"TestFwMgA", "TestFwMgAProvider"}, {"TestFwMgB", "TestFwMgBProvider"}}), "threads.cfg");
  EXPECT_EQ(moduleNames(manager), (std::vector<std::string>{"TestFwMgBProvider", "TestFwMgAProvider"}));
  Blackboard blackboard;
  manager.instantiate(blackboard);
  manager.execute(blackboard);
  EXPECT_EQ(updateLog, (std::vector<std::string>{"B", "A"}));
  EXPECT_EQ(rep<TestFwMgB>(blackboard, "TestFwMgB").value, 1);
  EXPECT_EQ(rep<TestFwMgA>(blackboard, "TestFwMgA").value, 6) << "A sees B of the same frame";
  EXPECT_EQ(manager.describe(), "TestFwMgBProvider provides TestFwMgB\nTestFwMgAProvider provides TestFwMgA; requires TestFwMgB\n");
}

TEST_F(ModuleGraphTest, ValuesFlowAcrossModulesOverSeveralFrames)
{
  ModuleManager manager(configuration({{"TestFwMgC", "TestFwMgCUser"}, {"TestFwMgA", "TestFwMgAProvider"}, {"TestFwMgB", "TestFwMgBProvider"}}), "threads.cfg");
  // USES imposes no order: TestFwMgCUser stays first and sees the previous frame's TestFwMgA.
  EXPECT_EQ(moduleNames(manager), (std::vector<std::string>{"TestFwMgCUser", "TestFwMgBProvider", "TestFwMgAProvider"}));
  Blackboard blackboard;
  manager.instantiate(blackboard);
  const int expectedC[] = {0, 6, 7, 8, 9};
  for(int frame = 1; frame <= 5; ++frame)
  {
    manager.execute(blackboard);
    EXPECT_EQ(rep<TestFwMgB>(blackboard, "TestFwMgB").value, frame);
    EXPECT_EQ(rep<TestFwMgA>(blackboard, "TestFwMgA").value, frame + 5);
    EXPECT_EQ(rep<TestFwMgC>(blackboard, "TestFwMgC").value, expectedC[frame - 1]) << "frame " << frame;
  }
  EXPECT_EQ(updateLog.size(), 15u);
  EXPECT_EQ((std::vector<std::string>(updateLog.begin(), updateLog.begin() + 3)), (std::vector<std::string>{"C", "B", "A"}));
}

TEST_F(ModuleGraphTest, UsesAfterTheProviderSeesTheCurrentFrame)
{
  ModuleManager manager(configuration({{"TestFwMgB", "TestFwMgBProvider"}, {"TestFwMgA", "TestFwMgAProvider"}, {"TestFwMgC", "TestFwMgCUser"}}), "threads.cfg");
  EXPECT_EQ(moduleNames(manager), (std::vector<std::string>{"TestFwMgBProvider", "TestFwMgAProvider", "TestFwMgCUser"}));
  Blackboard blackboard;
  manager.instantiate(blackboard);
  manager.execute(blackboard);
  EXPECT_EQ(rep<TestFwMgC>(blackboard, "TestFwMgC").value, 6);
}

TEST_F(ModuleGraphTest, ProviderSelection)
{
  {
    ModuleManager manager(configuration({{"TestFwMgA", "TestFwMgAProvider"}, {"TestFwMgB", "TestFwMgAltBProvider"}}), "threads.cfg");
    EXPECT_EQ(moduleNames(manager), (std::vector<std::string>{"TestFwMgAltBProvider", "TestFwMgAProvider"}));
    Blackboard blackboard;
    manager.instantiate(blackboard);
    manager.execute(blackboard);
    manager.execute(blackboard);
    EXPECT_EQ(updateLog, (std::vector<std::string>{"AltB", "A", "AltB", "A"}));
    EXPECT_EQ(rep<TestFwMgA>(blackboard, "TestFwMgA").value, 205);
  }
  {
    // Only the selected representations of a module are updated.
    updateLog.clear();
    ModuleManager manager(configuration({{"TestFwMgI", "TestFwMgTwoReps"}}), "threads.cfg");
    ASSERT_EQ(manager.getNodes().size(), 1u);
    ASSERT_EQ(manager.getNodes()[0].provides.size(), 1u);
    EXPECT_STREQ(manager.getNodes()[0].provides[0].representation, "TestFwMgI");
    Blackboard blackboard;
    manager.instantiate(blackboard);
    manager.execute(blackboard);
    EXPECT_EQ(updateLog, (std::vector<std::string>{"I"}));
    EXPECT_FALSE(blackboard.exists("TestFwMgH"));
  }
  {
    // Another module may provide the other representation.
    updateLog.clear();
    ModuleManager manager(configuration({{"TestFwMgI", "TestFwMgTwoReps"}, {"TestFwMgH", "TestFwMgExtra"}, {"TestFwMgB", "TestFwMgBProvider"}}), "threads.cfg");
    EXPECT_EQ(moduleNames(manager), (std::vector<std::string>{"TestFwMgTwoReps", "TestFwMgBProvider", "TestFwMgExtra"}))
      << "the requirement from the extra info orders TestFwMgExtra after TestFwMgBProvider";
    Blackboard blackboard;
    manager.instantiate(blackboard);
    manager.execute(blackboard);
    EXPECT_EQ(updateLog, (std::vector<std::string>{"I", "B", "X"}));
    EXPECT_EQ(rep<TestFwMgH>(blackboard, "TestFwMgH").value, 1);
  }
}

TEST_F(ModuleGraphTest, OnlySelectedModulesAreInstantiated)
{
  ModuleManager manager(configuration({{"TestFwMgB", "TestFwMgBProvider"}}), "threads.cfg");
  EXPECT_EQ(moduleNames(manager), (std::vector<std::string>{"TestFwMgBProvider"}));
  Blackboard blackboard;
  manager.instantiate(blackboard);
  EXPECT_EQ(blackboard.getNames(), (std::vector<std::string>{})) << "nothing is allocated before the first frame";
  manager.execute(blackboard);
  EXPECT_EQ(blackboard.getNames(), (std::vector<std::string>{"TestFwMgB"}));
}

TEST_F(ModuleGraphTest, ProvidesAndRequiresTheSameRepresentation)
{
  ModuleManager manager(configuration({{"TestFwMgE", "TestFwMgSelf"}, {"TestFwMgD", "TestFwMgSelf"}}), "threads.cfg");
  ASSERT_EQ(manager.getNodes().size(), 1u);
  EXPECT_EQ(manager.getNodes()[0].provides.size(), 2u);
  Blackboard blackboard;
  manager.instantiate(blackboard);
  for(int i = 0; i < 3; ++i)
    manager.execute(blackboard);
  EXPECT_EQ(rep<TestFwMgD>(blackboard, "TestFwMgD").value, 6);
  EXPECT_EQ(rep<TestFwMgE>(blackboard, "TestFwMgE").value, 60);
  EXPECT_EQ(updateLog, (std::vector<std::string>{"D", "E", "D", "E", "D", "E"})) << "updates in declaration order";
}

TEST_F(ModuleGraphTest, MissingProviderNamesRepresentationAndModule)
{
  const std::string message = errorOf<ModuleGraphError>([] {
    ModuleManager manager(configuration({{"TestFwMgF", "TestFwMgNeedsMissing"}}, {"TestFwMgDefault"}), "Config/Scenarios/Default/threads.cfg");
  });
  EXPECT_TRUE(contains(message, "Config/Scenarios/Default/threads.cfg: ")) << message;
  EXPECT_TRUE(contains(message, "representation 'TestFwMgNoProvider' required by 'TestFwMgNeedsMissing' has no provider")) << message;

  const std::string second = errorOf<ModuleGraphError>([] {
    ModuleManager manager(configuration({{"TestFwMgA", "TestFwMgAProvider"}}), "threads.cfg");
  });
  EXPECT_TRUE(contains(second, "'TestFwMgB' required by 'TestFwMgAProvider' has no provider")) << second;
}

TEST_F(ModuleGraphTest, MissingProviderOfARepresentationThatASelectedModuleCouldProvide)
{
  // TestFwMgTwoReps could provide TestFwMgH but is selected for TestFwMgI only.
  const std::string message = errorOf<ModuleGraphError>([] {
    ModuleManager manager(configuration({{"TestFwMgI", "TestFwMgTwoReps"}, {"TestFwMgC", "TestFwMgNeedsH"}}), "threads.cfg");
  });
  EXPECT_TRUE(contains(message, "representation 'TestFwMgH' required by 'TestFwMgNeedsH' has no provider")) << message;
  // Listed the other way round.
  const std::string reversed = errorOf<ModuleGraphError>([] {
    ModuleManager manager(configuration({{"TestFwMgC", "TestFwMgNeedsH"}, {"TestFwMgI", "TestFwMgTwoReps"}}), "threads.cfg");
  });
  EXPECT_TRUE(contains(reversed, "representation 'TestFwMgH' required by 'TestFwMgNeedsH' has no provider")) << reversed;
}

TEST_F(ModuleGraphTest, DefaultRepresentationsSatisfyRequires)
{
  ModuleManager manager(configuration({{"TestFwMgF", "TestFwMgNeedsMissing"}}, {"TestFwMgNoProvider", "TestFwMgDefault"}), "threads.cfg");
  Blackboard blackboard;
  manager.instantiate(blackboard);
  manager.execute(blackboard);
  EXPECT_EQ(rep<TestFwMgF>(blackboard, "TestFwMgF").value, 42) << "default-constructed representations";
  EXPECT_TRUE(blackboard.exists("TestFwMgNoProvider"));

  // A default representation also satisfies a module that would otherwise miss its provider.
  ModuleManager withDefault(configuration({{"TestFwMgA", "TestFwMgAProvider"}}, {"TestFwMgB"}), "threads.cfg");
  Blackboard other;
  withDefault.instantiate(other);
  withDefault.execute(other);
  EXPECT_EQ(rep<TestFwMgA>(other, "TestFwMgA").value, 5);
}

TEST_F(ModuleGraphTest, UnknownProviderModule)
{
  const std::string message = errorOf<ModuleGraphError>([] {
    ModuleManager manager(configuration({{"TestFwMgB", "TestFwMgBProvider"}, {"TestFwMgA", "TestFwMgNoSuchProvider"}}), "threads.cfg");
  });
  EXPECT_EQ(message, "threads.cfg: thread Cognition: unknown module 'TestFwMgNoSuchProvider' selected as provider of 'TestFwMgA'");
}

TEST_F(ModuleGraphTest, ModuleThatDoesNotProvideTheRepresentation)
{
  const std::string message = errorOf<ModuleGraphError>([] {
    ModuleManager manager(configuration({{"TestFwMgC", "TestFwMgBProvider"}}, {}, "Motion"), "threads.cfg");
  });
  EXPECT_EQ(message, "threads.cfg: thread Motion: module 'TestFwMgBProvider' does not provide 'TestFwMgC'");
  // Requiring a representation is not providing it.
  const std::string second = errorOf<ModuleGraphError>([] {
    ModuleManager manager(configuration({{"TestFwMgB", "TestFwMgAProvider"}}), "threads.cfg");
  });
  EXPECT_EQ(second, "threads.cfg: thread Cognition: module 'TestFwMgAProvider' does not provide 'TestFwMgB'");
}

TEST_F(ModuleGraphTest, TwoProviders)
{
  const std::string message = errorOf<ModuleGraphError>([] {
    ModuleManager manager(configuration({{"TestFwMgB", "TestFwMgBProvider"}, {"TestFwMgB", "TestFwMgAltBProvider"}}), "threads.cfg");
  });
  EXPECT_EQ(message, "threads.cfg: two providers for 'TestFwMgB': TestFwMgBProvider and TestFwMgAltBProvider");
  // Also across threads.
  ThreadsConfiguration config = configuration({{"TestFwMgB", "TestFwMgBProvider"}});
  config.threads.push_back(configuration({{"TestFwMgB", "TestFwMgBProvider"}}, {}, "Motion").threads[0]);
  const std::string second = errorOf<ModuleGraphError>([&] { ModuleManager manager(config, "threads.cfg"); });
  EXPECT_EQ(second, "threads.cfg: two providers for 'TestFwMgB': TestFwMgBProvider and TestFwMgBProvider");
}

TEST_F(ModuleGraphTest, CycleNamesTheModulesInTheCycle)
{
  const std::string message = errorOf<ModuleGraphError>([] {
    ModuleManager manager(configuration({{"TestFwMgCycleRepA", "TestFwMgCycleA"}, {"TestFwMgCycleRepB", "TestFwMgCycleB"}}), "threads.cfg");
  });
  EXPECT_EQ(message, "threads.cfg: cycle in the module graph: TestFwMgCycleA -> TestFwMgCycleB -> TestFwMgCycleA");

  // A module waiting for the cycle is not part of it.
  const std::string tail = errorOf<ModuleGraphError>([] {
    ModuleManager manager(configuration({{"TestFwMgCycleRepTail", "TestFwMgCycle0Tail"}, {"TestFwMgB", "TestFwMgBProvider"},
                            {"TestFwMgCycleRepB", "TestFwMgCycleB"}, {"TestFwMgCycleRepA", "TestFwMgCycleA"}}),
      "threads.cfg");
  });
  EXPECT_EQ(tail, "threads.cfg: cycle in the module graph: TestFwMgCycleA -> TestFwMgCycleB -> TestFwMgCycleA");
  EXPECT_FALSE(contains(tail, "TestFwMgCycle0Tail")) << tail;

  const std::string ring = errorOf<ModuleGraphError>([] {
    ModuleManager manager(configuration({{"TestFwMgRingRepY", "TestFwMgRingY"}, {"TestFwMgRingRepZ", "TestFwMgRingZ"}, {"TestFwMgRingRepX", "TestFwMgRingX"}}),
      "threads.cfg");
  });
  EXPECT_EQ(ring, "threads.cfg: cycle in the module graph: TestFwMgRingX -> TestFwMgRingZ -> TestFwMgRingY -> TestFwMgRingX");
}

TEST_F(ModuleGraphTest, ThreadsConfigurationIsReadFrom2021Syntax)
{
  const std::string text =
    "defaultRepresentations = [\n"
    "  TestFwMgNoProvider,\n"
    "  TestFwMgDefault,\n"
    "];\n"
    "threads = [\n"
    "  {\n"
    "    name = Cognition;\n"
    "    priority = 1;\n"
    "    debugReceiverSize = 2800000;\n"
    "    debugSenderSize = 5200000;\n"
    "    debugSenderInfrastructureSize = 100000;\n"
    "    executionUnit = Cognition;\n"
    "    representationProviders = [\n"
    "      {representation = TestFwMgA; provider = TestFwMgAProvider;},\n"
    "      {representation = TestFwMgF; provider = TestFwMgNeedsMissing;},\n"
    "    ];\n"
    "  },\n"
    "  {\n"
    "    name = Motion;\n"
    "    priority = 50;\n"
    "    debugReceiverSize = 100000;\n"
    "    debugSenderSize = 100000;\n"
    "    debugSenderInfrastructureSize = 100000;\n"
    "    executionUnit = Motion;\n"
    "    representationProviders = [\n"
    "      {representation = TestFwMgB; provider = TestFwMgBProvider;},\n"
    "    ];\n"
    "  },\n"
    "];\n";
  ThreadsConfiguration config;
  readCfg(text, config, "threads.cfg");
  ASSERT_EQ(config.threads.size(), 2u);
  EXPECT_EQ(config.threads[1].name, "Motion");
  EXPECT_EQ(config.threads[1].priority, 50);
  EXPECT_EQ(config.threads[0].debugReceiverSize, 2800000);
  EXPECT_EQ(config.defaultRepresentations, (std::vector<std::string>{"TestFwMgNoProvider", "TestFwMgDefault"}));

  // The threads are merged into one sequential frame, ordered by requirements.
  ModuleManager manager(config, "threads.cfg");
  EXPECT_EQ(moduleNames(manager), (std::vector<std::string>{"TestFwMgNeedsMissing", "TestFwMgBProvider", "TestFwMgAProvider"}));
  Blackboard blackboard;
  manager.instantiate(blackboard);
  manager.execute(blackboard);
  EXPECT_EQ(rep<TestFwMgA>(blackboard, "TestFwMgA").value, 6);
  EXPECT_EQ(rep<TestFwMgF>(blackboard, "TestFwMgF").value, 42);
}

TEST_F(ModuleGraphTest, MalformedThreadsConfigurationIsAConfigError)
{
  ThreadsConfiguration config;
  const std::string message = errorOf<ConfigError>([&] {
    readCfg("defaultRepresentations = [];\nthreads = [{name = Cognition; priority = high;}];\n", config, "threads.cfg");
  });
  EXPECT_TRUE(contains(message, "threads.cfg:2: attribute 'threads[0].priority': 'high' is not an integer")) << message;
  EXPECT_TRUE(contains(message, "threads.cfg:2: missing attribute 'threads[0].representationProviders'")) << message;
}

TEST_F(ModuleGraphTest, DefinesParametersDefaults)
{
  ModuleManager manager(configuration({{"TestFwMgA", "TestFwMgAProvider"}, {"TestFwMgB", "TestFwMgBProvider"}}), "threads.cfg");
  Blackboard blackboard;
  manager.instantiate(blackboard);
  const auto* module = dynamic_cast<const TestFwMgAProvider*>(manager.getNodes()[1].instance.get());
  ASSERT_NE(module, nullptr);
  EXPECT_EQ(module->add, 5);
  EXPECT_EQ(module->yRange, Rangef(-2000.f, 2000.f));
  EXPECT_EQ(module->small, 7);
  EXPECT_EQ(module->list, (std::vector<int>{1, 2}));
  static_assert(std::is_base_of_v<TestFwMgAProviderModule::Parameters, TestFwMgAProvider>, "parameters are a public base");
  static_assert(std::is_base_of_v<Streamable, TestFwMgAProviderModule::Parameters>);

  // The parameters stream like any STREAMABLE.
  TestFwMgAProviderModule::Parameters parameters;
  EXPECT_EQ(FrameworkTest::writeCfg(parameters), "add = 5;\nyRange = {\n  min = -2000;\n  max = 2000;\n};\nsmall = 7;\nlist = [1, 2];\n");
}

TEST_F(ModuleGraphTest, LoadsParametersFromLowerFirstCfg)
{
  TemporaryFolder dir;
  writeFile(dir / "Config/Scenarios/Default/testFwMgLoader.cfg", "gain = 17;\nlabel = \"from the file\";\nangle = 45deg;\n");
  Settings settings;
  Global::Scope global(settings, dir / "Config");
  ModuleManager manager(configuration({{"TestFwMgG", "TestFwMgLoader"}}), "threads.cfg");
  Blackboard blackboard;
  manager.instantiate(blackboard);
  const auto* module = dynamic_cast<const TestFwMgLoader*>(manager.getNodes()[0].instance.get());
  ASSERT_NE(module, nullptr);
  EXPECT_EQ(module->gain, 17);
  EXPECT_EQ(module->label, "from the file");
  EXPECT_FLOAT_EQ(module->angle, pi / 4.f);
  manager.execute(blackboard);
  EXPECT_EQ(rep<TestFwMgG>(blackboard, "TestFwMgG").value, 17);
  EXPECT_EQ(rep<TestFwMgG>(blackboard, "TestFwMgG").label, "from the file");
}

TEST_F(ModuleGraphTest, LoadsParametersErrors)
{
  TemporaryFolder dir;
  Settings settings;
  Global::Scope global(settings, dir / "Config");
  ModuleManager manager(configuration({{"TestFwMgG", "TestFwMgLoader"}}), "threads.cfg");
  Blackboard blackboard;
  const std::string missing = errorOf<ConfigError>([&] { manager.instantiate(blackboard); });
  EXPECT_TRUE(FrameworkTest::startsWith(missing, "testFwMgLoader.cfg: parameter file of TestFwMgLoader not found; searched:")) << missing;
  EXPECT_TRUE(contains(missing, dir / "Config/Scenarios/Default/")) << missing;

  writeFile(dir / "Config/Robots/Default/testFwMgLoader.cfg", "gain = 17;\nlabel = x;\nangle = 45 degrees;\nunused = 1;\n");
  const std::string malformed = errorOf<ConfigError>([&] { manager.instantiate(blackboard); });
  const std::string file = dir / "Config/Robots/Default/testFwMgLoader.cfg";
  EXPECT_EQ(malformed, file + ":3: attribute 'angle': '45 degrees' is not an angle (a number with optional suffix deg, rad or pi)\n" + file + ":4: unknown attribute 'unused'");
}

TEST_F(ModuleGraphTest, LowerFirstName)
{
  EXPECT_EQ(lowerFirstName("LEDHandler"), "ledHandler");
  EXPECT_EQ(lowerFirstName("FieldBallProvider"), "fieldBallProvider");
  EXPECT_EQ(lowerFirstName("GameplayCard"), "gameplayCard");
  EXPECT_EQ(lowerFirstName("CodeReleaseKickAtGoalCard"), "codeReleaseKickAtGoalCard");
  EXPECT_EQ(lowerFirstName("NAOProvider"), "naoProvider");
  EXPECT_EQ(lowerFirstName("IMUCalibrationCard"), "imuCalibrationCard");
  EXPECT_EQ(lowerFirstName("TestFwMgLoader"), "testFwMgLoader");
  EXPECT_EQ(lowerFirstName("X"), "x");
  EXPECT_EQ(lowerFirstName("XY"), "xY") << "a leading run of capitals is lowered except its last letter";
  EXPECT_EQ(lowerFirstName("ABC"), "abC");
  EXPECT_EQ(lowerFirstName("AB1"), "aB1");
  EXPECT_EQ(lowerFirstName("A1B"), "a1B");
  EXPECT_EQ(lowerFirstName("already"), "already");
  EXPECT_EQ(lowerFirstName(""), "");
}
