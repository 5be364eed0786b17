/**
 * @file MatchLogFieldRangesTest.cpp
 *
 * Tests that the match log reader checks every field of its own records after the checksum
 * (Docs/MatchLog.md): logs forged byte by byte with recomputed checksums, one field out of its
 * range each, are refused with the file, the byte of the field and its rule; a ball far outside
 * the field is read.
 */

#include "Unit/Simulation/Match/MatchLogTestSupport.h"
#include "Representations/BehaviorControl/BehaviorStatus.h"
#include "Representations/MotionControl/MotionRequest.h"
#include "Simulation/Match/MatchLogError.h"
#include "Simulation/Match/MatchLogReader.h"
#include <gtest/gtest.h>
#include <cstring>
#include <limits>

using namespace MatchLogTestSupport;

namespace
{
  /** A header of two robots (players 1 and 2 of the first team) with a short scene and configuration folder. */
  MatchLogHeader twoRobots()
  {
    MatchLogHeader header;
    header.scene = "s";
    header.configDirectory = "c";
    for(int i = 0; i < 2; ++i)
    {
      MatchLogRobot robot;
      robot.name = "r" + std::to_string(i);
      robot.number = static_cast<std::uint8_t>(i + 1);
      header.robots.push_back(robot);
    }
    return header;
  }

  MatchLogFrame aFrame()
  {
    MatchLogFrame frame;
    frame.time = 33;
    frame.state = 3;
    frame.ballX = 1000.f;
    frame.robots.resize(2);
    frame.robots[1].action = 2;
    return frame;
  }

  /** The byte where a frame's first robot starts (after 4 + 6 x 1 + 4 + 4 x 4 bytes and the robot count). */
  constexpr std::size_t frameRobotAt = 31;

  /** The byte of the first robot's number in the header payload of twoRobots(). */
  constexpr std::size_t numberAt = 8 + 5 + 5 + 4 + 12 + 4 + 1 + 6 + 1;

  void put(Bytes& payload, std::size_t at, const void* value, std::size_t size) { std::memcpy(&payload[at], value, size); }

  struct Forged
  {
    Bytes header = payloadOf(twoRobots());
    Bytes frame = payloadOf(aFrame());
    Bytes event = payloadOf(MatchLogEvent());

    Bytes log() const
    {
      return fileHeader() + makeRecord(MatchLogFormat::headerRecord, header) + makeRecord(MatchLogFormat::frameRecord, frame) + makeRecord(MatchLogFormat::eventRecord, event) +
        endRecord(1, 1);
    }
    std::size_t headerAt() const { return 12 + 5; }
    std::size_t frameAt() const { return 12 + MatchLogFormat::recordOverhead + header.size() + 5; }
    std::size_t eventAt() const { return frameAt() + frame.size() + 4 + 5; }
  };

  /** The error of reading the log (ADD_FAILURE if there is none). */
  MatchLogError errorOf(const TemporaryFolder& files, const Bytes& log)
  {
    const std::string path = files.path("forged.log");
    writeBytes(path, log);
    try
    {
      MatchLogReader::read(path);
    }
    catch(const MatchLogError& error)
    {
      return error;
    }
    ADD_FAILURE() << "the log was read";
    return MatchLogError(path, 0, "");
  }

  /** Expects the log refused at byte at, the message ending in what. */
  void expectRefused(const TemporaryFolder& files, const Forged& forged, std::size_t at, const std::string& what)
  {
    const MatchLogError error = errorOf(files, forged.log());
    EXPECT_EQ(error.offset(), at) << error.what();
    const std::string message = error.message();
    EXPECT_TRUE(message.size() >= what.size() && message.compare(message.size() - what.size(), what.size(), what) == 0) << message << "\ndoes not end in\n"
                                                                                                                        << what;
    EXPECT_EQ(std::string(error.what()).rfind(files.path("forged.log") + ": byte " + std::to_string(at) + ": record ", 0), 0u) << error.what();
  }
}

TEST(MatchLogFieldRangesTest, AValidForgedLogReadsAndTheBallMayBeOutside)
{
  const TemporaryFolder files;
  Forged forged;
  const float farOut = 1e6f;
  put(forged.frame, 14, &farOut, 4);
  writeBytes(files.path("forged.log"), forged.log());
  const MatchLog log = MatchLogReader::read(files.path("forged.log"));
  ASSERT_EQ(log.frames.size(), 1u);
  EXPECT_EQ(log.frames[0].ballX, farOut);
  EXPECT_EQ(log.frames[0].robots[1].action, 2);
}

TEST(MatchLogFieldRangesTest, EnumerationsOutOfRangeAreRefused)
{
  const TemporaryFolder files;
  const auto withByte = [](Bytes Forged::*payload, std::size_t at, std::uint8_t value) {
    Forged forged;
    (forged.*payload)[at] = static_cast<char>(value);
    return forged;
  };
  Forged f;
  expectRefused(files, withByte(&Forged::frame, 4, 5), f.frameAt() + 4, "the game and ball fields: state 5 must be 0 .. 4");
  expectRefused(files, withByte(&Forged::frame, 5, 6), f.frameAt() + 5, "the game and ball fields: setPlay 6 must be 0 .. 5");
  expectRefused(files, withByte(&Forged::frame, 6, 2), f.frameAt() + 6, "the game and ball fields: kickingTeam 2 must be 0 .. 1");
  expectRefused(files, withByte(&Forged::frame, 7, 2), f.frameAt() + 7, "the game and ball fields: firstHalf 2 must be 0 .. 1");
  expectRefused(files, withByte(&Forged::frame, frameRobotAt + 12, 5), f.frameAt() + frameRobotAt + 12, "robot 1 of 2: phase 5 must be 0 .. 4");
  expectRefused(files, withByte(&Forged::frame, frameRobotAt + 13, 10), f.frameAt() + frameRobotAt + 13, "robot 1 of 2: penalty 10 must be a PENALTY_* (0 .. 9, 14 or 15)");
  expectRefused(files, withByte(&Forged::frame, frameRobotAt + 14, 200), f.frameAt() + frameRobotAt + 14, "robot 1 of 2: motion 200 must be 0 .. " + std::to_string(MotionRequest::numOfMotions - 1));
  expectRefused(files, withByte(&Forged::frame, frameRobotAt + 15, 250), f.frameAt() + frameRobotAt + 15,
    "robot 1 of 2: activity 250 must be 0 .. " + std::to_string(BehaviorStatus::numOfActivitys - 1));
  expectRefused(files, withByte(&Forged::frame, frameRobotAt + 16, 5), f.frameAt() + frameRobotAt + 16, "robot 1 of 2: action 5 must be -1 .. 4");
  expectRefused(files, withByte(&Forged::frame, frameRobotAt + 16, 0xfe), f.frameAt() + frameRobotAt + 16, "robot 1 of 2: action -2 must be -1 .. 4");
  expectRefused(files, withByte(&Forged::event, 4, 9), f.eventAt() + 4, "its fields: type 9 must be 0 .. 8");
  expectRefused(files, withByte(&Forged::event, 6, 2), f.eventAt() + 6, "its fields: team 2 must be -1 .. 1");
}

TEST(MatchLogFieldRangesTest, AnEventForARobotTheHeaderDoesNotNameIsRefused)
{
  const TemporaryFolder files;
  Forged forged;
  forged.event[5] = 15;
  expectRefused(files, forged, forged.eventAt() + 5, "its fields: robot 15 must be -1 .. 1");
  forged.event[5] = 1;
  writeBytes(files.path("forged.log"), forged.log());
  EXPECT_EQ(MatchLogReader::read(files.path("forged.log")).events.at(0).robot, 1);
}

TEST(MatchLogFieldRangesTest, NonFinitePosesAndBallValuesAreRefused)
{
  const TemporaryFolder files;
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const struct
  {
    std::size_t at;
    float value;
    std::string what;
  } cases[] = {{14, inf, "the game and ball fields: ball x inf must be a finite number"}, {18, nan, "the game and ball fields: ball y nan must be a finite number"},
    {22, -inf, "the game and ball fields: ball vx -inf must be a finite number"}, {26, nan, "the game and ball fields: ball vy nan must be a finite number"},
    {frameRobotAt, nan, "robot 1 of 2: x nan must be a finite number"}, {frameRobotAt + 4, inf, "robot 1 of 2: y inf must be a finite number"},
    {frameRobotAt + 8, nan, "robot 1 of 2: rotation nan must be a finite number"}, {frameRobotAt + 17, nan, "robot 1 of 2: headPan nan must be a finite number"}};
  for(const auto& c : cases)
  {
    Forged forged;
    put(forged.frame, c.at, &c.value, 4);
    expectRefused(files, forged, forged.frameAt() + c.at, c.what);
  }
  Forged forged;
  put(forged.event, 11, &nan, 4);
  expectRefused(files, forged, forged.eventAt() + 11, "its fields: x nan must be a finite number");
}

TEST(MatchLogFieldRangesTest, HeaderNumbersOutOfRangeAreRefused)
{
  const TemporaryFolder files;
  const std::uint32_t zero = 0;
  const std::size_t stepAt = 8 + 5 + 5 + 4;
  const char* const names[] = {"stepDuration", "behaviorRate", "halfDuration"};
  for(int i = 0; i < 3; ++i)
  {
    Forged forged;
    put(forged.header, stepAt + 4 * i, &zero, 4);
    expectRefused(files, forged, forged.headerAt() + stepAt + 4 * i, std::string("the match fields: ") + names[i] + " 0 must be 1 .. 4294967295");
  }
  for(const std::uint8_t number : {0, 8})
  {
    Forged forged;
    forged.header[numberAt] = static_cast<char>(number);
    expectRefused(files, forged, forged.headerAt() + numberAt, "robot 1 of 2: number " + std::to_string(number) + " must be 1 .. 7");
  }
}
