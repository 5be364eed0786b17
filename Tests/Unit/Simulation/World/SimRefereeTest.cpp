/**
 * @file SimRefereeTest.cpp
 *
 * Tests of the simulated referee: a ball between the posts over the goal line scores once,
 * outs restart where the rules say, the state sequence and its timing, manual placement in
 * SET, keeping the other team away in set plays, leaving the field, the halves.
 */

#include "Unit/Simulation/World/SimTestSupport.h"
#include "Simulation/World/SimReferee.h"
#include <gtest/gtest.h>

using SimTest::model;

namespace
{
  /** Steps the world and collects its events. */
  std::vector<SimEvent> run(WorldState& state, int steps)
  {
    std::vector<SimEvent> events;
    for(int i = 0; i < steps; ++i)
      SimWorld::step(model(), state, &events);
    return events;
  }

  int count(const std::vector<SimEvent>& events, SimEvent::Type type)
  {
    return static_cast<int>(std::count_if(events.begin(), events.end(), [type](const SimEvent& event) { return event.type == type; }));
  }
}

TEST(SimRefereeTest, BallBetweenThePostsScoresOnce)
{
  WorldState state = SimTest::emptyPlayingWorld();
  state.ball.position = Vector2f(3500.f, 300.f);
  state.ball.velocity = Vector2f(2000.f, 0.f);
  state.ball.lastTouch = 2; // robot3 of the first team
  state.ball.lastTouchTime = 1;
  const std::vector<SimEvent> events = run(state, 300);
  EXPECT_EQ(count(events, SimEvent::goal), 1);
  EXPECT_EQ(state.game.score[0], 1);
  EXPECT_EQ(state.game.score[1], 0);
  EXPECT_EQ(state.game.state, STATE_READY);
  EXPECT_EQ(state.game.kickingTeam, 1) << "the conceding team kicks off";
  EXPECT_EQ(state.ball.position, Vector2f::Zero());
}

TEST(SimRefereeTest, GoalNeedsTheWholeBallOverTheLine)
{
  const FieldDimensions& f = model().field;
  const float line = f.xPosOpponentGroundLine + f.fieldLinesWidth / 2.f + model().ballRadius;
  EXPECT_EQ(SimReferee::scoringTeam(model(), Vector2f(line - 1.f, 0.f)), -1);
  EXPECT_EQ(SimReferee::scoringTeam(model(), Vector2f(line + 1.f, 0.f)), 0);
  EXPECT_EQ(SimReferee::scoringTeam(model(), Vector2f(-line - 1.f, 700.f)), 1);
  EXPECT_EQ(SimReferee::scoringTeam(model(), Vector2f(line + 1.f, f.yPosLeftGoal + 1.f)), -1) << "beside the goal";
}

TEST(SimRefereeTest, OutsRestartWhereTheRulesSay)
{
  const FieldDimensions& f = model().field;
  int setPlay = 0, kickingTeam = 0;
  // Over the touch line, last touched by the first team: kick-in for the second at the sideline.
  Vector2f where = SimReferee::restartPosition(model(), Vector2f(1234.f, 3200.f), 0, setPlay, kickingTeam);
  EXPECT_EQ(setPlay, SET_PLAY_KICK_IN);
  EXPECT_EQ(kickingTeam, 1);
  EXPECT_EQ(where, Vector2f(1234.f, f.yPosLeftSideline));
  // Over the second team's goal line (positive x) by the first team: goal kick for the second at its goal area corner.
  where = SimReferee::restartPosition(model(), Vector2f(4700.f, -2000.f), 0, setPlay, kickingTeam);
  EXPECT_EQ(setPlay, SET_PLAY_GOAL_KICK);
  EXPECT_EQ(kickingTeam, 1);
  EXPECT_EQ(where, Vector2f(f.xPosOpponentGoalArea, f.yPosRightGoalArea));
  // ... by the second team itself: corner kick for the first at the corner.
  where = SimReferee::restartPosition(model(), Vector2f(4700.f, -2000.f), 1, setPlay, kickingTeam);
  EXPECT_EQ(setPlay, SET_PLAY_CORNER_KICK);
  EXPECT_EQ(kickingTeam, 0);
  EXPECT_EQ(where, Vector2f(f.xPosOpponentGroundLine, f.yPosRightSideline));

  // In a match: the ball rolls out, is placed, and the other team is kept 750 mm away.
  WorldState state = SimTest::emptyPlayingWorld();
  state.ball.position = Vector2f(0.f, 2800.f);
  state.ball.velocity = Vector2f(0.f, 900.f);
  state.ball.lastTouch = 0;
  state.ball.lastTouchTime = 1;
  SimTest::place(state, 6, Pose2f(0.f, 200.f, 2700.f)); // robot22 stands near where the ball goes out
  const std::vector<SimEvent> events = run(state, 100);
  ASSERT_EQ(count(events, SimEvent::out), 1);
  EXPECT_EQ(state.game.setPlay, SET_PLAY_KICK_IN);
  EXPECT_EQ(state.game.kickingTeam, 1);
  EXPECT_NEAR(state.ball.position.y(), f.yPosLeftSideline, 1e-3f);
  SimTest::place(state, 3, Pose2f(0.f, state.ball.position.x() + 100.f, 2700.f)); // robot4 of the first team walks in
  run(state, 1);
  EXPECT_GE((state.robots[3].pose.translation - state.ball.position).norm(), model().referee.setPlayDistance - 0.01f);
  // The set play ends after 30 s.
  run(state, model().referee.setPlayDuration / 10 + 1);
  EXPECT_EQ(state.game.setPlay, SET_PLAY_NONE);
}

TEST(SimRefereeTest, StatesFollowEachOtherWithTheirDurations)
{
  WorldState state = SimWorld::initialState(model(), 3);
  EXPECT_EQ(state.game.state, STATE_INITIAL);
  const SimRefereeParameters& r = model().referee;
  run(state, r.initialDuration / 10);
  EXPECT_EQ(state.game.state, STATE_READY);
  run(state, r.readyDuration / 10);
  EXPECT_EQ(state.game.state, STATE_SET);
  // Nobody walked (no behaviour), so every robot still stands at the sideline: legal, nobody is moved.
  for(int i = 0; i < state.robotCount; ++i)
    EXPECT_TRUE(SimReferee::isLegalKickOffPosition(model(), model().robots[i].team, false, state.robots[i].pose.translation)) << model().robots[i].name;
  run(state, r.setDuration / 10);
  EXPECT_EQ(state.game.state, STATE_PLAYING);
  EXPECT_EQ(state.game.timeRemaining, r.halfDuration);
}

TEST(SimRefereeTest, IllegalRobotsArePlacedWhenSetBegins)
{
  WorldState state = SimWorld::initialState(model(), 3);
  state.game.state = STATE_READY;
  state.game.stateStart = 0;
  state.game.kickingTeam = 0;
  state.robots[1].pose = Pose2f(0.f, 1000.f, 0.f); // robot2 in the opponent half
  state.robots[6].pose = Pose2f(0.f, 300.f, 0.f); // robot22 (defending) in the centre circle
  std::vector<SimEvent> events = run(state, model().referee.readyDuration / 10);
  EXPECT_EQ(state.game.state, STATE_SET);
  EXPECT_EQ(count(events, SimEvent::placement), 2);
  EXPECT_TRUE(state.robots[1].pose.translation.isApprox(SimReferee::placement(model(), 0, 2).translation));
  EXPECT_TRUE(state.robots[6].pose.translation.isApprox(SimReferee::placement(model(), 1, 2).translation));
  for(int team = 0; team < 2; ++team)
    for(int number = 1; number <= 5; ++number)
      EXPECT_TRUE(SimReferee::isLegalKickOffPosition(model(), team, false, SimReferee::placement(model(), team, number).translation)) << team << " " << number;
}

TEST(SimRefereeTest, LeavingTheFieldIsPenalisedAndTheRobotComesBack)
{
  WorldState state = SimTest::emptyPlayingWorld();
  SimTest::place(state, 2, Pose2f(0.f, -2000.f, 3000.f + model().referee.leavingFieldMargin + 50.f));
  std::vector<SimEvent> events = run(state, 1);
  ASSERT_EQ(count(events, SimEvent::penalty), 1);
  EXPECT_EQ(state.robots[2].penalty, PENALTY_SPL_LEAVING_THE_FIELD);
  EXPECT_EQ(state.robots[2].phase, SimRobotState::offField);
  events = run(state, model().referee.penaltyDuration / 10);
  EXPECT_EQ(count(events, SimEvent::unpenalized), 1);
  EXPECT_EQ(state.robots[2].phase, SimRobotState::standing);
  EXPECT_NEAR(std::abs(state.robots[2].pose.translation.y()), model().field.yPosLeftSideline, 1e-3f);
  EXPECT_LT(state.robots[2].pose.translation.x(), 0.f) << "in its own half";
}

TEST(SimRefereeTest, TwoHalvesThenOver)
{
  WorldState state = SimTest::emptyPlayingWorld();
  state.game.timeRemaining = 50;
  run(state, 5);
  EXPECT_EQ(state.game.state, STATE_FINISHED);
  run(state, 1);
  EXPECT_FALSE(state.game.firstHalf);
  EXPECT_EQ(state.game.state, STATE_INITIAL);
  EXPECT_EQ(state.game.kickingTeam, 1) << "the other team kicks off the second half";
  state.game.state = STATE_PLAYING;
  state.game.timeRemaining = 10;
  run(state, 3);
  EXPECT_TRUE(state.game.over);
}

TEST(SimRefereeTest, CopiedWorldStateContinuesIdentically)
{
  WorldState state = SimTest::emptyPlayingWorld();
  for(int i = 0; i < 4; ++i)
  {
    SimTest::place(state, i, Pose2f(0.3f * static_cast<float>(i), -1000.f + 400.f * static_cast<float>(i), 200.f * static_cast<float>(i)));
    state.robots[i].command.type = SimMotionCommand::walkToBallAndKick;
    state.robots[i].command.ball = Vector2f(0.f, 0.f);
    state.robots[i].command.kickType = KickInfo::forwardFastLeft;
    state.robots[i].command.speed = Pose2f(1.f, 1.f, 1.f);
  }
  run(state, 150);
  WorldState copy = state;
  std::vector<SimEvent> a = run(state, 2000), b = run(copy, 2000);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(state.ball.position, copy.ball.position);
  EXPECT_EQ(state.ball.velocity, copy.ball.velocity);
  EXPECT_TRUE(state.random == copy.random);
  for(int i = 0; i < state.robotCount; ++i)
  {
    EXPECT_EQ(state.robots[i].pose.translation, copy.robots[i].pose.translation);
    EXPECT_EQ(state.robots[i].pose.rotation, copy.robots[i].pose.rotation);
  }
  EXPECT_GT(a.size(), 0u) << "something happened";
}
