/**
 * @file Tests/Unit/Simulation/Match/MatchSnapshotTest.cpp
 *
 * Whole-match snapshots: a match and any copy of it, played on to the end, write byte-identical
 * logs, on one thread or several; a module whose copy forgets its state is caught by name.
 */

#include "Simulation/Match/MatchSnapshot.h"
#include "Platform/File.h"
#include "Simulation/Match/MatchRecorder.h"
#include "Simulation/Match/MatchReport.h"
#include "Simulation/World/SimRandom.h"
#include "Unit/Simulation/World/SimTestSupport.h"
#include "Unit/TemporaryFolder.h"
#include "Tools/Module/Module.h"
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <thread>

STREAMABLE(TestSnapCount,
{,
  (int)(0) count,
});

/** Counts its frames, and its copy starts again from zero: a module that forgets its state. */
MODULE(TestSnapForgetfulProvider,
{,
  PROVIDES(TestSnapCount),
});

class TestSnapForgetfulProvider : public TestSnapForgetfulProviderBase
{
public:
  TestSnapForgetfulProvider() = default;
  TestSnapForgetfulProvider(const TestSnapForgetfulProvider& other) : TestSnapForgetfulProviderBase(other) {}

private:
  int frames = 0;
  void update(TestSnapCount& count) override { count.count = ++frames; }
};

MAKE_MODULE(TestSnapForgetfulProvider, infrastructure);

namespace
{
  struct Configuration
  {
    std::array<std::string, 2> scenarios;
    std::uint64_t seed;
  };

  MatchSetup setupOf(const Configuration& configuration, const std::string& configDirectory = SimTest::configDirectory)
  {
    MatchSetup setup;
    setup.scene = SimTest::defaultScene;
    setup.configDirectory = configDirectory;
    setup.scenarios = configuration.scenarios;
    setup.seed = configuration.seed;
    setup.halfDuration = 20000;
    return setup;
  }

  /** Records a match from where it is to its end and returns the log's bytes. */
  std::string playToTheEnd(Match& match)
  {
    const TemporaryFolder folder;
    const std::string path = folder.path("continuation.log");
    MatchRecorder recorder(path, match, "MatchSnapshotTest");
    for(bool goesOn = !match.isOver(); goesOn;)
    {
      goesOn = match.step();
      recorder.record(match);
    }
    recorder.close(match);
    std::string bytes;
    EXPECT_TRUE(File::readText(path, bytes));
    return bytes + MatchReport::json(match).dump();
  }

  /** Plays a match to a random time (seeded by the configuration) and leaves it there. */
  std::unique_ptr<Match> matchAtARandomTime(const Configuration& configuration, std::uint64_t draw)
  {
    auto match = std::make_unique<Match>(setupOf(configuration), SimTest::model());
    SimRandom random(configuration.seed * 1000 + draw);
    const unsigned until = 1000u + static_cast<unsigned>(random.uniform() * 40000.f);
    while(match->state().time < until && match->step())
      continue;
    return match;
  }

  const std::vector<Configuration> configurations = {
    {{"Default", "Default"}, 3},
    {{"MCSDA", "DirectAttack"}, 7},
    {{"MCSDA", "PassingAttack"}, 11},
    {{"DirectAttack", "MCSDA"}, 19},
  };
}

TEST(MatchSnapshotTest, ACopyPlaysOnExactlyAsTheOriginal)
{
  for(const Configuration& configuration : configurations)
    for(std::uint64_t draw = 0; draw < 2; ++draw)
    {
      const std::unique_ptr<Match> original = matchAtARandomTime(configuration, draw);
      const unsigned at = original->state().time;
      const MatchSnapshot snapshot(*original);
      const std::unique_ptr<Match> copy = snapshot.start();
      const std::string expected = playToTheEnd(*original);
      ASSERT_GT(expected.size(), 10000u);
      EXPECT_TRUE(playToTheEnd(*copy) == expected) << configuration.scenarios[0] << " vs " << configuration.scenarios[1] << ", seed " << configuration.seed << ", snapshot at " << at << " ms";
      EXPECT_EQ(snapshot.match().state().time, at) << "the snapshot itself does not move on";
    }
}

TEST(MatchSnapshotTest, CopiesPlayedOnOtherThreadsAreIdentical)
{
  const Configuration& configuration = configurations[1];
  const std::unique_ptr<Match> original = matchAtARandomTime(configuration, 5);
  const MatchSnapshot snapshot(*original);
  std::string a, b;
  // Both threads start their copies from the one snapshot at the same time.
  std::thread ta([&] {
    const std::unique_ptr<Match> copy = snapshot.start();
    a = playToTheEnd(*copy);
  });
  std::thread tb([&] {
    const std::unique_ptr<Match> copy = snapshot.start();
    b = playToTheEnd(*copy);
  });
  const std::string expected = playToTheEnd(*original);
  ta.join();
  tb.join();
  EXPECT_TRUE(a == expected) << "thread A differs";
  EXPECT_TRUE(b == expected) << "thread B differs";
}

TEST(MatchSnapshotTest, ReseededCopiesAreOtherFuturesOfTheSameState)
{
  const std::unique_ptr<Match> original = matchAtARandomTime(configurations[0], 1);
  const MatchSnapshot snapshot(*original);
  auto reseeded = [&](std::uint64_t seed) {
    const std::unique_ptr<Match> copy = snapshot.start();
    SimRandom random(seed);
    copy->reseed(random);
    return playToTheEnd(*copy);
  };
  const std::string first = reseeded(1);
  EXPECT_TRUE(reseeded(1) == first);
  EXPECT_FALSE(reseeded(2) == first);
  EXPECT_FALSE(playToTheEnd(*snapshot.start()) == first);
}

TEST(MatchSnapshotTest, VerifyPassesForTheShippedModules)
{
  for(const Configuration& configuration : configurations)
  {
    const std::unique_ptr<Match> match = matchAtARandomTime(configuration, 3);
    EXPECT_NO_THROW(MatchSnapshots::verify(*match, 90)) << configuration.scenarios[0] << " vs " << configuration.scenarios[1];
  }
}

TEST(MatchSnapshotTest, AModuleWhoseCopyForgetsItsStateFailsLoudly)
{
  // A configuration folder like Config/, with a scenario whose module graph has the forgetful module.
  const TemporaryFolder folder;
  const std::filesystem::path config = folder.path("Config");
  std::filesystem::create_directories(config / "Scenarios" / "Forgetful");
  for(const auto& entry : std::filesystem::directory_iterator(SimTest::configDirectory))
    if(entry.path().filename() != "Scenarios")
      std::filesystem::create_directory_symlink(entry.path(), config / entry.path().filename());
  for(const auto& entry : std::filesystem::directory_iterator(SimTest::configDirectory + "/Scenarios"))
    std::filesystem::create_directory_symlink(entry.path(), config / "Scenarios" / entry.path().filename());
  std::string threads;
  ASSERT_TRUE(File::readText(SimTest::configDirectory + "/Scenarios/Default/threads.cfg", threads));
  const std::string anchor = "representationProviders = [";
  const std::size_t at = threads.find(anchor);
  ASSERT_NE(at, std::string::npos);
  threads.insert(at + anchor.size(), "\n      {representation = TestSnapCount; provider = TestSnapForgetfulProvider;},");
  std::ofstream(config / "Scenarios" / "Forgetful" / "threads.cfg") << threads;

  Match match(setupOf({{"Forgetful", "Default"}, 5}, config.string()), SimTest::model());
  for(int i = 0; i < 100; ++i)
    match.step();
  try
  {
    MatchSnapshots::verify(match, 5);
    FAIL() << "the forgetful module was not noticed";
  }
  catch(const SnapshotMismatch& error)
  {
    const std::string message = error.what();
    EXPECT_NE(message.find("TestSnapCount"), std::string::npos) << message;
    EXPECT_NE(message.find("TestSnapForgetfulProvider"), std::string::npos) << message;
    EXPECT_NE(message.find("team 1"), std::string::npos) << message;
  }

  // Its copy does not keep the count, so the continuations differ from the original.
  Match other(setupOf({{"Forgetful", "Default"}, 5}, config.string()), SimTest::model());
  for(int i = 0; i < 100; ++i)
    other.step();
  const std::unique_ptr<Match> copy = MatchSnapshot(other).start();
  for(int i = 0; i < 10; ++i)
  {
    other.step();
    copy->step();
  }
  EXPECT_NE(MatchSnapshots::firstDifference(other, *copy), "");
}
