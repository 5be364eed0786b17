/**
 * @file OpponentDefenderObserverTest.cpp
 *
 * Tests of the recognition heuristic: the velocity fit (also on time-correlated noise) and the
 * classification into the five actions, the class margin, mirroring of the state; the module on
 * synthetic obstacles: a clear move is recognised, a period near a class border is rejected, the
 * identification rule (band, line, goalkeeper gap, robots told apart through team messages), and
 * a momentary pick of another robot does not take over the track.
 */

#include "Unit/Modules/BehaviorControl/BaselineTestSupport.h"
#include "Modules/BehaviorControl/OpponentDefenderObserver/OpponentDefenderObserver.h"
#include "Representations/Modeling/ObstacleModel.h"
#include "Representations/MotionControl/OdometryData.h"
#include <gtest/gtest.h>
#include <cmath>
#include <cstdint>

TEST(OpponentDefenderObserverTest, ClassifiesByDominantAxisAndStandSpeed)
{
  EXPECT_EQ(OpponentDefenderObserver::classify(Vector2f(30.f, 30.f), 60.f), DefenderAction::stand);
  EXPECT_EQ(OpponentDefenderObserver::classify(Vector2f(200.f, 50.f), 60.f), DefenderAction::moveUp);
  EXPECT_EQ(OpponentDefenderObserver::classify(Vector2f(-200.f, 150.f), 60.f), DefenderAction::moveDown);
  EXPECT_EQ(OpponentDefenderObserver::classify(Vector2f(20.f, 150.f), 60.f), DefenderAction::moveLeft);
  EXPECT_EQ(OpponentDefenderObserver::classify(Vector2f(-100.f, -101.f), 60.f), DefenderAction::moveRight);
}

TEST(OpponentDefenderObserverTest, FitsTheVelocityOfNoisyLinearMotion)
{
  std::vector<unsigned> times;
  std::vector<Vector2f> positions;
  for(int i = 0; i < 15; ++i)
  {
    times.push_back(1000u + static_cast<unsigned>(i * 33));
    const float noise = (i % 2 ? 30.f : -30.f);
    positions.push_back(Vector2f(500.f, -200.f) + Vector2f(150.f, -40.f) * (static_cast<float>(i * 33) / 1000.f) + Vector2f(noise, -noise));
  }
  const Vector2f velocity = OpponentDefenderObserver::fitVelocity(times, positions);
  EXPECT_NEAR(velocity.x(), 150.f, 30.f);
  EXPECT_NEAR(velocity.y(), -40.f, 30.f);
  EXPECT_EQ(OpponentDefenderObserver::fitVelocity({5u}, {Vector2f(1.f, 1.f)}), Vector2f::Zero());
}

TEST(OpponentDefenderObserverTest, MirroredStateReadsAsOwnFrame)
{
  DefenderFeatures ours;
  ours.robot = Vector2f(3000.f, 500.f); // the opponent defender near its goal at positive x
  ours.ball = Vector2f(1000.f, -800.f);
  ours.ballVelocity = Vector2f(200.f, 0.f);
  const DefenderFeatures theirs = ours.mirrored();
  EXPECT_EQ(theirs.robot, Vector2f(-3000.f, -500.f)) << "in its own frame it is near its own goal";
  EXPECT_EQ(theirs.ball, Vector2f(-1000.f, 800.f));
  EXPECT_EQ(theirs.ballVelocity, Vector2f(-200.f, 0.f)) << "the ball comes towards its goal";
  EXPECT_EQ(theirs.mirrored().robot, ours.robot);
}

TEST(OpponentDefenderObserverTest, DistanceToTheBallGoalLine)
{
  const Vector2f ball(0.f, 0.f), goal(4500.f, 0.f);
  EXPECT_FLOAT_EQ(OpponentDefenderObserver::distanceToSegment(Vector2f(2000.f, 300.f), ball, goal), 300.f);
  EXPECT_FLOAT_EQ(OpponentDefenderObserver::distanceToSegment(Vector2f(5000.f, 0.f), ball, goal), 500.f) << "beyond the goal: to the end point";
  EXPECT_FLOAT_EQ(OpponentDefenderObserver::distanceToSegment(Vector2f(-300.f, 400.f), ball, goal), 500.f) << "behind the ball";
  EXPECT_FLOAT_EQ(OpponentDefenderObserver::distanceToSegment(Vector2f(3.f, 4.f), ball, ball), 5.f);
}

TEST(OpponentDefenderObserverTest, ClassMarginIsTheDistanceToTheNearestBorder)
{
  EXPECT_FLOAT_EQ(OpponentDefenderObserver::classMargin(Vector2f(0.f, 20.f), 60.f), 40.f) << "inside the stand circle";
  EXPECT_FLOAT_EQ(OpponentDefenderObserver::classMargin(Vector2f(80.f, 0.f), 60.f), 20.f) << "just outside it";
  EXPECT_NEAR(OpponentDefenderObserver::classMargin(Vector2f(200.f, 100.f), 60.f), 100.f / std::sqrt(2.f), 1e-3f) << "from the 45-degree line";
  EXPECT_NEAR(OpponentDefenderObserver::classMargin(Vector2f(-150.f, 150.f), 60.f), 0.f, 1e-3f) << "on the border";
}

namespace
{
  /** A deterministic standard normal draw (Box-Muller on a 64-bit LCG), the same on every platform. */
  struct Normal
  {
    std::uint64_t state = 12345;
    float uniform()
    {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      return (static_cast<float>(state >> 40) + 0.5f) / 16777216.f;
    }
    float operator()() { return std::sqrt(-2.f * std::log(uniform())) * std::cos(6.2831853f * uniform()); }
  };
}

/**
 * The obstacle error of the simulation (sigma 40 mm, time-correlated with 1 s): the fit over the
 * period with 500 ms before and after it (the shipped window) estimates the period's velocity clearly better than a
 * fit over the period alone, and the error stays well below the speeds that the margins assume.
 */
TEST(OpponentDefenderObserverTest, TheLongerWindowHalvesTheVelocityErrorOfCorrelatedNoise)
{
  Normal normal;
  const float sigma = 40.f, tau = 1.f, dt = 1.f / 30.f;
  const float a = std::exp(-dt / tau), b = sigma * std::sqrt(1.f - a * a);
  double periodOnly = 0.0, window = 0.0;
  const int trials = 400;
  for(int trial = 0; trial < trials; ++trial)
  {
    Vector2f error(normal() * sigma, normal() * sigma);
    const Vector2f velocity(150.f * std::cos(0.1f * trial), 150.f * std::sin(0.1f * trial)); // mm/s
    std::vector<unsigned> allTimes, periodTimes;
    std::vector<Vector2f> allPositions, periodPositions;
    for(int i = 0; i <= 45; ++i) // 1.5 s: 500 ms before, the period, 500 ms after
    {
      const unsigned time = 10000u + static_cast<unsigned>(i * 1000 / 30);
      error = error * a + Vector2f(normal(), normal()) * b;
      const Vector2f position = velocity * (static_cast<float>(time) / 1000.f) + error;
      allTimes.push_back(time);
      allPositions.push_back(position);
      if(i >= 15 && i <= 30)
      {
        periodTimes.push_back(time);
        periodPositions.push_back(position);
      }
    }
    periodOnly += (OpponentDefenderObserver::fitVelocity(periodTimes, periodPositions) - velocity).squaredNorm() / 2.0;
    window += (OpponentDefenderObserver::fitVelocity(allTimes, allPositions) - velocity).squaredNorm() / 2.0;
  }
  const double periodOnlyRms = std::sqrt(periodOnly / trials), windowRms = std::sqrt(window / trials);
  EXPECT_GT(periodOnlyRms, 60.0) << "half a second of this noise is not enough for the 60 mm/s stand threshold";
  EXPECT_LT(windowRms, 0.6 * periodOnlyRms) << windowRms << " vs " << periodOnlyRms;
  EXPECT_LT(windowRms, 45.0);
}

TEST(OpponentDefenderObserverTest, FitPositionIsTheLineAtTheTime)
{
  const std::vector<unsigned> times = {1000u, 1100u, 1200u};
  const std::vector<Vector2f> positions = {Vector2f(0.f, 0.f), Vector2f(10.f, -20.f), Vector2f(20.f, -40.f)};
  const Vector2f start = OpponentDefenderObserver::fitPosition(times, positions, 1000u);
  EXPECT_NEAR(start.x(), 0.f, 1e-3f);
  EXPECT_NEAR(start.y(), 0.f, 1e-3f);
  const Vector2f later = OpponentDefenderObserver::fitPosition(times, positions, 1300u);
  EXPECT_NEAR(later.x(), 30.f, 1e-3f);
  EXPECT_NEAR(later.y(), -60.f, 1e-3f);
}

namespace
{
  /**
   * A robot of the Default team at (2500, 0) facing the opponent goal, seeing the ball at
   * (1000, 0), the opponent goalkeeper at its goal and the robots it is given; it collects the
   * demonstrations its observer makes.
   */
  struct Watcher
  {
    BaselineRobot robot{4};
    std::vector<DefenderDemonstration> made;
    unsigned count = 0;

    Watcher()
    {
      robot.setPose(Pose2f(0.f, 2500.f, 0.f));
      static_cast<Pose2f&>(robot.robot.get<OdometryData>("OdometryData")) = Pose2f(0.f, 2500.f, 0.f);
      robot.seeBall(Vector2f(1000.f, 0.f));
    }

    /**
     * One frame in which the robot sees the opponents at these field positions (the goalkeeper is
     * added), as obstacles of this type (someRobot: too far away to be told apart).
     */
    void see(const std::vector<Vector2f>& opponents, Obstacle::Type type = Obstacle::opponent)
    {
      ObstacleModel& model = robot.robot.get<ObstacleModel>("ObstacleModel");
      model.obstacles.clear();
      std::vector<Vector2f> all = opponents;
      all.push_back(Vector2f(4300.f, 0.f));
      for(std::size_t i = 0; i < all.size(); ++i)
      {
        const Vector2f relative = all[i] - Vector2f(2500.f, 0.f);
        model.obstacles.emplace_back(Matrix2f::Identity() * 1600.f, relative, relative, relative, Vector2f::Zero(), robot.time + 33, i + 1 < all.size() ? type : Obstacle::opponent);
      }
      for(Teammate& teammate : robot.teamData().teammates)
        teammate.timeWhenLastPacketReceived = robot.time + 33; // its messages keep coming
      robot.play();
      const DefenderDemonstrations& demonstrations = robot.robot.get<DefenderDemonstrations>("DefenderDemonstrations");
      if(demonstrations.count != count)
      {
        count = demonstrations.count;
        made.push_back(demonstrations.latest);
      }
    }
  };
}

TEST(OpponentDefenderObserverTest, RecognisesAClearMoveInTheOpponentsFrame)
{
  Watcher watcher;
  Vector2f defender(3200.f, 400.f);
  for(int frame = 0; frame < 150; ++frame) // 5 s at 200 mm/s towards -y (field)
  {
    defender.y() -= 200.f * 0.033f;
    watcher.see({defender});
  }
  ASSERT_GE(watcher.made.size(), 6u);
  for(const DefenderDemonstration& demonstration : watcher.made)
  {
    EXPECT_EQ(demonstration.action, DefenderAction::moveLeft) << "-y in our frame is +y in its own";
    EXPECT_NEAR(demonstration.velocity.y(), 200.f, 5.f);
    EXPECT_NEAR(demonstration.features.robot.x(), -3200.f, 5.f) << "its own frame";
    EXPECT_EQ(demonstration.end - demonstration.start, 500u / 33u * 33u + 33u);
  }
}

TEST(OpponentDefenderObserverTest, GatingRejectsPeriodsNearAClassBorder)
{
  // Along the 45-degree border, and just above the stand speed: no class is certain.
  for(const Vector2f& velocity : {Vector2f(150.f, 148.f), Vector2f(65.f, 0.f)})
  {
    Watcher watcher;
    Vector2f defender(3200.f, 0.f);
    for(int frame = 0; frame < 150; ++frame)
    {
      defender -= velocity * 0.033f;
      watcher.see({defender});
    }
    EXPECT_EQ(watcher.made.size(), 0u) << velocity.transpose();
  }
}

TEST(OpponentDefenderObserverTest, TwoRobotsOnTheLineAboutAsNearToTheGoalGiveNoDemonstrations)
{
  // Two opponents near the ball-goal line, 1300 mm from the goal: which one is the defender?
  Watcher watcher;
  for(int frame = 0; frame < 150; ++frame)
    watcher.see({Vector2f(3200.f, 250.f), Vector2f(3240.f, -250.f)});
  EXPECT_EQ(watcher.made.size(), 0u);

  // The other one farther out (a supporter), clearly: the periods of the nearer one count (it stands).
  Watcher clear;
  for(int frame = 0; frame < 150; ++frame)
    clear.see({Vector2f(2200.f, 250.f), Vector2f(3240.f, -250.f)});
  ASSERT_GE(clear.made.size(), 6u);
  for(const DefenderDemonstration& demonstration : clear.made)
  {
    EXPECT_EQ(demonstration.action, DefenderAction::stand);
    EXPECT_NEAR(demonstration.features.robot.x(), -3240.f, 1.f) << "the nearer one, in its own frame";
    EXPECT_NEAR(demonstration.features.robot.y(), 250.f, 1.f);
  }
}

TEST(OpponentDefenderObserverTest, ARobotOffTheLineOrBesideTheGoalkeeperIsNotTheDefender)
{
  Watcher offTheLine; // 600 mm beside the line from the ball to the goal
  Watcher besideKeeper; // 500 mm in front of the goalkeeper: it may be the goalkeeper that came out
  Watcher onTheLine;
  for(int frame = 0; frame < 150; ++frame)
  {
    offTheLine.see({Vector2f(3200.f, 600.f)});
    besideKeeper.see({Vector2f(3800.f, 0.f)});
    onTheLine.see({Vector2f(3200.f, 300.f)});
  }
  EXPECT_EQ(offTheLine.made.size(), 0u);
  EXPECT_EQ(besideKeeper.made.size(), 0u);
  EXPECT_GE(onTheLine.made.size(), 6u);
}

TEST(OpponentDefenderObserverTest, ARobotTooFarToBeToldApartIsAnOpponentUnlessATeammateSaysItIsThere)
{
  // Seen as someRobot: with no teammate's message placing anybody there, it counts as an opponent.
  Watcher unknown;
  for(int frame = 0; frame < 150; ++frame)
    unknown.see({Vector2f(3200.f, 300.f)}, Obstacle::someRobot);
  EXPECT_GE(unknown.made.size(), 6u);
  // A teammate reports being 200 mm from there: it is that teammate, and nobody is the defender.
  Watcher teammateThere;
  teammateThere.robot.addTeammate(3, Pose2f(0.f, 3300.f, 450.f));
  for(int frame = 0; frame < 150; ++frame)
    teammateThere.see({Vector2f(3200.f, 300.f)}, Obstacle::someRobot);
  EXPECT_EQ(teammateThere.made.size(), 0u);
}

TEST(OpponentDefenderObserverTest, AMomentaryPickOfAnotherRobotDoesNotTakeOverTheTrack)
{
  // The defender stands on the line for 3 s; then for 0.66 s another opponent stands on the line
  // clearly nearer to the goal (the rule points at it), then it leaves. The defender's track keeps
  // its evidence: every demonstration is of the defender, also of the periods in between.
  Watcher watcher;
  const Vector2f defender(2600.f, 0.f);
  for(int frame = 0; frame < 90; ++frame)
    watcher.see({defender});
  const std::size_t before = watcher.made.size();
  ASSERT_GE(before, 2u);
  for(int frame = 0; frame < 20; ++frame)
    watcher.see({defender, Vector2f(3650.f, 0.f)});
  for(int frame = 0; frame < 60; ++frame)
    watcher.see({defender});
  ASSERT_GE(watcher.made.size(), before + 4u) << "the periods with the other robot in sight count too";
  for(const DefenderDemonstration& demonstration : watcher.made)
  {
    EXPECT_NEAR(demonstration.features.robot.x(), -2600.f, 1.f) << "always the defender";
    EXPECT_EQ(demonstration.action, DefenderAction::stand);
  }
}
