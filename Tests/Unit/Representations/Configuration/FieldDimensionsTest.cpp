/**
 * @file FieldDimensionsTest.cpp
 *
 * Tests of FieldDimensions: loading the shipped fieldDimensions.cfg with its symbolic values,
 * errors in symbolic values, the derived tables and the geometric methods.
 */

#include "Representations/Configuration/FieldDimensions.h"
#include "Platform/File.h"
#include "Tools/Global.h"
#include "Tools/Settings.h"
#include "Tools/Streams/InStreams.h"
#include "Tools/Streams/OutStreams.h"
#include "Unit/TemporaryFolder.h"
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <regex>
#include <string>
#include <filesystem>

namespace
{
  const std::string configDirectory = std::string(MCSDA_SOURCE_DIR) + "/Config";

  /** Loads the shipped field dimensions. */
  FieldDimensions loadDefault()
  {
    Settings settings;
    Global::Scope scope(settings, configDirectory);
    FieldDimensions fieldDimensions;
    fieldDimensions.load();
    return fieldDimensions;
  }

  /** The text of the shipped fieldDimensions.cfg. */
  std::string defaultText()
  {
    std::string text;
    EXPECT_TRUE(File::readText(configDirectory + "/Locations/Default/fieldDimensions.cfg", text));
    return text;
  }

  /** A temporary configuration folder with a fieldDimensions.cfg, removed at the end of the test. */
  class TemporaryConfig
  {
  public:
    explicit TemporaryConfig(const std::string& fieldDimensions) : directory(folder.root().string()), file(folder.path("Locations/Default/fieldDimensions.cfg"))
    {
      std::filesystem::create_directories(folder.path("Locations/Default"));
      File::writeAtomically(file, fieldDimensions);
    }

  private:
    const TemporaryFolder folder;

  public:
    std::string directory;
    std::string file;
  };

  /** Replaces the first occurrence of a text (which must exist). */
  std::string replace(std::string text, const std::string& what, const std::string& by)
  {
    const std::size_t pos = text.find(what);
    EXPECT_NE(pos, std::string::npos) << what;
    if(pos != std::string::npos)
      text.replace(pos, what.size(), by);
    return text;
  }
}

TEST(FieldDimensionsTest, LoadsTheIndoorField2020)
{
  const FieldDimensions fd = loadDefault();
  EXPECT_EQ(fd.xPosOpponentFieldBorder, 5200.f);
  EXPECT_EQ(fd.xPosOpponentGoal, 5055.f);
  EXPECT_EQ(fd.xPosOpponentGoalPost, 4525.f);
  EXPECT_EQ(fd.xPosOpponentGroundLine, 4500.f);
  EXPECT_EQ(fd.xPosOpponentGoalArea, 3900.f);
  EXPECT_EQ(fd.xPosOpponentPenaltyMark, 3200.f);
  EXPECT_EQ(fd.xPosOpponentPenaltyArea, 2850.f);
  EXPECT_EQ(fd.xPosPenaltyStrikerStartPosition, 2850.f);
  EXPECT_EQ(fd.xPosHalfWayLine, 0.f);
  EXPECT_EQ(fd.xPosOwnPenaltyArea, -2850.f);
  EXPECT_EQ(fd.xPosOwnPenaltyMark, -3200.f);
  EXPECT_EQ(fd.xPosOwnGoalArea, -3900.f);
  EXPECT_EQ(fd.xPosOwnGroundLine, -4500.f);
  EXPECT_EQ(fd.xPosOwnGoalPost, -4525.f);
  EXPECT_EQ(fd.xPosOwnGoal, -5055.f);
  EXPECT_EQ(fd.xPosOwnFieldBorder, -5200.f);
  EXPECT_EQ(fd.yPosLeftFieldBorder, 3700.f);
  EXPECT_EQ(fd.yPosLeftSideline, 3000.f);
  EXPECT_EQ(fd.yPosLeftPenaltyArea, 2000.f);
  EXPECT_EQ(fd.yPosLeftGoalArea, 1100.f);
  EXPECT_EQ(fd.yPosLeftGoal, 800.f);
  EXPECT_EQ(fd.yPosCenterGoal, 0.f);
  EXPECT_EQ(fd.yPosRightGoal, -800.f);
  EXPECT_EQ(fd.yPosRightGoalArea, -1100.f);
  EXPECT_EQ(fd.yPosRightPenaltyArea, -2000.f);
  EXPECT_EQ(fd.yPosRightSideline, -3000.f);
  EXPECT_EQ(fd.yPosRightFieldBorder, -3700.f);
  EXPECT_EQ(fd.fieldLinesWidth, 50.f);
  EXPECT_EQ(fd.centerCircleRadius, 750.f);
  EXPECT_EQ(fd.goalPostRadius, 50.f);
  EXPECT_EQ(fd.crossBarRadius, 50.f);
  EXPECT_EQ(fd.goalHeight, 900.f);
  EXPECT_EQ(fd.penaltyMarkSize, 100.f);
}

TEST(FieldDimensionsTest, ShippedFileUsesSymbolicValues)
{
  const std::string text = defaultText();
  EXPECT_NE(text.find("xPosOwnGoal = -xPosOpponentGoal;"), std::string::npos);
  EXPECT_NE(text.find("crossBarRadius = goalPostRadius;"), std::string::npos);
}

TEST(FieldDimensionsTest, SymbolsAreResolvedInNestedValues)
{
  const FieldDimensions fd = loadDefault();
  ASSERT_EQ(fd.goalFrameLines.lines.size(), 6u);
  EXPECT_EQ(fd.goalFrameLines.lines[0].from, Vector2f(-4525.f, 800.f));
  EXPECT_EQ(fd.goalFrameLines.lines[0].to, Vector2f(-5055.f, 800.f));
  EXPECT_EQ(fd.goalFrameLines.lines[5].to, Vector2f(4525.f, -800.f));

  // 22 straight lines and 16 segments of the center circle.
  ASSERT_EQ(fd.fieldLines.lines.size(), 22u + 16u);
  EXPECT_EQ(fd.fieldLines.lines[0].from, Vector2f(-4500.f, -3000.f));
  EXPECT_FALSE(fd.fieldLines.lines[0].isPartOfCircle);
  EXPECT_EQ(fd.fieldLines.lines[19].from, Vector2f(-3250.f, 0.f));
  EXPECT_EQ(fd.fieldLines.lines[20].from, Vector2f(-3200.f, -50.f));
  for(std::size_t i = 22; i < fd.fieldLines.lines.size(); ++i)
  {
    const FieldDimensions::LinesTable::Line& line = fd.fieldLines.lines[i];
    EXPECT_TRUE(line.isPartOfCircle);
    EXPECT_NEAR(line.from.norm(), 750.f, 0.01f);
    EXPECT_NEAR(line.to.norm(), 750.f, 0.01f);
  }
  EXPECT_EQ(fd.fieldLines.lines[22].from, fd.fieldLines.lines.back().to); // closed
  EXPECT_EQ(fd.fieldLinesWithGoalFrame.lines.size(), fd.fieldLines.lines.size() + fd.goalFrameLines.lines.size());

  ASSERT_EQ(fd.corners[FieldDimensions::xCorner].size(), 2u);
  EXPECT_EQ(fd.corners[FieldDimensions::xCorner][1], Vector2f(0.f, -750.f));
  ASSERT_EQ(fd.corners[FieldDimensions::lCorner270].size(), 10u);
  EXPECT_EQ(fd.corners[FieldDimensions::lCorner270][9], Vector2f(3900.f, 1100.f));
  EXPECT_EQ(FieldDimensions::numOfCornerClasses, 9);
}

TEST(FieldDimensionsTest, BoundaryIsTheCarpet)
{
  const FieldDimensions fd = loadDefault();
  EXPECT_EQ(fd.boundary.x.min, -5200.f);
  EXPECT_EQ(fd.boundary.x.max, 5200.f);
  EXPECT_EQ(fd.boundary.y.min, -3700.f);
  EXPECT_EQ(fd.boundary.y.max, 3700.f);
  EXPECT_TRUE(fd.boundary.isInside(Vector2f(5200.f, -3700.f)));
  EXPECT_FALSE(fd.boundary.isInside(Vector2f(5201.f, 0.f)));
  EXPECT_TRUE(FieldDimensions().boundary.isEmpty());
}

TEST(FieldDimensionsTest, InsideTests)
{
  const FieldDimensions fd = loadDefault();
  EXPECT_TRUE(fd.isInsideField(Vector2f::Zero()));
  EXPECT_TRUE(fd.isInsideField(Vector2f(4500.f, 3000.f)));
  EXPECT_TRUE(fd.isInsideField(Vector2f(-4500.f, -3000.f)));
  EXPECT_FALSE(fd.isInsideField(Vector2f(4500.1f, 0.f)));
  EXPECT_FALSE(fd.isInsideField(Vector2f(0.f, -3000.1f)));
  EXPECT_TRUE(fd.isInsideCarpet(Vector2f(5000.f, 3500.f)));
  EXPECT_FALSE(fd.isInsideCarpet(Vector2f(5300.f, 0.f)));
  EXPECT_TRUE(fd.isInsideOwnHalf(Vector2f(-100.f, 2000.f)));
  EXPECT_TRUE(fd.isInsideOwnHalf(Vector2f(0.f, 0.f)));
  EXPECT_FALSE(fd.isInsideOwnHalf(Vector2f(100.f, 0.f)));
  EXPECT_FALSE(fd.isInsideOwnHalf(Vector2f(-4600.f, 0.f)));
}

TEST(FieldDimensionsTest, ClipToFieldReturnsTheDistanceMoved)
{
  const FieldDimensions fd = loadDefault();
  Vector2f p(1000.f, 500.f);
  EXPECT_EQ(fd.clipToField(p), 0.f);
  EXPECT_EQ(p, Vector2f(1000.f, 500.f));

  p = Vector2f(4800.f, 3400.f);
  EXPECT_NEAR(fd.clipToField(p), 500.f, 1e-3f); // 300 in x, 400 in y
  EXPECT_EQ(p, Vector2f(4500.f, 3000.f));

  p = Vector2f(-6000.f, 0.f);
  EXPECT_NEAR(fd.clipToField(p), 1500.f, 1e-3f);
  EXPECT_EQ(p, Vector2f(-4500.f, 0.f));

  p = Vector2f(6000.f, -4000.f);
  EXPECT_NEAR(fd.clipToCarpet(p), std::sqrt(800.f * 800.f + 300.f * 300.f), 1e-2f);
  EXPECT_EQ(p, Vector2f(5200.f, -3700.f));
}

TEST(FieldDimensionsTest, RandomPosesAreInsideAndReproducible)
{
  const FieldDimensions fd = loadDefault();
  std::mt19937 a(42), b(42);
  for(int i = 0; i < 200; ++i)
  {
    const Pose2f onField = fd.randomPoseOnField(a);
    EXPECT_TRUE(fd.isInsideField(onField.translation));
    EXPECT_GE(onField.rotation, -pi);
    EXPECT_LE(onField.rotation, pi);
    EXPECT_EQ(onField, fd.randomPoseOnField(b));
    const Pose2f onCarpet = fd.randomPoseOnCarpet(a);
    EXPECT_TRUE(fd.isInsideCarpet(onCarpet.translation));
    EXPECT_EQ(onCarpet, fd.randomPoseOnCarpet(b));
  }
  EXPECT_TRUE(fd.isInsideField(fd.randomPoseOnField().translation));
  EXPECT_TRUE(fd.isInsideCarpet(fd.randomPoseOnCarpet().translation));
}

TEST(FieldDimensionsTest, UnknownSymbolIsAConfigErrorWithFileAndLine)
{
  const std::string text = replace(defaultText(), "xPosOwnGoal = -xPosOpponentGoal;", "xPosOwnGoal = -xPosOpponentGaol;");
  TemporaryConfig config(text);
  // The line of the broken value in the file.
  const std::size_t offset = text.find("xPosOpponentGaol");
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));

  Settings settings;
  Global::Scope scope(settings, config.directory);
  FieldDimensions fd;
  try
  {
    fd.load();
    FAIL() << "no ConfigError";
  }
  catch(const ConfigError& e)
  {
    const std::string message = e.what();
    EXPECT_NE(message.find(config.file + ":" + std::to_string(line) + ": "), std::string::npos) << message;
    EXPECT_NE(message.find("xPosOpponentGaol"), std::string::npos) << message;
  }
}

TEST(FieldDimensionsTest, SymbolsMustBeReadBeforeTheyAreUsed)
{
  // xPosOpponentFieldBorder is the first dimension read, so no other dimension is known yet.
  const std::string text = replace(defaultText(), "xPosOpponentFieldBorder = 5200;", "xPosOpponentFieldBorder = xPosOpponentGoal;");
  TemporaryConfig config(text);
  InSymbolicMapFile stream(config.file);
  FieldDimensions fd;
  EXPECT_THROW(stream >> fd, ConfigError);
}

TEST(FieldDimensionsTest, UnknownSymbolInANestedValueIsAnError)
{
  TemporaryConfig config(replace(defaultText(), "radius = centerCircleRadius;", "radius = centreCircleRadius;"));
  InSymbolicMapFile stream(config.file);
  FieldDimensions fd;
  try
  {
    stream >> fd;
    FAIL() << "no ConfigError";
  }
  catch(const ConfigError& e)
  {
    EXPECT_TRUE(std::regex_search(std::string(e.what()), std::regex("fieldDimensions\\.cfg:[0-9]+: .*centerCircle\\.radius"))) << e.what();
  }
}

TEST(FieldDimensionsTest, MissingFileIsAConfigError)
{
  Settings settings;
  Global::Scope scope(settings, "/nonexistent/mcsda/Config");
  FieldDimensions fd;
  EXPECT_THROW(fd.load(), ConfigError);
}

TEST(FieldDimensionsTest, PlainStreamsReadSymbolsAsErrors)
{
  // Symbolic values are a feature of InSymbolicMapFile only.
  InMapString stream(defaultText(), "fieldDimensions.cfg");
  FieldDimensions fd;
  EXPECT_THROW(stream >> fd, ConfigError);
}

TEST(FieldDimensionsTest, RoundTripOfTheLoadedField)
{
  const FieldDimensions fd = loadDefault();
  OutMapString out;
  out << fd;
  InMapString in(out.text(), "written.cfg");
  FieldDimensions copy;
  in >> copy;
  OutMapString again;
  again << copy;
  EXPECT_EQ(out.text(), again.text());
  EXPECT_EQ(copy.fieldLines.lines.size(), fd.fieldLines.lines.size());
  EXPECT_EQ(copy.boundary.x.max, 5200.f);
  EXPECT_EQ(copy.xPosOwnGoal, -5055.f);
}
