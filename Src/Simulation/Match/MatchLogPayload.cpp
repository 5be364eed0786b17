/**
 * @file Simulation/Match/MatchLogPayload.cpp
 *
 * Encoding and decoding side by side, field by field, so that both follow the same layout.
 */

#include "MatchLogPayload.h"
#include "MatchLogFormat.h"
#include "Representations/BehaviorControl/BehaviorStatus.h"
#include "Representations/BehaviorControl/DefenderAction.h"
#include "Representations/MotionControl/MotionRequest.h"
#include "Simulation/World/SimEvent.h"
#include "Simulation/World/WorldState.h"
#include "Tools/Communication/RoboCupGameControlData.h"
#include <cmath>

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

  /** "PART: FIELD VALUE must be RULE" at start: the message of a field out of its range. */
  [[noreturn]] void failField(const BinaryReader& in, std::size_t start, const std::string& field, const std::string& value, const std::string& rule)
  {
    in.fail(start, in.part + ": " + field + " " + value + " must be " + rule);
  }

  /** A float that must be finite (NaN and infinities are not positions, speeds or angles). */
  float getFinite(BinaryReader& in, const char* field)
  {
    const std::size_t start = in.position();
    const float value = in.f32();
    if(!std::isfinite(value))
      failField(in, start, field, std::to_string(value), "a finite number");
    return value;
  }

  /** An unsigned integer of a reader function that must lie in [min, max]. */
  template<typename Read> auto getInRange(BinaryReader& in, Read read, const char* field, long long min, long long max)
  {
    const std::size_t start = in.position();
    const auto value = (in.*read)();
    if(static_cast<long long>(value) < min || static_cast<long long>(value) > max)
      failField(in, start, field, std::to_string(value), std::to_string(min) + " .. " + std::to_string(max));
    return value;
  }

  /** A byte that must be one of the count values of an enumeration (0 .. count - 1). */
  std::uint8_t getEnum(BinaryReader& in, const char* field, unsigned count)
  {
    return getInRange(in, &BinaryReader::u8, field, 0, static_cast<long long>(count) - 1);
  }

  /** A PENALTY_* of RoboCupGameControlData.h: none, the SPL's penalties, substitute or manual. */
  std::uint8_t getPenalty(BinaryReader& in)
  {
    const std::size_t start = in.position();
    const std::uint8_t value = in.u8();
    if(value > PENALTY_SPL_ILLEGAL_POSITION_IN_SET && value != PENALTY_SUBSTITUTE && value != PENALTY_MANUAL)
      failField(in, start, "penalty", std::to_string(value),
        "a PENALTY_* (0 .. " + std::to_string(PENALTY_SPL_ILLEGAL_POSITION_IN_SET) + ", " + std::to_string(PENALTY_SUBSTITUTE) + " or " + std::to_string(PENALTY_MANUAL) + ")");
    return value;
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
  out.u32(header.sceneCrc);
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

void MatchLogPayload::decode(const char* data, std::size_t size, std::uint32_t version, MatchLogHeader& header)
{
  header.version = version;
  BinaryReader in = reader(data, size, "header", "the match fields");
  header.seed = in.u64();
  header.scene = getString(in);
  header.configDirectory = getString(in);
  header.sceneCrc = version >= 2 ? in.u32() : 0u;
  const long long maxU32 = 0xffffffffll;
  header.stepDuration = getInRange(in, &BinaryReader::u32, "stepDuration", 1, maxU32);
  header.behaviorRate = getInRange(in, &BinaryReader::u32, "behaviorRate", 1, maxU32);
  header.halfDuration = getInRange(in, &BinaryReader::u32, "halfDuration", 1, maxU32);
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
    robot.number = getInRange(in, &BinaryReader::u8, "number", 1, MatchLogFormat::maxPlayersPerTeam);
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
  frame.state = getInRange(in, &BinaryReader::u8, "state", STATE_INITIAL, STATE_FINISHED);
  frame.setPlay = getInRange(in, &BinaryReader::u8, "setPlay", SET_PLAY_NONE, SET_PLAY_PENALTY_KICK);
  frame.kickingTeam = getInRange(in, &BinaryReader::u8, "kickingTeam", 0, 1);
  frame.firstHalf = getInRange(in, &BinaryReader::u8, "firstHalf", 0, 1);
  frame.score[0] = in.u8();
  frame.score[1] = in.u8();
  frame.timeRemaining = in.i32();
  // The ball may be anywhere, also outside the field; it only has to be a number.
  frame.ballX = getFinite(in, "ball x");
  frame.ballY = getFinite(in, "ball y");
  frame.ballVx = getFinite(in, "ball vx");
  frame.ballVy = getFinite(in, "ball vy");
  const std::size_t countPosition = in.position();
  const std::size_t count = getRobotCount(in, "frame");
  if(count != robots)
    in.fail(countPosition, "the frame has " + std::to_string(count) + " robots, the header names " + std::to_string(robots));
  frame.robots.resize(count);
  for(std::size_t i = 0; i < count; ++i)
  {
    in.part = robotPart(i, count);
    MatchLogRobotFrame& robot = frame.robots[i];
    robot.x = getFinite(in, "x");
    robot.y = getFinite(in, "y");
    robot.rotation = getFinite(in, "rotation");
    robot.phase = getEnum(in, "phase", SimRobotState::offField + 1); // offField is the last phase
    robot.penalty = getPenalty(in);
    robot.motion = getEnum(in, "motion", MotionRequest::numOfMotions);
    robot.activity = getEnum(in, "activity", BehaviorStatus::numOfActivitys);
    robot.action = getInRange(in, &BinaryReader::i8, "action", -1, DefenderAction::numOfActions - 1);
    robot.headPan = getFinite(in, "headPan");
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

void MatchLogPayload::decode(const char* data, std::size_t size, std::size_t robots, MatchLogEvent& event)
{
  if(size != MatchLogFormat::eventPayloadSize)
    throw BinaryReadError(0, "the event payload has " + std::to_string(size) + " bytes instead of " + std::to_string(MatchLogFormat::eventPayloadSize));
  BinaryReader in = reader(data, size, "event", "its fields");
  event.time = in.u32();
  event.type = getEnum(in, "type", SimEvent::placement + 1); // placement is the last type
  event.robot = getInRange(in, &BinaryReader::i8, "robot", -1, static_cast<long long>(robots) - 1);
  event.team = getInRange(in, &BinaryReader::i8, "team", -1, 1);
  event.detail = in.i32();
  event.x = getFinite(in, "x");
  event.y = getFinite(in, "y");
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
