/**
 * @file MatchTest.cpp
 *
 * Tests of whole matches: the same seed gives the same match (also with two matches on two
 * threads at once), another seed another one; robots play (the ball is touched, both teams
 * move to legal positions); nobody leaves the carpet.
 */

#include "Simulation/Match/Match.h"
#include "Platform/File.h"
#include "Simulation/Match/MatchLogReader.h"
#include "Simulation/Match/MatchRecorder.h"
#include "Simulation/Match/MatchReport.h"
#include "Simulation/World/SimReferee.h"
#include "Tools/Streams/SimpleMap.h"
#include "Unit/Simulation/World/SimTestSupport.h"
#include "Unit/ModifiedConfig.h"
#include "Unit/TemporaryFolder.h"
#include <gtest/gtest.h>
#include <filesystem>
#include <thread>

namespace
{
  MatchSetup shortMatch(std::uint64_t seed)
  {
    MatchSetup setup;
    setup.scene = SimTest::defaultScene;
    setup.configDirectory = SimTest::configDirectory;
    setup.seed = seed;
    setup.halfDuration = 45000;
    return setup;
  }

  /** Everything a match leaves behind, as text. */
  std::string fingerprint(const Match& match)
  {
    std::string text = MatchReport::json(match).dump();
    const WorldState& state = match.state();
    char buffer[96];
    for(int i = 0; i < state.robotCount; ++i)
    {
      std::snprintf(buffer, sizeof(buffer), "%a %a %a\n", state.robots[i].pose.translation.x(), state.robots[i].pose.translation.y(), static_cast<float>(state.robots[i].pose.rotation));
      text += buffer;
    }
    std::snprintf(buffer, sizeof(buffer), "%a %a %u\n", state.ball.position.x(), state.ball.position.y(), state.time);
    return text + buffer;
  }

  std::string play(std::uint64_t seed)
  {
    Match match(shortMatch(seed));
    match.run();
    return fingerprint(match);
  }

  /** Plays a match with a log and returns the log's bytes. */
  std::string playLogged(std::uint64_t seed, const std::string& name)
  {
    const TemporaryFolder folder;
    const std::string path = folder.path(name);
    Match match(shortMatch(seed));
    MatchRecorder recorder(path, match, "MatchTest");
    for(bool goesOn = true; goesOn;)
    {
      goesOn = match.step();
      recorder.record(match);
    }
    recorder.close(match);
    std::string bytes;
    EXPECT_TRUE(File::readText(path, bytes));
    std::filesystem::remove(path);
    return bytes;
  }
}

TEST(MatchTest, SameSeedSameMatchAlsoOnTwoThreads)
{
  const std::string first = play(11);
  EXPECT_EQ(first, play(11));
  std::string a, b;
  std::thread ta([&a] { a = play(11); });
  std::thread tb([&b] { b = play(11); });
  ta.join();
  tb.join();
  EXPECT_EQ(a, first);
  EXPECT_EQ(b, first);
  EXPECT_NE(play(12), first);
}

TEST(MatchTest, RobotsPlayAndStayOnTheCarpet)
{
  Match match(shortMatch(5));
  const SimModel& model = match.model();
  int touches = 0;
  while(match.step())
  {
    for(const SimEvent& event : match.events())
      touches += event.type == SimEvent::touch || event.type == SimEvent::kick;
    for(int i = 0; i < match.state().robotCount; ++i)
    {
      const Vector2f& p = match.state().robots[i].pose.translation;
      ASSERT_LE(std::abs(p.x()), model.field.xPosOpponentFieldBorder) << model.robots[i].name;
      ASSERT_LE(std::abs(p.y()), model.field.yPosLeftFieldBorder) << model.robots[i].name;
    }
  }
  EXPECT_TRUE(match.isOver());
  EXPECT_GT(touches, 0);
  EXPECT_EQ(match.statistics().playingTime(), 2u * 45000u);
  EXPECT_GT(match.frames(), 30u * 90u) << "behaviour at 30 Hz";
}

TEST(MatchTest, SameSeedGivesAByteIdenticalLogAlsoOnTwoThreads)
{
  const std::string first = playLogged(21, "mcsdaMatchTestA.log");
  ASSERT_GT(first.size(), 10000u);
  std::string a, b;
  std::thread ta([&a] { a = playLogged(21, "mcsdaMatchTestB.log"); });
  std::thread tb([&b] { b = playLogged(21, "mcsdaMatchTestC.log"); });
  ta.join();
  tb.join();
  EXPECT_TRUE(a == first) << "thread A differs";
  EXPECT_TRUE(b == first) << "thread B differs";
  EXPECT_FALSE(playLogged(22, "mcsdaMatchTestD.log") == first);
}

TEST(MatchTest, LogHoldsEveryFrameAndTheResult)
{
  const TemporaryFolder folder;
  const std::string path = folder.path("mcsdaMatchTestE.log");
  Match match(shortMatch(3));
  {
    MatchRecorder recorder(path, match, "MatchTest");
    for(bool goesOn = true; goesOn;)
    {
      goesOn = match.step();
      recorder.record(match);
    }
    recorder.close(match);
  }
  const MatchLog log = MatchLogReader::read(path);
  EXPECT_EQ(log.frames.size(), match.frames() + 1u) << "the start and every behaviour frame";
  EXPECT_EQ(log.header.robots.size(), 10u);
  EXPECT_EQ(log.end.score[0], match.state().game.score[0]);
  EXPECT_EQ(log.end.time, match.state().time);
  EXPECT_FALSE(log.events.empty());
  EXPECT_FALSE(log.frames.back().robots[3].skill.empty());
  std::filesystem::remove(path);
}

TEST(MatchTest, RobotsWalkToLegalKickOffPositionsInReady)
{
  for(const std::uint64_t seed : {1u, 2u})
  {
    Match match(shortMatch(seed));
    int placements = 0;
    while(match.state().game.state != STATE_SET && match.step())
      for(const SimEvent& event : match.events())
        placements += event.type == SimEvent::placement;
    ASSERT_EQ(match.state().game.state, STATE_SET);
    EXPECT_EQ(placements, 0) << "nobody had to be placed by the referee";
    for(int i = 0; i < match.state().robotCount; ++i)
    {
      const int team = match.model().robots[i].team;
      EXPECT_TRUE(SimReferee::isLegalKickOffPosition(match.model(), team, team == match.state().game.kickingTeam, match.state().robots[i].pose.translation))
        << match.model().robots[i].name << " at " << match.state().robots[i].pose.translation.transpose();
      EXPECT_LT(std::abs(match.state().robots[i].pose.translation.y()), match.model().field.yPosLeftSideline - 200.f) << "walked in from the sideline";
    }
  }
}

TEST(MatchTest, AScenarioWithAnotherDefenderNumberIsAConfigError)
{
  // The statistics and the trainer take one defender number (defenderPolicyProvider.cfg of Default) for both teams.
  ModifiedConfig config;
  const std::string file = config.file("Scenarios/HighPress/defenderPolicyProvider.cfg");
  std::filesystem::copy_file(config.file("Scenarios/Default/defenderPolicyProvider.cfg"), file);
  config.set("Scenarios/HighPress/defenderPolicyProvider.cfg", "defenderNumber", "3");
  MatchSetup setup = shortMatch(1);
  setup.configDirectory = config.directory();
  setup.scenarios = {"Default", "HighPress"};
  try
  {
    Match match(setup);
    FAIL() << "no error";
  }
  catch(const ConfigError& error)
  {
    EXPECT_EQ(std::string(error.what()), file + ": defenderNumber = 3 in scenario 'HighPress', but 2 in Default: the match statistics and the trainer take one defender number for every team");
  }
  setup.scenarios = {"Default", "Default"};
  EXPECT_NO_THROW(Match{setup});
}
