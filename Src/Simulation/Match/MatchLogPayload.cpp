/**
 * @file Simulation/Match/MatchLogPayload.cpp
 *
 * Encoding and decoding side by side, field by field, so that both follow the same layout.
 */

#include "MatchLogPayload.h"
#include "MatchLogFormat.h"

namespace
{
  void putString(BinaryWriter& out, const std::string& value)
  {
    if(value.size() > MatchLogFormat::maxStringLength)
      throw std::invalid_argument("a string of " + std::to_string(value.size()) + " bytes is too long (at most " + std::to_string(MatchLogFormat::maxStringLength) + ")");
    out.u32(static_cast<std::uint32_t>(value.size()));
    out.bytes(value);
  }

  void putRobotCount(BinaryWriter& out, std::size_t robots)
  {
    if(robots > MatchLogFormat::maxRobots)
      throw std::invalid_argument(std::to_string(robots) + " robots are more than " + std::to_string(MatchLogFormat::maxRobots));
    out.u8(static_cast<std::uint8_t>(robots));
  }

  std::string getString(BinaryReader& in)
  {
    const std::size_t start = in.position();
    const std::uint32_t length = in.u32();
    if(length > MatchLogFormat::maxStringLength)
      in.fail(start, "a string of " + std::to_string(length) + " bytes in " + in.part + " is too long (at most " + std::to_string(MatchLogFormat::maxStringLength) + ")");
    return in.bytes(length);
  }

  /** The robot count, at most maxRobots; record names the record for the message. */
  std::size_t getRobotCount(BinaryReader& in, const char* record)
  {
    const std::size_t start = in.position();
    const std::size_t robots = in.u8();
    if(robots > MatchLogFormat::maxRobots)
      in.fail(start, "the " + std::string(record) + " has " + std::to_string(robots) + " robots, more than " + std::to_string(MatchLogFormat::maxRobots));
    return robots;
  }

  std::string robotPart(std::size_t index, std::size_t robots)
  {
    return "robot " + std::to_string(index + 1) + " of " + std::to_string(robots);
  }
}

BinaryReader MatchLogPayload::reader(const char* data, std::size_t size, const std::string& record, const std::string& part)
{
  BinaryReader in(data, size, "the " + record + " payload (" + std::to_string(size) + " bytes)");
  in.part = part;
  return in;
}

void MatchLogPayload::append(std::string& bytes, const MatchLogHeader& header)
{
  BinaryWriter out(bytes);
  out.u64(header.seed);
  putString(out, header.scene);
  putString(out, header.configDirectory);
  out.u32(header.stepDuration);
  out.u32(header.behaviorRate);
  out.u32(header.halfDuration);
  out.u16(header.teamNumbers[0]);
  out.u16(header.teamNumbers[1]);
  putRobotCount(out, header.robots.size());
  for(const MatchLogRobot& robot : header.robots)
  {
    if(robot.team > 1)
      throw std::invalid_argument("robot " + robot.name + " has team " + std::to_string(robot.team) + " (must be 0 or 1)");
    putString(out, robot.name);
    out.u8(robot.team);
    out.u8(robot.number);
    putString(out, robot.teamColor);
    putString(out, robot.scenario);
  }
  putString(out, header.created);
}

void MatchLogPayload::decode(const char* data, std::size_t size, MatchLogHeader& header)
{
  BinaryReader in = reader(data, size, "header", "the match fields");
  header.seed = in.u64();
  header.scene = getString(in);
  header.configDirectory = getString(in);
  header.stepDuration = in.u32();
  header.behaviorRate = in.u32();
  header.halfDuration = in.u32();
  header.teamNumbers[0] = in.u16();
  header.teamNumbers[1] = in.u16();
  const std::size_t robots = getRobotCount(in, "header");
  header.robots.resize(robots);
  for(std::size_t i = 0; i < robots; ++i)
  {
    in.part = robotPart(i, robots);
    MatchLogRobot& robot = header.robots[i];
    robot.name = getString(in);
    const std::size_t teamPosition = in.position();
    robot.team = in.u8();
    if(robot.team > 1)
      in.fail(teamPosition, "robot " + std::to_string(i + 1) + " has team " + std::to_string(robot.team) + " (must be 0 or 1)");
    robot.number = in.u8();
    robot.teamColor = getString(in);
    robot.scenario = getString(in);
  }
  in.part = "the created text";
  header.created = getString(in);
  in.part = "its last field";
  in.finish();
}

void MatchLogPayload::append(std::string& bytes, const MatchLogFrame& frame)
{
  BinaryWriter out(bytes);
  out.u32(frame.time);
  out.u8(frame.state);
  out.u8(frame.setPlay);
  out.u8(frame.kickingTeam);
  out.u8(frame.firstHalf);
  out.u8(frame.score[0]);
  out.u8(frame.score[1]);
  out.i32(frame.timeRemaining);
  out.f32(frame.ballX);
  out.f32(frame.ballY);
  out.f32(frame.ballVx);
  out.f32(frame.ballVy);
  putRobotCount(out, frame.robots.size());
  for(const MatchLogRobotFrame& robot : frame.robots)
  {
    out.f32(robot.x);
    out.f32(robot.y);
    out.f32(robot.rotation);
    out.u8(robot.phase);
    out.u8(robot.penalty);
    out.u8(robot.motion);
    out.u8(robot.activity);
    out.i8(robot.action);
    out.f32(robot.headPan);
    putString(out, robot.skill);
  }
}

void MatchLogPayload::decode(const char* data, std::size_t size, std::size_t robots, MatchLogFrame& frame)
{
  BinaryReader in = reader(data, size, "frame", "the game and ball fields");
  frame.time = in.u32();
  frame.state = in.u8();
  frame.setPlay = in.u8();
  frame.kickingTeam = in.u8();
  frame.firstHalf = in.u8();
  frame.score[0] = in.u8();
  frame.score[1] = in.u8();
  frame.timeRemaining = in.i32();
  frame.ballX = in.f32();
  frame.ballY = in.f32();
  frame.ballVx = in.f32();
  frame.ballVy = in.f32();
  const std::size_t countPosition = in.position();
  const std::size_t count = getRobotCount(in, "frame");
  if(count != robots)
    in.fail(countPosition, "the frame has " + std::to_string(count) + " robots, the header names " + std::to_string(robots));
  frame.robots.resize(count);
  for(std::size_t i = 0; i < count; ++i)
  {
    in.part = robotPart(i, count);
    MatchLogRobotFrame& robot = frame.robots[i];
    robot.x = in.f32();
    robot.y = in.f32();
    robot.rotation = in.f32();
    robot.phase = in.u8();
    robot.penalty = in.u8();
    robot.motion = in.u8();
    robot.activity = in.u8();
    robot.action = in.i8();
    robot.headPan = in.f32();
    robot.skill = getString(in);
  }
  in.part = "its " + std::to_string(count) + " robots";
  in.finish();
}

void MatchLogPayload::append(std::string& bytes, const MatchLogEvent& event)
{
  BinaryWriter out(bytes);
  out.u32(event.time);
  out.u8(event.type);
  out.i8(event.robot);
  out.i8(event.team);
  out.i32(event.detail);
  out.f32(event.x);
  out.f32(event.y);
}

void MatchLogPayload::decode(const char* data, std::size_t size, MatchLogEvent& event)
{
  if(size != MatchLogFormat::eventPayloadSize)
    throw BinaryReadError(0, "the event payload has " + std::to_string(size) + " bytes instead of " + std::to_string(MatchLogFormat::eventPayloadSize));
  BinaryReader in = reader(data, size, "event", "its fields");
  event.time = in.u32();
  event.type = in.u8();
  event.robot = in.i8();
  event.team = in.i8();
  event.detail = in.i32();
  event.x = in.f32();
  event.y = in.f32();
}

void MatchLogPayload::append(std::string& bytes, const MatchLogEnd& end)
{
  BinaryWriter out(bytes);
  out.u32(end.frames);
  out.u32(end.events);
  out.u32(end.time);
  out.u8(end.score[0]);
  out.u8(end.score[1]);
}

void MatchLogPayload::decode(const char* data, std::size_t size, MatchLogEnd& end)
{
  if(size != MatchLogFormat::endPayloadSize)
    throw BinaryReadError(0, "the end payload has " + std::to_string(size) + " bytes instead of " + std::to_string(MatchLogFormat::endPayloadSize));
  BinaryReader in = reader(data, size, "end", "its fields");
  end.frames = in.u32();
  end.events = in.u32();
  end.time = in.u32();
  end.score[0] = in.u8();
  end.score[1] = in.u8();
}
