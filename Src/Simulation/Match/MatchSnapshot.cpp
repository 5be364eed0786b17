/**
 * @file Simulation/Match/MatchSnapshot.cpp
 */

#include "MatchSnapshot.h"
#include "Tools/Streams/OutStreams.h"

MatchSnapshot::MatchSnapshot(const Match& match) : frozen(new Match(match)) {}

std::unique_ptr<Match> MatchSnapshot::start() const
{
  return std::unique_ptr<Match>(new Match(*frozen));
}

namespace
{
  std::string text(const Streamable& representation)
  {
    OutMapString stream;
    const_cast<Streamable&>(representation).serialize(nullptr, &stream);
    return stream.text();
  }

  std::string providerOf(const RobotProcess& process, const std::string& representation)
  {
    for(const ModuleManager::Node& node : process.getModules().getNodes())
      for(const ModuleBase::Info& info : node.provides)
        if(representation == info.representation)
          return node.descriptor->name;
    return "the simulator";
  }

  /** The first line in which two texts differ. */
  std::string firstLine(const std::string& a, const std::string& b)
  {
    std::size_t start = 0;
    while(start < a.size() && start < b.size())
    {
      const std::size_t endA = a.find('\n', start), endB = b.find('\n', start);
      const std::string lineA = a.substr(start, endA - start), lineB = b.substr(start, endB - start);
      if(lineA != lineB)
        return "'" + lineA + "' against '" + lineB + "'";
      if(endA == std::string::npos || endB == std::string::npos)
        break;
      start = endA + 1;
    }
    return "one is longer";
  }
}

std::string MatchSnapshots::firstDifference(Match& a, Match& b)
{
  if(a.state().time != b.state().time || a.frames() != b.frames())
    return "the clocks differ: " + std::to_string(a.state().time) + " ms, frame " + std::to_string(a.frames()) + " against " + std::to_string(b.state().time) +
      " ms, frame " + std::to_string(b.frames());
  for(int i = 0; i < a.state().robotCount; ++i)
  {
    RobotProcess& pa = a.robot(i).process();
    RobotProcess& pb = b.robot(i).process();
    const std::string robot = "robot " + std::to_string(i) + " (team " + std::to_string(a.model().robots[i].team + 1) + ", number " + std::to_string(a.model().robots[i].number) + ")";
    const std::vector<std::string> names = pa.getBlackboard().getNames();
    if(names != pb.getBlackboard().getNames())
      return robot + ": the blackboards hold different representations";
    for(const std::string& name : names)
    {
      const std::string ta = text(pa.getBlackboard()[name]), tb = text(pb.getBlackboard()[name]);
      if(ta != tb)
        return robot + ": representation " + name + " (provided by " + providerOf(pa, name) + ") differs: " + firstLine(ta, tb);
    }
  }
  return "";
}

void MatchSnapshots::verify(Match& match, int frames)
{
  const std::unique_ptr<Match> copy = MatchSnapshot(match).start();
  const unsigned start = match.frames();
  while(static_cast<int>(match.frames() - start) < frames && !match.isOver())
  {
    const bool goesOn = match.step();
    copy->step();
    if(!match.thoughtInLastStep() && goesOn)
      continue;
    const std::string difference = firstDifference(match, *copy);
    if(!difference.empty())
      throw SnapshotMismatch("a copy of the match at " + std::to_string(match.state().time) + " ms differs from it " + std::to_string(match.frames() - start) +
        " behaviour frame(s) after the snapshot: " + difference + " (a module, card or skill whose copy does not keep its state)");
  }
}
