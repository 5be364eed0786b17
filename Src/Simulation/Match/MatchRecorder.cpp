/**
 * @file Simulation/Match/MatchRecorder.cpp
 */

#include "MatchRecorder.h"
#include "MatchLogPaths.h"

MatchRecorder::MatchRecorder(const std::string& path, const Match& match, const std::string& created) : writer(path, header(match, created))
{
  writer.write(frame(match));
}

MatchRecorder::MatchRecorder(const std::string& path, const MatchLogHeader& header, const Match& match) : writer(path, header)
{
  writer.write(frame(match));
}

MatchLogHeader MatchRecorder::header(const Match& match, const std::string& created)
{
  const SimModel& model = match.model();
  MatchLogHeader header;
  header.seed = match.setup().seed;
  MatchLogPaths::record(header, match.setup().scene, match.setup().configDirectory);
  header.stepDuration = static_cast<std::uint32_t>(model.match.stepDuration);
  header.behaviorRate = static_cast<std::uint32_t>(model.match.behaviorRate);
  header.halfDuration = static_cast<std::uint32_t>(model.referee.halfDuration);
  header.teamNumbers[0] = static_cast<std::uint16_t>(model.match.firstTeamNumber);
  header.teamNumbers[1] = static_cast<std::uint16_t>(model.match.secondTeamNumber);
  for(const SimModel::Robot& robot : model.robots)
  {
    MatchLogRobot entry;
    entry.name = robot.name;
    entry.team = static_cast<std::uint8_t>(robot.team);
    entry.number = static_cast<std::uint8_t>(robot.number);
    entry.teamColor = robot.teamColor;
    entry.scenario = match.setup().scenarios[robot.team];
    header.robots.push_back(entry);
  }
  header.created = created;
  return header;
}

MatchLogFrame MatchRecorder::frame(const Match& match)
{
  MatchLogFrame frame;
  fill(match, frame);
  return frame;
}

void MatchRecorder::fill(const Match& match, MatchLogFrame& frame)
{
  const WorldState& state = match.state();
  frame.time = state.time;
  frame.state = state.game.state;
  frame.setPlay = state.game.setPlay;
  frame.kickingTeam = static_cast<std::uint8_t>(state.game.kickingTeam);
  frame.firstHalf = state.game.firstHalf ? 1 : 0;
  frame.score[0] = static_cast<std::uint8_t>(std::min(255, state.game.score[0]));
  frame.score[1] = static_cast<std::uint8_t>(std::min(255, state.game.score[1]));
  frame.timeRemaining = state.game.timeRemaining;
  frame.ballX = state.ball.position.x();
  frame.ballY = state.ball.position.y();
  frame.ballVx = state.ball.velocity.x();
  frame.ballVy = state.ball.velocity.y();
  frame.robots.resize(static_cast<std::size_t>(state.robotCount));
  for(int i = 0; i < state.robotCount; ++i)
  {
    const SimRobotState& robot = state.robots[i];
    const SimulatedRobot& simulated = match.robot(i);
    MatchLogRobotFrame& entry = frame.robots[static_cast<std::size_t>(i)];
    entry.x = robot.pose.translation.x();
    entry.y = robot.pose.translation.y();
    entry.rotation = robot.pose.rotation;
    entry.phase = robot.phase;
    entry.penalty = robot.penalty;
    entry.motion = static_cast<std::uint8_t>(simulated.motionRequest().motion);
    entry.activity = static_cast<std::uint8_t>(simulated.behaviorStatus().activity);
    entry.action = simulated.behaviorStatus().activity == BehaviorStatus::mcsdaDefender && simulated.defenderAction()
      ? static_cast<std::int8_t>(simulated.defenderAction()->chosenAction)
      : static_cast<std::int8_t>(-1);
    entry.headPan = robot.headPan;
    int depth = -1;
    const std::string* skill = nullptr;
    for(const ActivationGraph::Node& node : simulated.activationGraph().graph)
      if(node.depth > depth)
      {
        depth = node.depth;
        skill = &node.option;
      }
    if(skill)
      entry.skill = *skill;
    else
      entry.skill.clear();
  }
}

void MatchRecorder::record(const Match& match)
{
  for(const SimEvent& event : match.events())
  {
    MatchLogEvent entry;
    entry.time = event.time;
    entry.type = event.type;
    entry.robot = static_cast<std::int8_t>(event.robot);
    entry.team = static_cast<std::int8_t>(event.team);
    entry.detail = event.detail;
    entry.x = event.position.x();
    entry.y = event.position.y();
    writer.write(entry);
  }
  if(match.thoughtInLastStep())
  {
    fill(match, current);
    writer.write(current);
  }
}

void MatchRecorder::close(const Match& match)
{
  const std::uint8_t score[2] = {static_cast<std::uint8_t>(std::min(255, match.state().game.score[0])), static_cast<std::uint8_t>(std::min(255, match.state().game.score[1]))};
  writer.close(match.state().time, score);
}
