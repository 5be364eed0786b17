/**
 * @file Simulation/Match/MatchLogPayload.cpp
 *
 * Encoding and decoding side by side, field by field, so that both follow the same layout.
 */

#include "MatchLogPayload.h"
#include "MatchLogFormat.h"
#include <cmath>
#include <cstdint>
#include <cstring>

namespace
{
  using Bytes = std::vector<unsigned char>;

  template<typename T> void putUnsigned(Bytes& out, T value)
  {
    unsigned char bytes[sizeof(T)];
    for(std::size_t i = 0; i < sizeof(T); ++i)
      bytes[i] = static_cast<unsigned char>(value >> (8 * i));
    out.insert(out.end(), bytes, bytes + sizeof(T));
  }

  void putU8(Bytes& out, std::uint8_t value) { out.push_back(value); }
  void putI8(Bytes& out, std::int8_t value) { out.push_back(static_cast<unsigned char>(value)); }
  void putU16(Bytes& out, std::uint16_t value) { putUnsigned(out, value); }
  void putU32(Bytes& out, std::uint32_t value) { putUnsigned(out, value); }
  void putI32(Bytes& out, std::int32_t value) { putUnsigned(out, static_cast<std::uint32_t>(value)); }
  void putU64(Bytes& out, std::uint64_t value) { putUnsigned(out, value); }

  void putF32(Bytes& out, float value)
  {
    std::uint32_t bits;
    std::memcpy(&bits, &value, sizeof(bits));
    putUnsigned(out, bits);
  }

  void putString(Bytes& out, const std::string& value)
  {
    if(value.size() > MatchLogFormat::maxStringLength)
      throw std::invalid_argument("a string of " + std::to_string(value.size()) + " bytes is too long (at most " + std::to_string(MatchLogFormat::maxStringLength) + ")");
    putU32(out, static_cast<std::uint32_t>(value.size()));
    out.insert(out.end(), value.begin(), value.end());
  }

  void putRobotCount(Bytes& out, std::size_t robots)
  {
    if(robots > MatchLogFormat::maxRobots)
      throw std::invalid_argument(std::to_string(robots) + " robots are more than " + std::to_string(MatchLogFormat::maxRobots));
    putU8(out, static_cast<std::uint8_t>(robots));
  }

  /** Reads a payload front to back; part names what is being read, for the messages. */
  class Cursor
  {
  public:
    Cursor(const unsigned char* data, std::size_t size, const char* record, const char* part) : part(part), data(data), size(size), record(record) {}

    std::string part; /**< What is being read, e.g. "robot 2 of 10" */

    std::uint8_t u8() { return static_cast<std::uint8_t>(getUnsigned<std::uint8_t>()); }
    std::int8_t i8() { return static_cast<std::int8_t>(getUnsigned<std::uint8_t>()); }
    std::uint16_t u16() { return getUnsigned<std::uint16_t>(); }
    std::uint32_t u32() { return getUnsigned<std::uint32_t>(); }
    std::int32_t i32() { return static_cast<std::int32_t>(getUnsigned<std::uint32_t>()); }
    std::uint64_t u64() { return getUnsigned<std::uint64_t>(); }

    float f32()
    {
      const std::uint32_t bits = getUnsigned<std::uint32_t>();
      float value;
      std::memcpy(&value, &bits, sizeof(value));
      return value;
    }

    std::string string()
    {
      const std::size_t start = position;
      const std::uint32_t length = u32();
      if(length > MatchLogFormat::maxStringLength)
        throw MatchLogPayload::Error(start, "a string of " + std::to_string(length) + " bytes in " + part + " is too long (at most " + std::to_string(MatchLogFormat::maxStringLength) + ")");
      need(length);
      std::string value(reinterpret_cast<const char*>(data + position), length);
      position += length;
      return value;
    }

    /** The robot count, at most maxRobots. */
    std::size_t robotCount()
    {
      const std::size_t start = position;
      const std::size_t robots = u8();
      if(robots > MatchLogFormat::maxRobots)
        throw MatchLogPayload::Error(start, "the " + std::string(record) + " has " + std::to_string(robots) + " robots, more than " + std::to_string(MatchLogFormat::maxRobots));
      return robots;
    }

    /** Throws unless the payload has been read exactly. */
    void finish() const
    {
      if(position != size)
        throw MatchLogPayload::Error(position, "the " + std::string(record) + " payload (" + std::to_string(size) + " bytes) has " + std::to_string(size - position) + " bytes after " + part);
    }

    std::size_t position = 0;

  private:
    void need(std::size_t bytes) const
    {
      if(size - position < bytes)
        throw MatchLogPayload::Error(position, "the " + std::string(record) + " payload (" + std::to_string(size) + " bytes) ends inside " + part);
    }

    template<typename T> T getUnsigned()
    {
      need(sizeof(T));
      T value = 0;
      for(std::size_t i = 0; i < sizeof(T); ++i)
        value = static_cast<T>(value | static_cast<T>(data[position + i]) << (8 * i));
      position += sizeof(T);
      return value;
    }

    const unsigned char* data;
    std::size_t size;
    const char* record;
  };

  std::string robotPart(std::size_t index, std::size_t robots)
  {
    return "robot " + std::to_string(index + 1) + " of " + std::to_string(robots);
  }
}

void MatchLogPayload::append(Bytes& out, const MatchLogHeader& header)
{
  putU64(out, header.seed);
  putString(out, header.scene);
  putString(out, header.configDirectory);
  putU32(out, header.stepDuration);
  putU32(out, header.behaviorRate);
  putU32(out, header.halfDuration);
  putU16(out, header.teamNumbers[0]);
  putU16(out, header.teamNumbers[1]);
  putRobotCount(out, header.robots.size());
  for(const MatchLogRobot& robot : header.robots)
  {
    if(robot.team > 1)
      throw std::invalid_argument("robot " + robot.name + " has team " + std::to_string(robot.team) + " (must be 0 or 1)");
    putString(out, robot.name);
    putU8(out, robot.team);
    putU8(out, robot.number);
    putString(out, robot.teamColor);
    putString(out, robot.scenario);
  }
  putString(out, header.created);
}

void MatchLogPayload::decode(const unsigned char* data, std::size_t size, MatchLogHeader& header)
{
  Cursor in(data, size, "header", "the match fields");
  header.seed = in.u64();
  header.scene = in.string();
  header.configDirectory = in.string();
  header.stepDuration = in.u32();
  header.behaviorRate = in.u32();
  header.halfDuration = in.u32();
  header.teamNumbers[0] = in.u16();
  header.teamNumbers[1] = in.u16();
  const std::size_t robots = in.robotCount();
  header.robots.resize(robots);
  for(std::size_t i = 0; i < robots; ++i)
  {
    in.part = robotPart(i, robots);
    MatchLogRobot& robot = header.robots[i];
    robot.name = in.string();
    const std::size_t teamPosition = in.position;
    robot.team = in.u8();
    if(robot.team > 1)
      throw Error(teamPosition, "robot " + std::to_string(i + 1) + " has team " + std::to_string(robot.team) + " (must be 0 or 1)");
    robot.number = in.u8();
    robot.teamColor = in.string();
    robot.scenario = in.string();
  }
  in.part = "the created text";
  header.created = in.string();
  in.part = "its last field";
  in.finish();
}

void MatchLogPayload::append(Bytes& out, const MatchLogFrame& frame)
{
  putU32(out, frame.time);
  putU8(out, frame.state);
  putU8(out, frame.setPlay);
  putU8(out, frame.kickingTeam);
  putU8(out, frame.firstHalf);
  putU8(out, frame.score[0]);
  putU8(out, frame.score[1]);
  putI32(out, frame.timeRemaining);
  putF32(out, frame.ballX);
  putF32(out, frame.ballY);
  putF32(out, frame.ballVx);
  putF32(out, frame.ballVy);
  putRobotCount(out, frame.robots.size());
  for(const MatchLogRobotFrame& robot : frame.robots)
  {
    putF32(out, robot.x);
    putF32(out, robot.y);
    putF32(out, robot.rotation);
    putU8(out, robot.phase);
    putU8(out, robot.penalty);
    putU8(out, robot.motion);
    putU8(out, robot.activity);
    putI8(out, robot.action);
    putF32(out, robot.headPan);
    putString(out, robot.skill);
  }
}

void MatchLogPayload::decode(const unsigned char* data, std::size_t size, std::size_t robots, MatchLogFrame& frame)
{
  Cursor in(data, size, "frame", "the game and ball fields");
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
  const std::size_t countPosition = in.position;
  const std::size_t count = in.robotCount();
  if(count != robots)
    throw Error(countPosition, "the frame has " + std::to_string(count) + " robots, the header names " + std::to_string(robots));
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
    robot.skill = in.string();
  }
  in.part = "its " + std::to_string(count) + " robots";
  in.finish();
}

void MatchLogPayload::append(Bytes& out, const MatchLogEvent& event)
{
  putU32(out, event.time);
  putU8(out, event.type);
  putI8(out, event.robot);
  putI8(out, event.team);
  putI32(out, event.detail);
  putF32(out, event.x);
  putF32(out, event.y);
}

void MatchLogPayload::decode(const unsigned char* data, std::size_t size, MatchLogEvent& event)
{
  if(size != MatchLogFormat::eventPayloadSize)
    throw Error(0, "the event payload has " + std::to_string(size) + " bytes instead of " + std::to_string(MatchLogFormat::eventPayloadSize));
  Cursor in(data, size, "event", "its fields");
  event.time = in.u32();
  event.type = in.u8();
  event.robot = in.i8();
  event.team = in.i8();
  event.detail = in.i32();
  event.x = in.f32();
  event.y = in.f32();
}

void MatchLogPayload::append(Bytes& out, const MatchLogEnd& end)
{
  putU32(out, end.frames);
  putU32(out, end.events);
  putU32(out, end.time);
  putU8(out, end.score[0]);
  putU8(out, end.score[1]);
}

void MatchLogPayload::decode(const unsigned char* data, std::size_t size, MatchLogEnd& end)
{
  if(size != MatchLogFormat::endPayloadSize)
    throw Error(0, "the end payload has " + std::to_string(size) + " bytes instead of " + std::to_string(MatchLogFormat::endPayloadSize));
  Cursor in(data, size, "end", "its fields");
  end.frames = in.u32();
  end.events = in.u32();
  end.time = in.u32();
  end.score[0] = in.u8();
  end.score[1] = in.u8();
}

namespace
{
  /** What is wrong with the structure of a search, empty if nothing. */
  std::string searchProblem(const MatchLogSearch& search)
  {
    if(search.actions.empty() || search.actions.size() > MatchLogFormat::maxSearchActions)
      return "a search with " + std::to_string(search.actions.size()) + " actions (1 to " + std::to_string(MatchLogFormat::maxSearchActions) + ")";
    if(search.policyAction < -1 || search.policyAction >= static_cast<int>(MatchLogFormat::maxSearchActions))
      return "a search whose policy action is " + std::to_string(search.policyAction) + " (-1 to " + std::to_string(MatchLogFormat::maxSearchActions - 1) + ")";
    bool bestEvaluated = false;
    for(std::size_t a = 0; a < search.actions.size(); ++a)
    {
      const MatchLogActionValue& action = search.actions[a];
      if(action.action >= MatchLogFormat::maxSearchActions || (a > 0 && action.action <= search.actions[a - 1].action))
        return "a search whose action " + std::to_string(a + 1) + " is " + std::to_string(action.action) + " (actions are 0 to " + std::to_string(MatchLogFormat::maxSearchActions - 1) + ", each once, in increasing order)";
      bestEvaluated |= action.action == search.best;
      if(!std::isfinite(action.value))
        return "a search whose action " + std::to_string(action.action) + " has the value " + std::to_string(action.value);
      if(action.rollouts.empty() || action.rollouts.size() > MatchLogFormat::maxRollouts)
        return "a search whose action " + std::to_string(action.action) + " has " + std::to_string(action.rollouts.size()) + " rollouts (1 to " + std::to_string(MatchLogFormat::maxRollouts) + ")";
      for(std::size_t k = 0; k < action.rollouts.size(); ++k)
      {
        const MatchLogRollout& rollout = action.rollouts[k];
        const std::string which = "rollout " + std::to_string(k + 1) + " of action " + std::to_string(action.action);
        if(rollout.learner.empty() || rollout.learner.size() > MatchLogFormat::maxRolloutPoints || rollout.ball.size() != rollout.learner.size())
          return "a search whose " + which + " has " + std::to_string(rollout.learner.size()) + " learner and " + std::to_string(rollout.ball.size()) + " ball points (as many, 1 to " + std::to_string(MatchLogFormat::maxRolloutPoints) + ")";
        bool finite = std::isfinite(rollout.value);
        for(std::size_t p = 0; p < rollout.learner.size(); ++p)
          finite = finite && std::isfinite(rollout.learner[p].x) && std::isfinite(rollout.learner[p].y) && std::isfinite(rollout.ball[p].x) && std::isfinite(rollout.ball[p].y);
        if(!finite)
          return "a search whose " + which + " has a value or point that is not a finite number";
      }
    }
    if(!bestEvaluated)
      return "a search whose best action " + std::to_string(search.best) + " is not one it evaluated";
    return "";
  }
}

void MatchLogPayload::append(Bytes& out, const MatchLogSearch& search)
{
  const std::string problem = searchProblem(search);
  if(!problem.empty())
    throw std::invalid_argument(problem);
  putU32(out, search.time);
  putU16(out, search.iteration);
  putU8(out, search.robot);
  putI8(out, search.policyAction);
  putU8(out, search.best);
  putU8(out, static_cast<std::uint8_t>(search.actions.size()));
  for(const MatchLogActionValue& action : search.actions)
  {
    putU8(out, action.action);
    putF32(out, action.value);
    putU8(out, static_cast<std::uint8_t>(action.rollouts.size()));
    for(const MatchLogRollout& rollout : action.rollouts)
    {
      putF32(out, rollout.value);
      putU8(out, static_cast<std::uint8_t>(rollout.learner.size()));
      for(std::size_t p = 0; p < rollout.learner.size(); ++p)
      {
        putF32(out, rollout.learner[p].x);
        putF32(out, rollout.learner[p].y);
        putF32(out, rollout.ball[p].x);
        putF32(out, rollout.ball[p].y);
      }
    }
  }
}

void MatchLogPayload::decode(const unsigned char* data, std::size_t size, std::size_t robots, MatchLogSearch& search)
{
  Cursor in(data, size, "search", "the decision fields");
  search.time = in.u32();
  search.iteration = in.u16();
  const std::size_t robotPosition = in.position;
  search.robot = in.u8();
  if(search.robot >= robots)
    throw Error(robotPosition, "the search is of robot index " + std::to_string(search.robot) + ", the header names " + std::to_string(robots) + " robots");
  search.policyAction = in.i8();
  search.best = in.u8();
  search.actions.resize(in.u8());
  for(std::size_t a = 0; a < search.actions.size(); ++a)
  {
    MatchLogActionValue& action = search.actions[a];
    in.part = "action " + std::to_string(a + 1) + " of " + std::to_string(search.actions.size());
    action.action = in.u8();
    action.value = in.f32();
    action.rollouts.resize(in.u8());
    for(std::size_t k = 0; k < action.rollouts.size(); ++k)
    {
      in.part = "rollout " + std::to_string(k + 1) + " of action " + std::to_string(a + 1);
      MatchLogRollout& rollout = action.rollouts[k];
      rollout.value = in.f32();
      const std::size_t points = in.u8();
      rollout.learner.resize(points);
      rollout.ball.resize(points);
      for(std::size_t p = 0; p < points; ++p)
      {
        rollout.learner[p].x = in.f32();
        rollout.learner[p].y = in.f32();
        rollout.ball[p].x = in.f32();
        rollout.ball[p].y = in.f32();
      }
    }
  }
  in.part = "its " + std::to_string(search.actions.size()) + " actions";
  in.finish();
  const std::string problem = searchProblem(search);
  if(!problem.empty())
    throw Error(0, problem);
}
