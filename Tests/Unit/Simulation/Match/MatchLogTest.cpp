/**
 * @file MatchLogTest.cpp
 *
 * Tests of the match log file (Docs/MatchLog.md): writer, reader and mcsda log info.
 */

#include "Unit/Platform/FifoReader.h"
#include "Unit/Simulation/Match/MatchLogTestSupport.h"
#include "Simulation/Match/MatchLogError.h"
#include "Simulation/Match/MatchLogFormat.h"
#include "Simulation/Match/MatchLogPayload.h"
#include "Simulation/Match/MatchLogReader.h"
#include "Simulation/Match/MatchLogWriter.h"
#include "Simulation/World/SimEvent.h"
#include "Representations/BehaviorControl/BehaviorStatus.h"
#include "Representations/BehaviorControl/DefenderAction.h"
#include "Representations/MotionControl/MotionRequest.h"
#include "Tools/Messages.h"
#include <gtest/gtest.h>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>
#include <zstd.h>

using namespace MatchLogTestSupport;

namespace
{
  namespace fs = std::filesystem;

  MatchLogHeader makeHeader(int robots)
  {
    MatchLogHeader header;
    header.seed = 0x0123456789ABCDEFull;
    header.scene = "Config/Scenes/Game5vs5.ros2";
    header.configDirectory = "/work/Config";
    header.stepDuration = 12;
    header.behaviorRate = 30;
    header.halfDuration = 600000;
    header.teamNumbers[0] = 5;
    header.teamNumbers[1] = 65535;
    for(int i = 0; i < robots; ++i)
    {
      MatchLogRobot robot;
      robot.team = static_cast<std::uint8_t>(i % 2);
      robot.number = static_cast<std::uint8_t>(i / 2 + 1);
      robot.name = "robot" + std::to_string(robot.team * 20 + robot.number);
      robot.teamColor = robot.team ? "blue" : "red";
      robot.scenario = i % 4 == 1 ? "DirectAttack" : "Default";
      header.robots.push_back(robot);
    }
    header.created = "mcsda match --seed 81985529216486895";
    return header;
  }

  /** Frame i, every field depending on i; some floats are special values. */
  MatchLogFrame makeFrame(int i, std::size_t robots)
  {
    MatchLogFrame frame;
    frame.time = static_cast<std::uint32_t>(i * 33 + 1);
    frame.state = static_cast<std::uint8_t>(i % 5);
    frame.setPlay = static_cast<std::uint8_t>(i % 6);
    frame.kickingTeam = static_cast<std::uint8_t>(i % 2);
    frame.firstHalf = static_cast<std::uint8_t>(i < 1000);
    frame.score[0] = static_cast<std::uint8_t>(i / 300);
    frame.score[1] = static_cast<std::uint8_t>(255 - i % 256);
    frame.timeRemaining = 600000 - i * 33 - (i % 7 == 0 ? 700000 : 0);
    frame.ballX = 4500.f * std::sin(0.01f * i);
    frame.ballY = i % 11 == 0 ? -0.f : 3000.f * std::cos(0.013f * i);
    frame.ballVx = i % 13 == 0 ? std::numeric_limits<float>::max() : 0.5f * i;
    frame.ballVy = -1e-30f * i;
    for(std::size_t r = 0; r < robots; ++r)
    {
      MatchLogRobotFrame robot;
      robot.x = static_cast<float>(i) + 0.25f * static_cast<float>(r);
      robot.y = -static_cast<float>(i * r);
      robot.rotation = std::fmod(0.1f * static_cast<float>(i + r), 6.28f) - 3.14f;
      robot.phase = static_cast<std::uint8_t>((i + r) % 4);
      robot.penalty = static_cast<std::uint8_t>((i + r) % 12 < 10 ? (i + r) % 12 : (i + r) % 12 + 4); // 0 .. 9, 14, 15
      robot.motion = static_cast<std::uint8_t>((i * 3 + r) % MotionRequest::numOfMotions);
      robot.activity = static_cast<std::uint8_t>((i + r * 7) % BehaviorStatus::numOfActivitys);
      robot.action = static_cast<std::int8_t>(static_cast<int>((i + r) % (DefenderAction::numOfActions + 1)) - 1);
      robot.headPan = 0.001f * static_cast<float>(i) - static_cast<float>(r);
      robot.skill = (i + r) % 5 == 0 ? "" : (i + r) % 5 == 1 ? "WalkToPoint"
                                                             : "GoToBallAndKick" + std::to_string(r);
      frame.robots.push_back(robot);
    }
    return frame;
  }

  /** Event i of a match of robots robots. */
  MatchLogEvent makeEvent(int i, int robots)
  {
    MatchLogEvent event;
    event.time = static_cast<std::uint32_t>(i * 97);
    event.type = static_cast<std::uint8_t>(i % 9);
    event.robot = static_cast<std::int8_t>(i % (robots + 1) - 1);
    event.team = static_cast<std::int8_t>(i % 3 - 1);
    event.detail = i % 2 ? -i : i * 100000;
    event.x = -4500.f + static_cast<float>(i);
    event.y = 0.5f * static_cast<float>(i);
    return event;
  }

  /** A match as written: frames, and after every frame the events that happened in it. */
  struct TestMatch
  {
    MatchLogHeader header;
    std::vector<MatchLogFrame> frames;
    std::vector<MatchLogEvent> events;
    std::vector<std::size_t> eventsAfterFrame; /**< per event: the number of frames written before it */
    std::uint32_t endTime = 0;
    std::uint8_t score[2] = {0, 0};
  };

  TestMatch makeMatch(int robots, int frames)
  {
    TestMatch match;
    match.header = makeHeader(robots);
    for(int i = 0; i < frames; ++i)
    {
      match.frames.push_back(makeFrame(i, static_cast<std::size_t>(robots)));
      for(int e = 0; e < (i % 4 == 0 ? 2 : i % 3 == 0 ? 1
                                                      : 0);
          ++e)
      {
        match.events.push_back(makeEvent(static_cast<int>(match.events.size()), robots));
        match.eventsAfterFrame.push_back(static_cast<std::size_t>(i + 1));
      }
    }
    match.endTime = frames ? match.frames.back().time + 33 : 0;
    match.score[0] = 3;
    match.score[1] = 1;
    return match;
  }

  void writeMatch(const std::string& path, const TestMatch& match, MatchLogWriter::Packing packing = MatchLogWriter::Packing::blocks)
  {
    MatchLogWriter writer(path, match.header, packing);
    std::size_t event = 0;
    for(std::size_t i = 0; i < match.frames.size(); ++i)
    {
      writer.write(match.frames[i]);
      for(; event < match.events.size() && match.eventsAfterFrame[event] == i + 1; ++event)
        writer.write(match.events[event]);
    }
    writer.close(match.endTime, match.score);
  }

  /** The bit pattern, so that -0 and 0 differ and every float is compared exactly. */
  std::uint32_t bits(float value)
  {
    std::uint32_t result;
    std::memcpy(&result, &value, sizeof(result));
    return result;
  }

  void expectEqual(const MatchLogHeader& a, const MatchLogHeader& b)
  {
    EXPECT_EQ(a.seed, b.seed);
    EXPECT_EQ(a.scene, b.scene);
    EXPECT_EQ(a.configDirectory, b.configDirectory);
    EXPECT_EQ(a.stepDuration, b.stepDuration);
    EXPECT_EQ(a.behaviorRate, b.behaviorRate);
    EXPECT_EQ(a.halfDuration, b.halfDuration);
    EXPECT_EQ(a.teamNumbers[0], b.teamNumbers[0]);
    EXPECT_EQ(a.teamNumbers[1], b.teamNumbers[1]);
    EXPECT_EQ(a.created, b.created);
    ASSERT_EQ(a.robots.size(), b.robots.size());
    for(std::size_t i = 0; i < a.robots.size(); ++i)
    {
      EXPECT_EQ(a.robots[i].name, b.robots[i].name) << i;
      EXPECT_EQ(a.robots[i].team, b.robots[i].team) << i;
      EXPECT_EQ(a.robots[i].number, b.robots[i].number) << i;
      EXPECT_EQ(a.robots[i].teamColor, b.robots[i].teamColor) << i;
      EXPECT_EQ(a.robots[i].scenario, b.robots[i].scenario) << i;
    }
  }

  void expectEqual(const MatchLogFrame& a, const MatchLogFrame& b)
  {
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(a.state, b.state);
    EXPECT_EQ(a.setPlay, b.setPlay);
    EXPECT_EQ(a.kickingTeam, b.kickingTeam);
    EXPECT_EQ(a.firstHalf, b.firstHalf);
    EXPECT_EQ(a.score[0], b.score[0]);
    EXPECT_EQ(a.score[1], b.score[1]);
    EXPECT_EQ(a.timeRemaining, b.timeRemaining);
    EXPECT_EQ(bits(a.ballX), bits(b.ballX));
    EXPECT_EQ(bits(a.ballY), bits(b.ballY));
    EXPECT_EQ(bits(a.ballVx), bits(b.ballVx));
    EXPECT_EQ(bits(a.ballVy), bits(b.ballVy));
    ASSERT_EQ(a.robots.size(), b.robots.size());
    for(std::size_t i = 0; i < a.robots.size(); ++i)
    {
      const MatchLogRobotFrame& ra = a.robots[i];
      const MatchLogRobotFrame& rb = b.robots[i];
      EXPECT_EQ(bits(ra.x), bits(rb.x)) << i;
      EXPECT_EQ(bits(ra.y), bits(rb.y)) << i;
      EXPECT_EQ(bits(ra.rotation), bits(rb.rotation)) << i;
      EXPECT_EQ(ra.phase, rb.phase) << i;
      EXPECT_EQ(ra.penalty, rb.penalty) << i;
      EXPECT_EQ(ra.motion, rb.motion) << i;
      EXPECT_EQ(ra.activity, rb.activity) << i;
      EXPECT_EQ(ra.action, rb.action) << i;
      EXPECT_EQ(bits(ra.headPan), bits(rb.headPan)) << i;
      EXPECT_EQ(ra.skill, rb.skill) << i;
    }
  }

  void expectEqual(const MatchLogEvent& a, const MatchLogEvent& b)
  {
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(a.type, b.type);
    EXPECT_EQ(a.robot, b.robot);
    EXPECT_EQ(a.team, b.team);
    EXPECT_EQ(a.detail, b.detail);
    EXPECT_EQ(bits(a.x), bits(b.x));
    EXPECT_EQ(bits(a.y), bits(b.y));
  }

  /** The MatchLogError of reading the file, checked to be "path: byte offset: message". */
  MatchLogError readError(const std::string& path)
  {
    try
    {
      MatchLogReader::read(path);
    }
    catch(const MatchLogError& error)
    {
      EXPECT_EQ(error.file(), path);
      EXPECT_EQ(std::string(error.what()), path + ": byte " + std::to_string(error.offset()) + ": " + error.message());
      return error;
    }
    ADD_FAILURE() << path << " was read without error";
    return MatchLogError(path, 0, "no error");
  }

  /** Where the records of a log start, found by walking the length fields (not with the reader). */
  std::vector<std::size_t> recordStarts(const Bytes& log)
  {
    std::vector<std::size_t> starts;
    for(std::size_t at = MatchLogFormat::fileHeaderSize; at + MatchLogFormat::recordHeadSize <= log.size();)
    {
      starts.push_back(at);
      std::uint32_t length;
      std::memcpy(&length, log.data() + at + 1, 4); // The tests run on little-endian machines.
      at += MatchLogFormat::recordOverhead + length;
    }
    return starts;
  }

}

TEST(MatchLogTest, RoundTripKeepsEveryField)
{
  const TemporaryFolder files;
  const TestMatch match = makeMatch(10, 2000);
  writeMatch(files.path("match.log"), match);
  const MatchLog log = MatchLogReader::read(files.path("match.log"));
  expectEqual(log.header, match.header);
  ASSERT_EQ(log.frames.size(), match.frames.size());
  for(std::size_t i = 0; i < log.frames.size(); ++i)
  {
    SCOPED_TRACE("frame " + std::to_string(i));
    expectEqual(log.frames[i], match.frames[i]);
  }
  ASSERT_EQ(log.events.size(), match.events.size());
  for(std::size_t i = 0; i < log.events.size(); ++i)
  {
    SCOPED_TRACE("event " + std::to_string(i));
    expectEqual(log.events[i], match.events[i]);
  }
  EXPECT_EQ(log.end.frames, 2000u);
  EXPECT_EQ(log.end.events, match.events.size());
  EXPECT_EQ(log.end.time, match.endTime);
  EXPECT_EQ(log.end.score[0], 3);
  EXPECT_EQ(log.end.score[1], 1);
}

TEST(MatchLogTest, StreamingReturnsTheRecordsInWrittenOrder)
{
  const TemporaryFolder files;
  const TestMatch match = makeMatch(3, 40);
  writeMatch(files.path("match.log"), match);
  MatchLogReader reader(files.path("match.log"));
  expectEqual(reader.header(), match.header);
  std::size_t frames = 0, events = 0;
  for(MatchLogFormat::RecordType type = reader.next(); type != MatchLogFormat::endRecord; type = reader.next())
    if(type == MatchLogFormat::frameRecord)
      expectEqual(reader.frame(), match.frames[frames++]);
    else
    {
      ASSERT_EQ(type, MatchLogFormat::eventRecord);
      ASSERT_LT(events, match.events.size());
      EXPECT_EQ(match.eventsAfterFrame[events], frames) << "event " << events << " out of order";
      expectEqual(reader.event(), match.events[events++]);
    }
  EXPECT_EQ(frames, 40u);
  EXPECT_EQ(events, match.events.size());
  EXPECT_EQ(reader.end().frames, 40u);
  EXPECT_EQ(reader.next(), MatchLogFormat::endRecord); // Stays at the end.
  EXPECT_EQ(reader.skippedRecords(), 0u);
}

TEST(MatchLogTest, ZeroRobotsAndNoFramesRoundTrip)
{
  const TemporaryFolder files;
  const TestMatch match = makeMatch(0, 0);
  writeMatch(files.path("empty.log"), match);
  const MatchLog log = MatchLogReader::read(files.path("empty.log"));
  expectEqual(log.header, match.header);
  EXPECT_TRUE(log.frames.empty());
  EXPECT_TRUE(log.events.empty());
  EXPECT_EQ(log.end.frames, 0u);
}

TEST(MatchLogTest, IdenticalInputGivesIdenticalFiles)
{
  const TemporaryFolder files;
  const TestMatch match = makeMatch(10, 500);
  writeMatch(files.path("a.log"), match);
  writeMatch(files.path("b.log"), match);
  const Bytes a = readBytes(files.path("a.log"));
  EXPECT_EQ(MatchLogReader::read(files.path("a.log")).frames.size(), 500u);
  EXPECT_TRUE(a == readBytes(files.path("b.log")));
  TestMatch other = match;
  other.frames[250].robots[3].headPan += 1.f;
  writeMatch(files.path("c.log"), other);
  EXPECT_FALSE(a == readBytes(files.path("c.log")));
}

TEST(MatchLogTest, BytesAreAsDocumented)
{
  // Docs/MatchLog.md: a header without robots and strings is 41 bytes of payload, an event 19,
  // the end 14; every record is type, length, payload, CRC-32 of the three.
  const TemporaryFolder files;
  MatchLogHeader header;
  header.seed = 0x1122334455667788ull;
  header.teamNumbers[0] = 0x0102;
  header.teamNumbers[1] = 0x0304;
  MatchLogEvent event;
  event.time = 0x01020304;
  event.type = SimEvent::kick;
  event.robot = 3;
  event.team = -1;
  event.detail = -2;
  event.x = 1.f;
  event.y = -2.5f;
  {
    MatchLogWriter writer(files.path("bytes.log"), header, MatchLogWriter::Packing::records);
    writer.write(event);
    const std::uint8_t score[2] = {7, 9};
    writer.close(0x0A0B0C0D, score);
  }
  const Bytes log = readBytes(files.path("bytes.log"));
  ASSERT_EQ(log.size(), 12u + (9 + 41) + (9 + 19) + (9 + 14));
  EXPECT_EQ(log.substr(0, 12), Bytes("MCSDALOG\x03\x00\x00\x00", 12));
  const Bytes headerRecord = log.substr(12, 50);
  EXPECT_EQ(headerRecord.substr(0, 5), Bytes("\x01\x29\x00\x00\x00", 5));
  EXPECT_EQ(headerRecord.substr(5, 8), Bytes("\x88\x77\x66\x55\x44\x33\x22\x11", 8));
  EXPECT_EQ(headerRecord.substr(13, 12), Bytes(12, '\0')); // Two empty strings, the scene's CRC-32 0 (unknown).
  EXPECT_EQ(headerRecord.substr(25, 12), Bytes("\x0a\x00\x00\x00\x1e\x00\x00\x00\xc0\x27\x09\x00", 12)); // 10 ms, 30 Hz, 600000 ms
  EXPECT_EQ(headerRecord.substr(37, 9), Bytes("\x02\x01\x04\x03\x00\x00\x00\x00\x00", 9)); // Team numbers, 0 robots, empty created.
  EXPECT_EQ(headerRecord.substr(46), u32(Crc32::compute(headerRecord.data(), 46)));
  const Bytes eventRecord = log.substr(62, 28);
  EXPECT_EQ(eventRecord.substr(0, 24), Bytes("\x03\x13\x00\x00\x00"
                                             "\x04\x03\x02\x01\x01\x03\xff\xfe\xff\xff\xff\x00\x00\x80\x3f\x00\x00\x20\xc0",
                                         24));
  EXPECT_EQ(eventRecord.substr(24), u32(Crc32::compute(eventRecord.data(), 24)));
  const Bytes end = log.substr(90);
  EXPECT_EQ(end.substr(0, 19), Bytes("\x04\x0e\x00\x00\x00\x00\x00\x00\x00\x01\x00\x00\x00\x0d\x0c\x0b\x0a\x07\x09", 19));
  EXPECT_EQ(end.substr(19), u32(Crc32::compute(end.data(), 19)));
}

TEST(MatchLogWriterTest, WritesToThePartFileUntilClose)
{
  const TemporaryFolder files;
  const std::string path = files.path("match.log");
  const TestMatch match = makeMatch(10, 4000);
  {
    MatchLogWriter writer(path, match.header);
    EXPECT_EQ(writer.partPath(), path + ".part");
    EXPECT_TRUE(fs::exists(path + ".part"));
    EXPECT_FALSE(fs::exists(path));
    const auto headerOnly = fs::file_size(path + ".part");
    for(const MatchLogFrame& frame : match.frames)
      writer.write(frame);
    // 4000 frames of about 400 bytes: at least one compressed block of 1 MiB has reached the file.
    EXPECT_GT(fs::file_size(path + ".part"), headerOnly);
    EXPECT_FALSE(fs::exists(path));
    writer.close(1000, match.score);
    EXPECT_TRUE(writer.closed());
    EXPECT_TRUE(fs::exists(path));
    EXPECT_FALSE(fs::exists(path + ".part"));
    EXPECT_THROW(writer.write(match.frames[0]), std::logic_error);
  }
  EXPECT_TRUE(fs::exists(path)); // The destructor leaves a closed log alone.
  EXPECT_EQ(MatchLogReader::read(path).frames.size(), 4000u);
}

TEST(MatchLogWriterTest, DestructorWithoutCloseLeavesNothing)
{
  const TemporaryFolder files;
  const std::string path = files.path("interrupted.log");
  const TestMatch match = makeMatch(10, 300);
  {
    MatchLogWriter writer(path, match.header);
    for(const MatchLogFrame& frame : match.frames)
      writer.write(frame);
    writer.write(match.events[0]);
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".part"));
  EXPECT_TRUE(fs::is_empty(files.root()));

  // An interrupted match leaves an earlier log of the same name as it was.
  writeMatch(path, makeMatch(2, 3));
  const Bytes before = readBytes(path);
  {
    MatchLogWriter writer(path, match.header);
    writer.write(match.frames[0]);
  }
  EXPECT_TRUE(readBytes(path) == before);
  EXPECT_FALSE(fs::exists(path + ".part"));
}

TEST(MatchLogWriterTest, CannotCreateNamesThePathAndTheReason)
{
  const TemporaryFolder files;
  const std::string path = files.path("no/such/folder/match.log");
  try
  {
    MatchLogWriter writer(path, makeHeader(2));
    FAIL() << "no exception";
  }
  catch(const std::runtime_error& error)
  {
    EXPECT_EQ(std::string(error.what()), path + ": cannot write (No such file or directory)");
  }
}

TEST(MatchLogWriterTest, DiskFullThrowsAndLeavesNothing)
{
  if(!fs::exists("/dev/full"))
    GTEST_SKIP() << "no /dev/full";
  const TemporaryFolder files;
  const std::string path = files.path("full.log");
  fs::create_symlink("/dev/full", path + ".part"); // Writing through it fails with ENOSPC.
  try
  {
    MatchLogWriter writer(path, makeHeader(2));
    FAIL() << "no exception";
  }
  catch(const std::runtime_error& error)
  {
    EXPECT_EQ(std::string(error.what()), path + ": cannot write (No space left on device)");
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::is_symlink(path + ".part"));
}

TEST(MatchLogWriterTest, ALinkIsFollowedAndKept)
{
  const TemporaryFolder files;
  fs::create_directory(files.path("other"));
  writeMatch(files.path("other/real.log"), makeMatch(2, 3));
  fs::create_symlink("other/real.log", files.path("match.log"));
  writeMatch(files.path("match.log"), makeMatch(2, 40));
  EXPECT_TRUE(fs::is_symlink(files.path("match.log")));
  EXPECT_EQ(MatchLogReader::read(files.path("other/real.log")).frames.size(), 40u);
  EXPECT_FALSE(fs::exists(files.path("other/real.log.part")));
  EXPECT_FALSE(fs::exists(files.path("match.log.part")));
}

TEST(MatchLogWriterTest, AFifoGetsTheLogAsItIs)
{
  const TemporaryFolder files;
  writeMatch(files.path("file.log"), makeMatch(2, 40));
  FifoReader reader(files.path("fifo"));
  writeMatch(files.path("fifo"), makeMatch(2, 40));
  EXPECT_TRUE(reader.finish() == readBytes(files.path("file.log")));
  EXPECT_FALSE(fs::exists(files.path("fifo.part")));
}

TEST(MatchLogWriterTest, AFullDeviceFailsAndStaysADevice)
{
  const TemporaryFolder files;
  const std::string full = files.path("full"); // not /dev/full itself: a writer that replaced it would break the machine
  if(mknod(full.c_str(), S_IFCHR | 0666, makedev(1, 7)) != 0)
    GTEST_SKIP() << "mknod needs root";
  try
  {
    MatchLogWriter writer(full, makeHeader(2));
    ADD_FAILURE() << "no exception";
  }
  catch(const std::runtime_error& error)
  {
    EXPECT_EQ(std::string(error.what()), full + ": cannot write (No space left on device)");
  }
  EXPECT_TRUE(fs::is_character_file(full));
  EXPECT_FALSE(fs::exists(full + ".part"));
}

TEST(MatchLogWriterTest, ADirectoryIsRefused)
{
  const TemporaryFolder files;
  fs::create_directory(files.path("folder.log"));
  EXPECT_THROW(MatchLogWriter(files.path("folder.log"), makeHeader(2)), std::runtime_error);
  EXPECT_TRUE(fs::is_directory(files.path("folder.log")));
  EXPECT_FALSE(fs::exists(files.path("folder.log.part")));
}

TEST(MatchLogWriterTest, FailedRenameThrowsAndLeavesNothing)
{
  const TemporaryFolder files;
  const std::string path = files.path("taken");
  {
    MatchLogWriter writer(path, makeHeader(2));
    fs::create_directories(path + "/inside"); // Made while the log is written (before, it is refused); a non-empty folder cannot be renamed over.
    writer.write(makeFrame(0, 2));
    const std::uint8_t score[2] = {0, 0};
    try
    {
      writer.close(33, score);
      FAIL() << "no exception";
    }
    catch(const std::runtime_error& error)
    {
      EXPECT_EQ(std::string(error.what()).rfind(path + ": cannot rename " + path + ".part to it (", 0), 0u) << error.what();
    }
    EXPECT_FALSE(writer.closed());
    EXPECT_THROW(writer.write(makeFrame(1, 2)), std::runtime_error);
  }
  EXPECT_FALSE(fs::exists(path + ".part"));
  EXPECT_TRUE(fs::is_directory(path + "/inside"));
}

TEST(MatchLogWriterTest, RefusesWhatTheFormatCannotHold)
{
  const TemporaryFolder files;
  const std::string path = files.path("refused.log");
  EXPECT_THROW((MatchLogWriter(path, makeHeader(15))), std::invalid_argument);
  MatchLogHeader badTeam = makeHeader(2);
  badTeam.robots[1].team = 2;
  EXPECT_THROW((MatchLogWriter(path, badTeam)), std::invalid_argument);
  MatchLogHeader longName = makeHeader(2);
  longName.scene = std::string(MatchLogFormat::maxStringLength + 1, 'x');
  EXPECT_THROW((MatchLogWriter(path, longName)), std::invalid_argument);
  EXPECT_TRUE(fs::is_empty(files.root())); // Nothing is created for a header that is refused.

  MatchLogWriter writer(path, makeHeader(2));
  EXPECT_THROW(writer.write(makeFrame(0, 3)), std::invalid_argument);
  MatchLogFrame longSkill = makeFrame(0, 2);
  longSkill.robots[1].skill = std::string(MatchLogFormat::maxStringLength + 1, 's');
  EXPECT_THROW(writer.write(longSkill), std::invalid_argument);
  // A refused frame leaves nothing behind: the log goes on and reads back.
  writer.write(makeFrame(1, 2));
  const std::uint8_t score[2] = {1, 2};
  writer.close(66, score);
  const MatchLog log = MatchLogReader::read(path);
  ASSERT_EQ(log.frames.size(), 1u);
  expectEqual(log.frames[0], makeFrame(1, 2));
}

TEST(MatchLogReaderTest, EveryCutIsReportedAsTruncation)
{
  const TemporaryFolder files;
  writeMatch(files.path("small.log"), makeMatch(2, 3), MatchLogWriter::Packing::records);
  const Bytes log = readBytes(files.path("small.log"));
  const std::vector<std::size_t> starts = recordStarts(log);
  ASSERT_EQ(starts.size(), 1u + 3u + 2u + 1u); // Header, 3 frames, 2 events, end.
  for(std::size_t cut = 0; cut < log.size(); ++cut)
  {
    SCOPED_TRACE("cut at " + std::to_string(cut));
    writeBytes(files.path("cut.log"), log.substr(0, cut));
    const MatchLogError error = readError(files.path("cut.log"));
    EXPECT_EQ(error.message().rfind("truncated: ", 0), 0u) << error.what();
  }
  // The exact messages: inside a record, inside a record's head, and between records.
  const std::size_t second = starts[1], third = starts[2];
  writeBytes(files.path("cut.log"), log.substr(0, third - 1));
  EXPECT_EQ(readError(files.path("cut.log")).message(), "truncated: record 2 at byte " + std::to_string(second) + " needs " + std::to_string(third - second) + " bytes, the file ends at " + std::to_string(third - 1));
  writeBytes(files.path("cut.log"), log.substr(0, second + 3));
  EXPECT_EQ(readError(files.path("cut.log")).message(), "truncated: record 2 at byte " + std::to_string(second) + " needs at least 9 bytes, the file ends at " + std::to_string(second + 3));
  writeBytes(files.path("cut.log"), log.substr(0, starts.back()));
  const MatchLogError missingEnd = readError(files.path("cut.log"));
  EXPECT_EQ(missingEnd.message(), "truncated: the end record is missing after record 6, the file ends at " + std::to_string(starts.back()));
  EXPECT_EQ(missingEnd.offset(), starts.back());
  writeBytes(files.path("cut.log"), log.substr(0, 5));
  EXPECT_EQ(readError(files.path("cut.log")).message(), "truncated: the file header at byte 0 needs 12 bytes, the file ends at 5");
}

TEST(MatchLogReaderTest, FlippedByteInEveryRecordIsAChecksumMismatch)
{
  const TemporaryFolder files;
  writeMatch(files.path("small.log"), makeMatch(2, 3), MatchLogWriter::Packing::records);
  const Bytes log = readBytes(files.path("small.log"));
  const std::vector<std::size_t> starts = recordStarts(log);
  for(std::size_t r = 0; r < starts.size(); ++r)
  {
    const std::size_t start = starts[r], end = r + 1 < starts.size() ? starts[r + 1] : log.size();
    // The type, the middle of the payload, the last byte of the CRC.
    for(const std::size_t at : {start, (start + MatchLogFormat::recordHeadSize + end - 4) / 2, end - 1})
    {
      SCOPED_TRACE("record " + std::to_string(r + 1) + ", byte " + std::to_string(at));
      Bytes flipped = log;
      flipped[at] = static_cast<char>(flipped[at] ^ 0x10);
      writeBytes(files.path("flipped.log"), flipped);
      const MatchLogError error = readError(files.path("flipped.log"));
      EXPECT_EQ(error.message(), "record " + std::to_string(r + 1) + " at byte " + std::to_string(start) + ": checksum mismatch (corrupted)");
      EXPECT_EQ(error.offset(), start);
    }
  }
}

TEST(MatchLogReaderTest, EveryFlippedBitIsAnError)
{
  const TemporaryFolder files;
  writeMatch(files.path("small.log"), makeMatch(2, 3));
  const Bytes log = readBytes(files.path("small.log"));
  for(std::size_t at = 0; at < log.size(); ++at)
    for(int bit = 0; bit < 8; ++bit)
    {
      Bytes flipped = log;
      flipped[at] = static_cast<char>(flipped[at] ^ (1 << bit));
      writeBytes(files.path("flipped.log"), flipped);
      EXPECT_THROW(MatchLogReader::read(files.path("flipped.log")), MatchLogError) << "byte " << at << ", bit " << bit;
    }
}

TEST(MatchLogReaderTest, BadMagicIsNotAMatchLog)
{
  const TemporaryFolder files;
  writeMatch(files.path("good.log"), makeMatch(2, 3));
  Bytes log = readBytes(files.path("good.log"));
  log[2] = 'X';
  writeBytes(files.path("bad.log"), log);
  const MatchLogError error = readError(files.path("bad.log"));
  EXPECT_EQ(error.message(), "not a match log (the file does not start with \"MCSDALOG\")");
  EXPECT_EQ(error.offset(), 0u);
  writeBytes(files.path("text.log"), "hello");
  EXPECT_EQ(readError(files.path("text.log")).message(), "not a match log (the file does not start with \"MCSDALOG\")");
  EXPECT_THROW(MatchLogReader::read(files.path("missing.log")), UnreadableFileError); // as every reader says it (Tools/Messages.h)
  EXPECT_EQ(readError(files.root().string()).message(), "not a regular file");
}

TEST(MatchLogReaderTest, FutureVersionIsUnsupported)
{
  const TemporaryFolder files;
  writeMatch(files.path("good.log"), makeMatch(2, 3));
  const Bytes log = readBytes(files.path("good.log"));
  writeBytes(files.path("future.log"), fileHeader(4) + log.substr(12));
  const MatchLogError error = readError(files.path("future.log"));
  EXPECT_EQ(error.message(), "unsupported format version 4 (this program reads versions 1 to 3)");
  writeBytes(files.path("none.log"), fileHeader(0) + log.substr(12));
  EXPECT_EQ(readError(files.path("none.log")).message(), "unsupported format version 0 (this program reads versions 1 to 3)");
  EXPECT_EQ(error.offset(), 8u);
}

TEST(MatchLogReaderTest, Version1LogsWithoutTheScenesChecksumAreRead)
{
  const TemporaryFolder files;
  const MatchLogHeader header = makeHeader(2);
  Bytes payload = payloadOf(header);
  payload.erase(8 + 4 + header.scene.size() + 4 + header.configDirectory.size(), 4); // version 1 has no sceneCrc
  writeBytes(files.path("old.log"), fileHeader(1) + makeRecord(MatchLogFormat::headerRecord, payload) + endRecord(0, 0));
  const MatchLog log = MatchLogReader::read(files.path("old.log"));
  EXPECT_EQ(log.header.version, 1u);
  EXPECT_EQ(log.header.sceneCrc, 0u);
  EXPECT_EQ(log.header.scene, header.scene);
  EXPECT_EQ(log.header.configDirectory, header.configDirectory);
  EXPECT_EQ(log.header.stepDuration, header.stepDuration);
  EXPECT_EQ(log.header.created, header.created);
}

TEST(MatchLogReaderTest, UnknownRecordWithAGoodChecksumIsSkipped)
{
  const TemporaryFolder files;
  const TestMatch match = makeMatch(2, 3);
  writeMatch(files.path("good.log"), match, MatchLogWriter::Packing::records);
  const Bytes log = readBytes(files.path("good.log"));
  const std::vector<std::size_t> starts = recordStarts(log);
  // A later version's annotation after the header and another before the end record.
  const Bytes annotation = makeRecord(200, "rollout 17: value 0.25");
  const Bytes extended = log.substr(0, starts[1]) + annotation + log.substr(starts[1], starts.back() - starts[1]) + makeRecord(0, "") + log.substr(starts.back());
  writeBytes(files.path("extended.log"), extended);
  MatchLogReader reader(files.path("extended.log"));
  while(reader.next() != MatchLogFormat::endRecord)
    continue;
  EXPECT_EQ(reader.skippedRecords(), 2u);
  const MatchLog read = MatchLogReader::read(files.path("extended.log"));
  ASSERT_EQ(read.frames.size(), 3u);
  expectEqual(read.frames[2], match.frames[2]);
  EXPECT_EQ(read.events.size(), match.events.size());

  // Its checksum is checked all the same.
  Bytes corrupted = extended;
  corrupted[starts[1] + 7] ^= 1;
  writeBytes(files.path("corrupted.log"), corrupted);
  EXPECT_EQ(readError(files.path("corrupted.log")).message(), "record 2 at byte " + std::to_string(starts[1]) + ": checksum mismatch (corrupted)");
}

TEST(MatchLogTest, AdditionsAreCarriedAsTheyAre)
{
  const TemporaryFolder files;
  const std::string path = files.path("additions.log");
  {
    MatchLogWriter writer(path, makeHeader(2), MatchLogWriter::Packing::records);
    writer.write(makeFrame(0, 2));
    writer.write(200, [](std::string& payload) { payload += "annotation"; });
    EXPECT_THROW(writer.write(MatchLogFormat::frameRecord, [](std::string&) {}), std::invalid_argument);
    const auto refuse = [](std::string& payload) {
      payload += "half";
      throw std::invalid_argument("refused");
    };
    EXPECT_THROW(writer.write(201, refuse), std::invalid_argument);
    EXPECT_EQ(writer.additions(), 1u);
    const std::uint8_t score[2] = {0, 0};
    writer.close(10, score);
  }
  const MatchLog named = MatchLogReader::read(path, {200, 201});
  ASSERT_EQ(named.additions.size(), 1u) << "nothing of the refused addition was written";
  const MatchLogRecord& annotation = named.additions[0];
  EXPECT_EQ(annotation.type, 200);
  EXPECT_EQ(annotation.number, 3u);
  EXPECT_EQ(annotation.payload, "annotation");
  EXPECT_TRUE(MatchLogReader::read(path).additions.empty());
  MatchLogReader skipping(path);
  while(skipping.next() != MatchLogFormat::endRecord)
    continue;
  EXPECT_EQ(skipping.skippedRecords(), 1u);

  // A decoder's error names the file, the record and the byte: two u64 do not fit into the 10 bytes.
  const auto decodeError = [](const std::string& log, const MatchLogRecord& record) {
    try
    {
      MatchLogReader::decode(log, record, [](const char* data, std::size_t size) {
        BinaryReader in = MatchLogPayload::reader(data, size, "annotation", "its text");
        return in.u64() + in.u64();
      });
    }
    catch(const MatchLogError& error)
    {
      return error;
    }
    ADD_FAILURE() << "decoded";
    return MatchLogError(log, 0, "decoded");
  };
  const MatchLogError error = decodeError(path, annotation);
  EXPECT_EQ(error.message(), "record 3 at byte " + std::to_string(annotation.offset) + ": the annotation payload (10 bytes) ends inside its text");
  EXPECT_EQ(error.offset(), annotation.offset + 5 + 8);

  // In a compressed block: the same record number, its byte in the block, the block's byte in the file.
  const std::string packed = files.path("packed.log");
  {
    MatchLogWriter writer(packed, makeHeader(2));
    writer.write(makeFrame(0, 2));
    writer.write(200, [](std::string& payload) { payload += "annotation"; });
    const std::uint8_t score[2] = {0, 0};
    writer.close(10, score);
  }
  const MatchLogRecord inBlock = MatchLogReader::read(packed, {200}).additions.at(0);
  EXPECT_TRUE(inBlock.inBlock);
  EXPECT_EQ(inBlock.number, 3u);
  EXPECT_EQ(inBlock.payload, "annotation");
  const MatchLogError inBlockError = decodeError(packed, inBlock);
  EXPECT_EQ(inBlockError.message(), "record 3 (byte " + std::to_string(inBlock.blockOffset) + " of the compressed block at byte " + std::to_string(inBlock.offset) + "): the annotation payload (10 bytes) ends inside its text");
  EXPECT_EQ(inBlockError.offset(), inBlock.offset);
}

TEST(MatchLogReaderTest, MalformedPayloadsAreNamed)
{
  const TemporaryFolder files;
  const std::string path = files.path("malformed.log");
  const Bytes header = payloadOf(makeHeader(2));
  const Bytes headerRecord = makeRecord(MatchLogFormat::headerRecord, header);
  const std::size_t frameAt = 12 + headerRecord.size();
  const auto check = [&](const Bytes& log, std::uint64_t offset, const std::string& message) {
    writeBytes(path, log);
    const MatchLogError error = readError(path);
    EXPECT_EQ(error.message(), message);
    EXPECT_EQ(error.offset(), offset) << message;
  };

  // More robots than 14: the count is the byte after the seed, two strings, four u32, two u16.
  const std::size_t countAt = 8 + 4 + makeHeader(0).scene.size() + 4 + makeHeader(0).configDirectory.size() + 16 + 4;
  Bytes tooMany = payloadOf(makeHeader(0));
  tooMany[countAt] = 15;
  check(fileHeader() + makeRecord(MatchLogFormat::headerRecord, tooMany), 12 + 5 + countAt, "record 1 at byte 12: the header has 15 robots, more than 14");

  // A string longer than the limit, and one running past the payload.
  Bytes longString = header;
  std::memcpy(&longString[8], u32(70000).data(), 4);
  check(fileHeader() + makeRecord(MatchLogFormat::headerRecord, longString), 12 + 5 + 8, "record 1 at byte 12: a string of 70000 bytes in the match fields is too long (at most 65535)");
  check(fileHeader() + makeRecord(MatchLogFormat::headerRecord, header.substr(0, header.size() - 3)), 12 + 5 + header.size() - makeHeader(2).created.size(),
    "record 1 at byte 12: the header payload (" + std::to_string(header.size() - 3) + " bytes) ends inside the created text");
  check(fileHeader() + makeRecord(MatchLogFormat::headerRecord, header + "xy"), 12 + 5 + header.size(),
    "record 1 at byte 12: the header payload (" + std::to_string(header.size() + 2) + " bytes) has 2 bytes after its last field");

  // Frame payloads inconsistent with the robot count.
  const Bytes frame = payloadOf(makeFrame(5, 2));
  const std::string frameWhere = "record 2 at byte " + std::to_string(frameAt) + ": ";
  check(fileHeader() + headerRecord + makeRecord(MatchLogFormat::frameRecord, payloadOf(makeFrame(5, 1))) + endRecord(1, 0), frameAt + 5 + 30,
    frameWhere + "the frame has 1 robots, the header names 2");
  check(fileHeader() + headerRecord + makeRecord(MatchLogFormat::frameRecord, frame.substr(0, frame.size() - 1)) + endRecord(1, 0), frameAt + 5 + frame.size() - makeFrame(5, 2).robots[1].skill.size(),
    frameWhere + "the frame payload (" + std::to_string(frame.size() - 1) + " bytes) ends inside robot 2 of 2");
  check(fileHeader() + headerRecord + makeRecord(MatchLogFormat::frameRecord, frame + "abc") + endRecord(1, 0), frameAt + 5 + frame.size(),
    frameWhere + "the frame payload (" + std::to_string(frame.size() + 3) + " bytes) has 3 bytes after its 2 robots");

  // Fixed-size payloads of the wrong size.
  check(fileHeader() + headerRecord + makeRecord(MatchLogFormat::eventRecord, payloadOf(makeEvent(1, 2)) + "x") + endRecord(0, 1), frameAt + 5,
    frameWhere + "the event payload has 20 bytes instead of 19");
  check(fileHeader() + headerRecord + makeRecord(MatchLogFormat::endRecord, Bytes(13, '\0')), frameAt + 5,
    frameWhere + "the end payload has 13 bytes instead of 14");

  // A team other than 0 or 1.
  MatchLogHeader badTeam = makeHeader(1);
  Bytes badTeamPayload = payloadOf(badTeam);
  const std::size_t teamAt = countAt + 1 + 4 + badTeam.robots[0].name.size();
  badTeamPayload[teamAt] = 2;
  check(fileHeader() + makeRecord(MatchLogFormat::headerRecord, badTeamPayload), 12 + 5 + teamAt, "record 1 at byte 12: robot 1 has team 2 (must be 0 or 1)");
}

TEST(MatchLogReaderTest, RecordsOutOfOrderAreRefused)
{
  const TemporaryFolder files;
  const std::string path = files.path("order.log");
  const Bytes headerRecord = makeRecord(MatchLogFormat::headerRecord, payloadOf(makeHeader(2)));
  const Bytes frameRecord = makeRecord(MatchLogFormat::frameRecord, payloadOf(makeFrame(0, 2)));
  const std::size_t afterHeader = 12 + headerRecord.size();
  const auto message = [&](const Bytes& log) {
    writeBytes(path, log);
    return readError(path).message();
  };
  EXPECT_EQ(message(fileHeader() + frameRecord + endRecord(1, 0)), "record 1 at byte 12: a frame record before the header record");
  EXPECT_EQ(message(fileHeader() + makeRecord(99, "x") + headerRecord + endRecord(0, 0)), "record 1 at byte 12: a type 99 record before the header record");
  EXPECT_EQ(message(fileHeader() + headerRecord + frameRecord + headerRecord + endRecord(1, 0)),
    "record 3 at byte " + std::to_string(afterHeader + frameRecord.size()) + ": a second header record");
  const std::size_t endAt = afterHeader + frameRecord.size();
  EXPECT_EQ(message(fileHeader() + headerRecord + frameRecord + endRecord(2, 0)),
    "record 3 at byte " + std::to_string(endAt) + ": the end record counts 2 frames and 0 events, the file has 1 and 0");
  EXPECT_EQ(message(fileHeader() + headerRecord + frameRecord + endRecord(1, 0) + makeRecord(200, "")),
    "data after the end record (record 3 ends at byte " + std::to_string(endAt + 23) + ", the file at " + std::to_string(endAt + 23 + 9) + ")");
  EXPECT_EQ(message(fileHeader() + headerRecord + frameRecord + endRecord(1, 0) + "\n"),
    "data after the end record (record 3 ends at byte " + std::to_string(endAt + 23) + ", the file at " + std::to_string(endAt + 24) + ")");
  EXPECT_EQ(message(fileHeader()), "truncated: the header record is missing, the file ends at 12");
  Bytes huge = headerRecord;
  std::memcpy(&huge[1], u32(MatchLogFormat::maxPayloadLength + 1).data(), 4);
  EXPECT_EQ(message(fileHeader() + huge), "record 1 at byte 12: a payload length of 67108865 bytes is over the limit of 67108864 (corrupted)");

  // The same records in order are a good log.
  writeBytes(path, fileHeader() + headerRecord + frameRecord + endRecord(1, 0));
  EXPECT_EQ(MatchLogReader::read(path).frames.size(), 1u);
}

TEST(MatchLogCommandTest, InfoPrintsTheSummary)
{
  const TemporaryFolder files;
  TestMatch match = makeMatch(10, 36);
  match.events.clear();
  match.eventsAfterFrame.clear();
  const auto add = [&](SimEvent::Type type, std::size_t count) {
    for(std::size_t i = 0; i < count; ++i)
    {
      MatchLogEvent event = makeEvent(static_cast<int>(match.events.size()), 10);
      event.type = type;
      match.events.push_back(event);
      match.eventsAfterFrame.push_back(20);
    }
  };
  add(SimEvent::goal, 4);
  add(SimEvent::kick, 12);
  add(SimEvent::touch, 30);
  add(SimEvent::out, 5);
  add(SimEvent::penalty, 2);
  add(SimEvent::fall, 3);
  match.endTime = 1234567; // 0:20:34
  writeMatch(files.path("match.log"), match);
  std::string out, err;
  ASSERT_EQ(runLog({"info", files.path("match.log")}, out, err), 0) << err;
  EXPECT_EQ(err, "");
  for(const std::string& line : {files.path("match.log") + ": match log, format version 3, " + std::to_string(fs::file_size(files.path("match.log"))) + " bytes\n",
        std::string("seed: 81985529216486895\n"), std::string("scene: Config/Scenes/Game5vs5.ros2\n"), std::string("robots: 5 + 5\n"),
        std::string("team 1 (team number 5): 5 robots, scenario Default\n"), std::string("team 2 (team number 65535): 5 robots, scenarios DirectAttack, Default\n"),
        std::string("  robot21: team 2 player 1, colour blue, scenario DirectAttack\n"), std::string("frames: 36\n"), std::string("duration: 0:20:34 (match time)\n"),
        std::string("final score: 3:1\n"), std::string("events: 56\n"), std::string("  touches: 30\n"), std::string("  kicks: 12\n"), std::string("  goals: 4\n"),
        std::string("  outs: 5\n"), std::string("  penalties: 2\n"), std::string("  falls: 3\n"), std::string("  placements: 0\n")})
    EXPECT_NE(out.find(line), std::string::npos) << line << "in\n"
                                                 << out;
}

TEST(MatchLogCommandTest, BadLogPrintsTheErrorAndExitsWithTwo)
{
  const TemporaryFolder files;
  writeMatch(files.path("match.log"), makeMatch(2, 3));
  const Bytes log = readBytes(files.path("match.log"));
  writeBytes(files.path("cut.log"), log.substr(0, log.size() - 1));
  std::string out, err;
  EXPECT_EQ(runLog({"info", files.path("cut.log")}, out, err), CommandLine::badInput);
  const std::size_t endAt = recordStarts(log).back();
  EXPECT_EQ(err, "mcsda log info: " + files.path("cut.log") + ": byte " + std::to_string(endAt) + ": truncated: record 7 at byte " + std::to_string(endAt) + " needs 23 bytes, the file ends at " + std::to_string(log.size() - 1) + "\n");
  EXPECT_EQ(out, "");
  EXPECT_EQ(runLog({"info", files.path("none.log")}, out, err), CommandLine::badInput);
  EXPECT_EQ(err, "mcsda log info: " + files.path("none.log") + ": cannot read the file (No such file or directory)\n");
  EXPECT_EQ(runLog({"show", files.path("match.log")}, out, err), CommandLine::badInput);
  EXPECT_EQ(err, "mcsda log: needs a command: info (see mcsda log --help)\n");
  EXPECT_EQ(runLog({"info"}, out, err), CommandLine::badInput);
  EXPECT_EQ(err, "mcsda log info: FILE is required (see mcsda log info --help)\n");
}

namespace
{
  /** A block record around records, compressed as the writer does; contentSize as given (or the true one). */
  Bytes makeBlock(const Bytes& records, long long contentSize = -1)
  {
    Bytes frame(ZSTD_compressBound(records.size()), '\0');
    frame.resize(ZSTD_compress(frame.data(), frame.size(), records.data(), records.size(), MatchLogFormat::compressionLevel));
    return makeRecord(MatchLogFormat::blockRecord, u32(static_cast<std::uint32_t>(contentSize < 0 ? records.size() : contentSize)) + frame);
  }
}

TEST(MatchLogTest, BlocksHoldTheSameRecordsInAFractionOfTheBytes)
{
  const TemporaryFolder files;
  const TestMatch match = makeMatch(10, 6000);
  writeMatch(files.path("blocks.log"), match);
  writeMatch(files.path("records.log"), match, MatchLogWriter::Packing::records);
  const MatchLog blocks = MatchLogReader::read(files.path("blocks.log")), records = MatchLogReader::read(files.path("records.log"));
  ASSERT_EQ(blocks.frames.size(), match.frames.size());
  for(std::size_t i = 0; i < match.frames.size(); ++i)
    expectEqual(blocks.frames[i], match.frames[i]);
  ASSERT_EQ(blocks.events.size(), records.events.size());
  EXPECT_EQ(blocks.end.frames, 6000u);
  const Bytes log = readBytes(files.path("blocks.log"));
  EXPECT_GE(recordStarts(log).size(), 1u + 2u + 1u) << "header, at least two blocks of 1 MiB, end";
  EXPECT_LT(log.size() * 2, fs::file_size(files.path("records.log")));
}

TEST(MatchLogReaderTest, EveryCutOfACompressedLogIsTruncation)
{
  const TemporaryFolder files;
  writeMatch(files.path("small.log"), makeMatch(2, 30));
  const Bytes log = readBytes(files.path("small.log"));
  ASSERT_EQ(recordStarts(log).size(), 3u); // Header, one block, end.
  for(std::size_t cut = 0; cut < log.size(); ++cut)
  {
    SCOPED_TRACE("cut at " + std::to_string(cut));
    writeBytes(files.path("cut.log"), log.substr(0, cut));
    EXPECT_EQ(readError(files.path("cut.log")).message().rfind("truncated: ", 0), 0u);
  }
}

TEST(MatchLogReaderTest, ABlockIsCheckedInside)
{
  const TemporaryFolder files;
  const MatchLogHeader header = makeHeader(2);
  const Bytes start = fileHeader() + makeRecord(MatchLogFormat::headerRecord, payloadOf(header));
  const std::string at = std::to_string(start.size());
  const Bytes frame = makeRecord(MatchLogFormat::frameRecord, payloadOf(makeFrame(0, 2)));
  const auto messageOf = [&](const Bytes& log) {
    writeBytes(files.path("forged.log"), log);
    return readError(files.path("forged.log")).message();
  };
  // Well formed: the frame is read from the block, numbered as if it stood in the file.
  writeBytes(files.path("good.log"), start + makeBlock(frame + frame) + endRecord(2, 0));
  EXPECT_EQ(MatchLogReader::read(files.path("good.log")).frames.size(), 2u);

  Bytes badCrc = frame;
  badCrc.back() ^= 1;
  EXPECT_EQ(messageOf(start + makeBlock(frame + badCrc) + endRecord(2, 0)),
    "record 3 (byte " + std::to_string(frame.size()) + " of the compressed block at byte " + at + "): checksum mismatch (corrupted)");
  EXPECT_EQ(messageOf(start + makeBlock(endRecord(0, 0))), "record 2 (byte 0 of the compressed block at byte " + at + "): an end record inside a compressed block");
  EXPECT_EQ(messageOf(start + makeBlock(makeBlock(frame)) + endRecord(1, 0)), "record 2 (byte 0 of the compressed block at byte " + at + "): a block record inside a compressed block");
  EXPECT_EQ(messageOf(start + makeBlock(frame, static_cast<long long>(frame.size()) + 1) + endRecord(1, 0)),
    "record 2 at byte " + at + ": the compressed block holds " + std::to_string(frame.size()) + " bytes, its record says " + std::to_string(frame.size() + 1) + " (corrupted)");
  EXPECT_EQ(messageOf(start + makeRecord(MatchLogFormat::blockRecord, u32(3) + "abc") + endRecord(0, 0)),
    "record 2 at byte " + at + ": the compressed block is no zstd frame of known size, its record says 3 (corrupted)");
  EXPECT_EQ(messageOf(start + makeBlock(frame.substr(0, frame.size() - 2)) + endRecord(1, 0)),
    "truncated: record 2 (byte 0 of the compressed block at byte " + at + ") needs " + std::to_string(frame.size()) + " bytes, the block's content ends at byte " + std::to_string(frame.size() - 2));
  const MatchLogError inside = readError(files.path("forged.log"));
  EXPECT_EQ(inside.offset(), start.size()) << "the error points at the block";

  // Before version 3 a type-6 record was an addition's: skipped as any unknown addition.
  writeBytes(files.path("version2.log"), fileHeader(2) + makeRecord(MatchLogFormat::headerRecord, payloadOf(header)) + makeRecord(MatchLogFormat::blockRecord, "not a block") + endRecord(0, 0));
  MatchLogReader reader(files.path("version2.log"));
  EXPECT_EQ(reader.next(), MatchLogFormat::endRecord);
  EXPECT_EQ(reader.skippedRecords(), 1u);
}
