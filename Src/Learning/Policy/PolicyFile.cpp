/**
 * @file Learning/Policy/PolicyFile.cpp
 *
 * Writing and reading policy files with the framework's streams.
 */

#include "PolicyFile.h"
#include "Tools/Messages.h"
#include "Platform/File.h"
#include "Tools/Streams/InStreams.h"
#include "Tools/Streams/OutStreams.h"

std::string PolicyFile::text(const DefenderPolicy& policy)
{
  std::size_t nodes = 0;
  for(const DefenderPolicyTree& tree : policy.trees)
    nodes += tree.nodes.size();
  OutMapString stream;
  stream << policy;
  std::string name = policy.name;
  for(char& c : name)
    if(c == '\n' || c == '\r')
      c = ' ';
  return "// MCSDA defender policy written by mcsda: " + name + "; iteration " + std::to_string(policy.iteration) + ", " + std::to_string(policy.trees.size()) +
    " trees, " + std::to_string(nodes) +
    " nodes.\n"
    "// Features: 0 robot x, 1 robot y, 2 ball x, 3 ball y, 4 ball vx, 5 ball vy (own field frame, mm, mm/s).\n" +
    (policy.usesGoalLine() ? "// Goal-line features: 6 offset from the line from the own goal centre to the ball (mm, left +), 7 fraction along it, 8 robot - ball x, 9 y (mm).\n" : "") +
    stream.text();
}

void PolicyFile::write(const std::string& path, const DefenderPolicy& policy)
{
  File::writeAtomically(path, text(policy));
}

DefenderPolicy PolicyFile::read(const std::string& path)
{
  std::string text;
  if(!File::readText(path, text))
    throw UnreadableFileError(path);
  InMapString stream(text, path);
  DefenderPolicy policy;
  stream >> policy;
  const std::string problem = policy.check();
  if(!problem.empty())
    throw ConfigError(path + ": invalid policy: " + problem);
  return policy;
}
