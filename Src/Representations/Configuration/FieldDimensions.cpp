/**
 * @file FieldDimensions.cpp
 *
 * This file implements the representation of the dimensions of the field.
 */

#include "FieldDimensions.h"
#include "Tools/Messages.h"
#include "Platform/File.h"
#include "Tools/Math/Constants.h"
#include "Tools/Streams/ParameterRules.h"
#include <cmath>

void FieldDimensions::LinesTable::push(const Pose2f& p, float l, bool isPartOfCircle)
{
  push(p.translation, p * Vector2f(l, 0.f), isPartOfCircle);
}

void FieldDimensions::LinesTable::push(const Vector2f& s, const Vector2f& e, bool isPartOfCircle)
{
  Line line;
  line.from = s;
  line.to = e;
  line.isPartOfCircle = isPartOfCircle;
  lines.push_back(line);
}

void FieldDimensions::LinesTable::pushCircle(const Vector2f& center, float radius, int numOfSegments)
{
  if(numOfSegments < 3 || radius <= 0.f)
    return;
  const float step = pi2 / static_cast<float>(numOfSegments);
  const Vector2f first = center + Vector2f(radius, 0.f);
  Vector2f previous = first;
  for(int i = 1; i <= numOfSegments; ++i)
  {
    const float angle = step * static_cast<float>(i);
    const Vector2f next = i == numOfSegments ? first : Vector2f(center + Vector2f(std::cos(angle), std::sin(angle)) * radius);
    push(previous, next, true);
    previous = next;
  }
}

void FieldDimensions::load()
{
  const std::string path = File::findConfigFile("fieldDimensions.cfg");
  if(path.empty())
    throw ConfigError(Messages::notOnSearchPath("fieldDimensions.cfg"));
  InSymbolicMapFile stream(path);
  if(!stream.exists())
    throw ConfigError(path + ": cannot be opened");
  stream >> *this;
  ParameterRules rules(stream);
  rules.positive("xPosOpponentGroundLine", xPosOpponentGroundLine);
  rules.positive("yPosLeftSideline", yPosLeftSideline);
  if(!(xPosOwnGroundLine < 0.f))
    rules.broken("xPosOwnGroundLine", xPosOwnGroundLine, "< 0");
  if(!(yPosRightSideline < 0.f))
    rules.broken("yPosRightSideline", yPosRightSideline, "< 0");
  rules.atLeast("xPosOpponentFieldBorder", xPosOpponentFieldBorder, xPosOpponentGroundLine);
  rules.atLeast("yPosLeftFieldBorder", yPosLeftFieldBorder, yPosLeftSideline);
  if(!(xPosOwnFieldBorder <= xPosOwnGroundLine))
    rules.broken("xPosOwnFieldBorder", xPosOwnFieldBorder, "<= xPosOwnGroundLine (" + ParameterRules::format(xPosOwnGroundLine) + ")");
  if(!(yPosRightFieldBorder <= yPosRightSideline))
    rules.broken("yPosRightFieldBorder", yPosRightFieldBorder, "<= yPosRightSideline (" + ParameterRules::format(yPosRightSideline) + ")");
  rules.positive("fieldLinesWidth", fieldLinesWidth);
  rules.positive("centerCircleRadius", centerCircleRadius);
  rules.nonNegative("goalPostRadius", goalPostRadius);
  rules.nonNegative("crossBarRadius", crossBarRadius);
  rules.positive("goalHeight", goalHeight);
  rules.nonNegative("penaltyMarkSize", penaltyMarkSize);
  rules.check();
}

float FieldDimensions::clipToCarpet(Vector2f& v) const
{
  const Vector2f old = v;
  v.x() = std::max(xPosOwnFieldBorder, std::min(v.x(), xPosOpponentFieldBorder));
  v.y() = std::max(yPosRightFieldBorder, std::min(v.y(), yPosLeftFieldBorder));
  return (v - old).norm();
}

float FieldDimensions::clipToField(Vector2f& v) const
{
  const Vector2f old = v;
  v.x() = std::max(xPosOwnGroundLine, std::min(v.x(), xPosOpponentGroundLine));
  v.y() = std::max(yPosRightSideline, std::min(v.y(), yPosLeftSideline));
  return (v - old).norm();
}

Pose2f FieldDimensions::randomPoseOnField() const
{
  thread_local std::mt19937 generator;
  return randomPoseOnField(generator);
}

Pose2f FieldDimensions::randomPoseOnField(std::mt19937& generator) const
{
  return Pose2f::random(Rangef(-pi, pi), Rangef(xPosOwnGroundLine, xPosOpponentGroundLine),
    Rangef(yPosRightSideline, yPosLeftSideline), generator);
}

Pose2f FieldDimensions::randomPoseOnCarpet() const
{
  thread_local std::mt19937 generator;
  return randomPoseOnCarpet(generator);
}

Pose2f FieldDimensions::randomPoseOnCarpet(std::mt19937& generator) const
{
  return Pose2f::random(Rangef(-pi, pi), Rangef(xPosOwnFieldBorder, xPosOpponentFieldBorder),
    Rangef(yPosRightFieldBorder, yPosLeftFieldBorder), generator);
}

void FieldDimensions::serialize(In* in, Out* out)
{
  SimpleFieldDimensions::serialize(in, out);
  Streaming::streamIt(in, out, "goalFrameLines", goalFrameLines.lines);
  Streaming::streamIt(in, out, "fieldLines", straightFieldLines.lines);
  Streaming::streamIt(in, out, "centerCircle", centerCircle);
  Streaming::streamIt(in, out, "corners", corners);

  if(in)
  {
    fieldLines = straightFieldLines;
    fieldLines.pushCircle(centerCircle.center, centerCircle.radius, centerCircle.numOfSegments);

    fieldLinesWithGoalFrame.lines = fieldLines.lines;
    fieldLinesWithGoalFrame.lines.insert(fieldLinesWithGoalFrame.lines.end(), goalFrameLines.lines.begin(), goalFrameLines.lines.end());

    boundary = Boundary();
    boundary.add(Vector2f(xPosOpponentFieldBorder, yPosLeftFieldBorder));
    boundary.add(Vector2f(xPosOwnFieldBorder, yPosRightFieldBorder));
  }
}
