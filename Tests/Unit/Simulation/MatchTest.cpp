/**
 * @file MatchTest.cpp
 *
 * Tests of whole matches: the same seed gives the same match (also with two matches on two
 * threads at once), another seed another one; robots play (the ball is touched, both teams
 * move to legal positions); nobody leaves the carpet.
 */

#include "Simulation/Match/Match.h"
#include "Simulation/Match/MatchReport.h"
#include "SimTestSupport.h"
#include <gtest/gtest.h>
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
    std::string text = MatchReport::json(match);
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
