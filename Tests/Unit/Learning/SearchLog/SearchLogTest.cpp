/**
 * @file SearchLogTest.cpp
 *
 * Tests of the search records, MCSDA's addition to the match log (Docs/MatchLog.md, type 5): the
 * Monte Carlo search of an MCSDA decision written, read back, refused when malformed, summarised
 * (SearchSummary) and counted by mcsda log info.
 */

#include "Learning/SearchLog/SearchLog.h"
#include "Learning/SearchLog/SearchSummary.h"
#include "Simulation/Match/MatchLogError.h"
#include "Unit/Simulation/Match/MatchLogTestSupport.h"
#include <gtest/gtest.h>
#include <cmath>
#include <limits>

using namespace MatchLogTestSupport;

namespace
{
  MatchLogHeader header(int robots)
  {
    MatchLogHeader result;
    result.scene = "Config/Scenes/Game5vs5.ros2";
    for(int i = 0; i < robots; ++i)
    {
      MatchLogRobot robot;
      robot.name = "robot" + std::to_string(i + 1);
      robot.number = static_cast<std::uint8_t>(i + 1);
      result.robots.push_back(robot);
    }
    return result;
  }

  MatchLogFrame frame(std::uint32_t time, int robots)
  {
    MatchLogFrame result;
    result.time = time;
    result.robots.resize(static_cast<std::size_t>(robots));
    return result;
  }

  /** A search of `actions` actions from stand on, each with k rollouts of `points` points, every number depending on where it is. */
  MatchLogSearch search(std::uint32_t time, int actions, int k, int points)
  {
    MatchLogSearch result;
    result.time = time;
    result.iteration = 321;
    result.robot = 1;
    result.policyAction = 4;
    for(int a = 0; a < actions; ++a)
    {
      MatchLogActionValue action;
      action.action = static_cast<std::uint8_t>(a);
      for(int r = 0; r < k; ++r)
      {
        MatchLogRollout rollout;
        rollout.value = 0.9f + 0.01f * static_cast<float>(a) - 0.001f * static_cast<float>(r);
        for(int p = 0; p < points; ++p)
        {
          rollout.learner.push_back({-2000.f + 100.f * static_cast<float>(p * a), 500.f - static_cast<float>(r)});
          rollout.ball.push_back({-1000.f - 7.f * static_cast<float>(p), 250.f + 0.5f * static_cast<float>(r + a)});
        }
        action.value += rollout.value / static_cast<float>(k);
        action.rollouts.push_back(rollout);
      }
      result.actions.push_back(action);
    }
    result.best = static_cast<std::uint8_t>(actions - 1);
    return result;
  }

  void expectEqual(const MatchLogSearch& a, const MatchLogSearch& b)
  {
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(a.iteration, b.iteration);
    EXPECT_EQ(a.robot, b.robot);
    EXPECT_EQ(a.policyAction, b.policyAction);
    EXPECT_EQ(a.best, b.best);
    ASSERT_EQ(a.actions.size(), b.actions.size());
    for(std::size_t i = 0; i < a.actions.size(); ++i)
    {
      EXPECT_EQ(a.actions[i].action, b.actions[i].action);
      EXPECT_EQ(a.actions[i].value, b.actions[i].value);
      ASSERT_EQ(a.actions[i].rollouts.size(), b.actions[i].rollouts.size());
      for(std::size_t r = 0; r < a.actions[i].rollouts.size(); ++r)
      {
        const MatchLogRollout& x = a.actions[i].rollouts[r];
        const MatchLogRollout& y = b.actions[i].rollouts[r];
        EXPECT_EQ(x.value, y.value);
        ASSERT_EQ(x.learner.size(), y.learner.size());
        ASSERT_EQ(x.ball.size(), y.ball.size());
        for(std::size_t p = 0; p < x.learner.size(); ++p)
        {
          EXPECT_EQ(x.learner[p].x, y.learner[p].x);
          EXPECT_EQ(x.learner[p].y, y.learner[p].y);
          EXPECT_EQ(x.ball[p].x, y.ball[p].x);
          EXPECT_EQ(x.ball[p].y, y.ball[p].y);
        }
      }
    }
  }

  /** The payload of a search in a log of two robots. */
  Bytes searchPayload(const MatchLogSearch& search)
  {
    Bytes payload;
    SearchRecordPayload::append(payload, search, 2);
    return payload;
  }

  /** A whole log: header, one frame, the given records, the end record. */
  Bytes logWith(const Bytes& records, int robots = 2)
  {
    return fileHeader() + makeRecord(MatchLogFormat::headerRecord, payloadOf(header(robots))) + makeRecord(MatchLogFormat::frameRecord, payloadOf(frame(0, robots))) + records +
      endRecord(1, 0);
  }

  /** The message of reading a log that should fail. */
  std::string readError(const std::string& path)
  {
    try
    {
      std::vector<MatchLogSearch> searches;
      SearchLog::read(path, searches);
    }
    catch(const MatchLogError& error)
    {
      return error.message();
    }
    return "no error";
  }
}

TEST(SearchLogTest, SearchesRoundTripBetweenFramesAndEvents)
{
  const TemporaryFolder files;
  const std::string path = files.path("search.log");
  const MatchLogSearch first = search(33, 5, 8, 4), second = search(66, 2, 1, 1);
  {
    MatchLogWriter writer(path, header(3));
    writer.write(frame(0, 3));
    writer.write(frame(33, 3));
    SearchLog::write(writer, first);
    MatchLogEvent event;
    event.time = 40;
    writer.write(event);
    writer.write(frame(66, 3));
    SearchLog::write(writer, second);
    EXPECT_EQ(writer.additions(), 2u);
    const std::uint8_t score[2] = {0, 0};
    writer.close(70, score);
  }
  MatchLogReader reader(path, {SearchRecordPayload::type});
  std::vector<int> types;
  for(MatchLogFormat::RecordType type = reader.next(); type != MatchLogFormat::endRecord; type = reader.next())
    types.push_back(type);
  EXPECT_EQ(types, (std::vector<int>{MatchLogFormat::frameRecord, MatchLogFormat::frameRecord, SearchRecordPayload::type, MatchLogFormat::eventRecord, MatchLogFormat::frameRecord, SearchRecordPayload::type}));
  EXPECT_EQ(reader.skippedRecords(), 0u);
  // The end record counts frames and events only, as in version 1.
  EXPECT_EQ(reader.end().frames, 3u);
  EXPECT_EQ(reader.end().events, 1u);

  std::vector<MatchLogSearch> searches;
  const MatchLog log = SearchLog::read(path, searches);
  ASSERT_EQ(searches.size(), 2u);
  expectEqual(searches[0], first);
  expectEqual(searches[1], second);
  EXPECT_EQ(log.frames.size(), 3u);
  EXPECT_EQ(log.events.size(), 1u);
}

TEST(SearchLogTest, BytesAreAsDocumented)
{
  // The example of Docs/MatchLog.md: time 500, iteration 2, robot 1, policy 3, best 0; one action
  // (stand, value 1.5) with one rollout (value 1.5) of one point: learner (1, -2), ball (0.5, 4).
  MatchLogSearch example;
  example.time = 500;
  example.iteration = 2;
  example.robot = 1;
  example.policyAction = 3;
  example.best = 0;
  MatchLogActionValue stand;
  stand.value = 1.5f;
  stand.rollouts.push_back({1.5f, {{1.f, -2.f}}, {{0.5f, 4.f}}});
  example.actions.push_back(stand);
  const Bytes payload = searchPayload(example);
  EXPECT_EQ(payload, Bytes("\xF4\x01\x00\x00"
                           "\x02\x00"
                           "\x01\x03\x00\x01"
                           "\x00\x00\x00\xC0\x3F\x01"
                           "\x00\x00\xC0\x3F\x01"
                           "\x00\x00\x80\x3F\x00\x00\x00\xC0\x00\x00\x00\x3F\x00\x00\x80\x40",
                       37));
}

TEST(SearchLogTest, WriterRefusesSearchesTheFormatDoesNotDescribe)
{
  const TemporaryFolder files;
  const std::string path = files.path("refused.log");
  MatchLogWriter writer(path, header(2));
  writer.write(frame(0, 2));
  const auto refused = [&](const MatchLogSearch& bad, const std::string& message) {
    try
    {
      SearchLog::write(writer, bad);
      ADD_FAILURE() << "written: " << message;
    }
    catch(const std::invalid_argument& error)
    {
      EXPECT_EQ(std::string(error.what()), path + ": " + message);
    }
  };
  MatchLogSearch bad = search(0, 3, 2, 2);
  bad.robot = 2;
  refused(bad, "a search of robot index 2, the header names 2 robots");
  bad = search(0, 3, 2, 2);
  bad.actions.clear();
  refused(bad, "a search with 0 actions (1 to 5)");
  bad = search(0, 3, 2, 2);
  std::swap(bad.actions[0], bad.actions[1]);
  refused(bad, "a search whose action 2 is 0 (actions are 0 to 4, each once, in increasing order)");
  bad = search(0, 3, 2, 2);
  bad.best = 4;
  refused(bad, "a search whose best action 4 is not one it evaluated");
  bad = search(0, 3, 2, 2);
  bad.policyAction = 5;
  refused(bad, "a search whose policy action is 5 (-1 to 4)");
  bad = search(0, 3, 2, 2);
  bad.actions[1].rollouts.clear();
  refused(bad, "a search whose action 1 has 0 rollouts (1 to 255)");
  bad = search(0, 3, 2, 2);
  bad.actions[2].rollouts[1].ball.pop_back();
  refused(bad, "a search whose rollout 2 of action 2 has 2 learner and 1 ball points (as many, 1 to 255)");
  bad = search(0, 3, 2, 2);
  bad.actions[0].rollouts[0].learner[1].y = std::numeric_limits<float>::quiet_NaN();
  refused(bad, "a search whose rollout 1 of action 0 has a value or point that is not a finite number");
  bad = search(0, 3, 2, 2);
  bad.actions[0].value = std::numeric_limits<float>::infinity();
  refused(bad, "a search whose action 0 has the value inf");
  const std::uint8_t score[2] = {0, 0};
  writer.close(10, score);
  // Nothing of the refused searches reached the file.
  std::vector<MatchLogSearch> searches;
  SearchLog::read(path, searches);
  EXPECT_TRUE(searches.empty());
  EXPECT_EQ(writer.additions(), 0u);
}

TEST(SearchLogTest, MalformedSearchPayloadsAreNamed)
{
  const TemporaryFolder files;
  const std::string path = files.path("malformed.log");
  const Bytes good = searchPayload(search(0, 2, 1, 2));
  const auto message = [&](const Bytes& payload) {
    writeBytes(path, logWith(makeRecord(SearchRecordPayload::type, payload)));
    return readError(path);
  };
  const std::size_t searchAt = 12 + makeRecord(1, payloadOf(header(2))).size() + makeRecord(2, payloadOf(frame(0, 2))).size();
  const std::string where = "record 3 at byte " + std::to_string(searchAt) + ": ";
  Bytes robot = good;
  robot[6] = 2;
  EXPECT_EQ(message(robot), where + "the search is of robot index 2, the header names 2 robots");
  EXPECT_EQ(message(good.substr(0, good.size() - 2)), where + "the search payload (" + std::to_string(good.size() - 2) + " bytes) ends inside rollout 1 of action 2");
  EXPECT_EQ(message(good + "z"), where + "the search payload (" + std::to_string(good.size() + 1) + " bytes) has 1 bytes after its 2 actions");
  Bytes order = good;
  order[10 + 5 + 1 + 4 + 1 + 2 * 16] = 0; // The second action's number: stand again.
  EXPECT_EQ(message(order), where + "a search whose action 2 is 0 (actions are 0 to 4, each once, in increasing order)");
  Bytes best = good;
  best[8] = 3;
  EXPECT_EQ(message(best), where + "a search whose best action 3 is not one it evaluated");
  // The good payload reads.
  writeBytes(path, logWith(makeRecord(SearchRecordPayload::type, good)));
  std::vector<MatchLogSearch> searches;
  SearchLog::read(path, searches);
  EXPECT_EQ(searches.size(), 1u);
}

TEST(SearchLogTest, LogInfoCountsTheSearches)
{
  const TemporaryFolder files;
  const std::string path = files.path("info.log");
  writeBytes(path, logWith(makeRecord(SearchRecordPayload::type, searchPayload(search(1250, 5, 8, 4))) + makeRecord(SearchRecordPayload::type, searchPayload(search(1750, 3, 8, 4)))));
  std::string out, err;
  EXPECT_EQ(runLog({"info", path}, out, err), 0) << err;
  EXPECT_NE(out.find("MCSDA searches: 2 decisions at 1.25 s to 1.75 s (match time), 64 rollouts\n"), std::string::npos) << out;
  EXPECT_EQ(out.find("skipped records"), std::string::npos) << out;
}

TEST(SearchLogTest, TheSummaryCountsFollowedDecisionsAndTheValueLost)
{
  SearchSummary summary;
  EXPECT_EQ(summary.followedShare(), 0.0);
  EXPECT_EQ(summary.meanLoss(), 0.0);
  MatchLogSearch followed = search(900, 3, 2, 1); // best 2, policy 4: not evaluated
  followed.policyAction = 2;
  summary.add(followed);
  MatchLogSearch missed = search(300, 3, 2, 1);
  missed.policyAction = 0;
  summary.add(missed);
  summary.add(search(600, 3, 2, 1)); // the policy's action was not evaluated: no loss counted
  EXPECT_EQ(summary.decisions, 3u);
  EXPECT_EQ(summary.followed, 1u);
  EXPECT_EQ(summary.rollouts, 18u);
  EXPECT_EQ(summary.first, 300u);
  EXPECT_EQ(summary.last, 900u);
  EXPECT_DOUBLE_EQ(summary.followedShare(), 1.0 / 3.0);
  // Lost: 0 where it followed, V(best) - V(stand) where it did not; the mean over those two.
  const double lost = missed.actions[2].value - missed.actions[0].value;
  EXPECT_GT(lost, 0.0);
  EXPECT_NEAR(summary.meanLoss(), lost / 2.0, 1e-6);
}
