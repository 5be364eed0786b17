/**
 * @file CfgParserTest.cpp
 *
 * Reading and writing .cfg text: nested records, arrays (trailing commas), comments, enum names,
 * angle suffixes, quoted strings, bools, Eigen vectors and matrices, std::array and
 * std::vector<bool>; round trips through OutMapString and InMapString; atomic writing with
 * OutMapFile; symbolic values with InSymbolicMapFile.
 */

#include "Unit/Tools/FrameworkTestSupport.h"
#include "Platform/File.h"
#include "Tools/Math/Pose2f.h"
#include "Tools/Range.h"
#include "Tools/Streams/AutoStreamable.h"
#include <gtest/gtest.h>
#include <climits>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>

using FrameworkTest::contains;
using FrameworkTest::errorOf;
using FrameworkTest::readCfg;
using FrameworkTest::startsWith;
using FrameworkTest::writeCfg;
using FrameworkTest::writeFile;

STREAMABLE(TestFwCfgInfinite,
{,
  (float)(0.f) big,
  (float)(0.f) small,
  (float)(0.f) unknown,
});

STREAMABLE(TestFwCfgPoint,
{,
  (float)(0.f) x,
  (float)(0.f) y,
});

STREAMABLE(TestFwCfgInner,
{
  ENUM(TestFwCfgShape,
  {,
    circle,
    square,
    triangle,
  }),

  (TestFwCfgShape)(circle) shape,
  (std::vector<TestFwCfgPoint>) corners,
  (TestFwCfgPoint) center,
});

STREAMABLE(TestFwCfgAll,
{,
  (bool)(false) flag,
  (bool)(true) other,
  (int)(0) i,
  (unsigned)(0) u,
  (unsigned char)(0) uc,
  (short)(0) s,
  (std::int64_t)(0) big,
  (char)(0) c,
  (float)(0.f) f,
  (double)(0.) d,
  (Angle)(0_deg) a,
  (std::string) name,
  (std::string) special,
  (std::string) empty,
  (TestFwCfgInner) inner,
  (std::vector<TestFwCfgInner>) inners,
  (Vector2f)(Vector2f::Zero()) v2,
  (Vector3f)(Vector3f::Zero()) v3,
  (Vector2i)(Vector2i::Zero()) v2i,
  (Matrix2f)(Matrix2f::Identity()) m2,
  (Matrix3f)(Matrix3f::Identity()) m3,
  (std::array<int, 3>)({0, 0, 0}) arr,
  (std::array<TestFwCfgPoint, 2>) points,
  (std::vector<bool>) bits,
  (std::vector<int>) ints,
  (std::vector<std::string>) strings,
  (std::vector<Angle>) angles,
  (Pose2f) pose,
  (Rangef)(0.f, 1.f) range,
});

STREAMABLE(TestFwCfgAngles,
{,
  (Angle) a,
  (Angle) b,
  (Angle) c,
  (Angle) d,
  (Angle) e,
  (Angle) f,
  (Angle) g,
});

STREAMABLE(TestFwCfgBools,
{,
  (std::vector<bool>) bits,
  (bool) t,
  (bool) f,
});

STREAMABLE(TestFwCfgStrings,
{,
  (std::string) plain,
  (std::string) spaces,
  (std::string) quoted,
  (std::string) escapes,
  (std::string) special,
  (std::vector<std::string>) list,
});

STREAMABLE(TestFwCfgSymbols,
{,
  (float) a,
  (float) b,
  (float) c,
  (int) n,
  (int) m,
  (Angle) alpha,
  (Angle) beta,
});

namespace
{
  TestFwCfgAll makeAll()
  {
    TestFwCfgAll all;
    all.flag = true;
    all.other = false;
    all.i = INT_MIN;
    all.u = UINT_MAX;
    all.uc = 255;
    all.s = -32768;
    all.big = std::numeric_limits<std::int64_t>::max();
    all.c = -5;
    all.f = 0.1f;
    all.d = 1.0 / 3.0;
    all.a = -45_deg;
    all.name = "two words";
    all.special = "a;b=c,[d]{e}\"f\\g\nh\ti//j/*k";
    all.empty = "";
    all.inner.shape = TestFwCfgInner::triangle;
    all.inner.corners = {{}, {}};
    all.inner.corners[0].x = 1.5f;
    all.inner.corners[1].y = -2.25f;
    all.inner.center.x = 1e-7f;
    all.inners.resize(2);
    all.inners[1].shape = TestFwCfgInner::square;
    all.inners[1].corners.resize(1);
    all.v2 = Vector2f(1.f, -1.f);
    all.v3 = Vector3f(1.f, 2.f, 3.f);
    all.v2i = Vector2i(-7, 8);
    all.m2 << 1.f, 2.f, 3.f, 4.f;
    all.m3 << 1.f, 2.f, 3.f, 4.f, 5.f, 6.f, 7.f, 8.f, 9.f;
    all.arr = {1, -2, 3};
    all.points[0].x = 3.f;
    all.points[1].y = 4.f;
    all.bits = {true, false, true, true};
    all.ints = {};
    all.strings = {"a", "b c", ""};
    all.angles = {10_deg, -0.5f};
    all.pose = Pose2f(90_deg, 1000.f, -500.f);
    all.range = Rangef(-0.5f, 0.5f);
    return all;
  }

  void expectEqual(const TestFwCfgPoint& a, const TestFwCfgPoint& b)
  {
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, b.y);
  }

  void expectEqual(const TestFwCfgInner& a, const TestFwCfgInner& b)
  {
    EXPECT_EQ(a.shape, b.shape);
    ASSERT_EQ(a.corners.size(), b.corners.size());
    for(std::size_t i = 0; i < a.corners.size(); ++i)
      expectEqual(a.corners[i], b.corners[i]);
    expectEqual(a.center, b.center);
  }

  void expectEqual(const TestFwCfgAll& a, const TestFwCfgAll& b)
  {
    EXPECT_EQ(a.flag, b.flag);
    EXPECT_EQ(a.other, b.other);
    EXPECT_EQ(a.i, b.i);
    EXPECT_EQ(a.u, b.u);
    EXPECT_EQ(a.uc, b.uc);
    EXPECT_EQ(a.s, b.s);
    EXPECT_EQ(a.big, b.big);
    EXPECT_EQ(a.c, b.c);
    EXPECT_EQ(a.f, b.f);
    EXPECT_EQ(a.d, b.d);
    EXPECT_EQ(static_cast<float>(a.a), static_cast<float>(b.a));
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.special, b.special);
    EXPECT_EQ(a.empty, b.empty);
    expectEqual(a.inner, b.inner);
    ASSERT_EQ(a.inners.size(), b.inners.size());
    for(std::size_t i = 0; i < a.inners.size(); ++i)
      expectEqual(a.inners[i], b.inners[i]);
    EXPECT_EQ(a.v2, b.v2);
    EXPECT_EQ(a.v3, b.v3);
    EXPECT_EQ(a.v2i, b.v2i);
    EXPECT_EQ(a.m2, b.m2);
    EXPECT_EQ(a.m3, b.m3);
    EXPECT_EQ(a.arr, b.arr);
    expectEqual(a.points[0], b.points[0]);
    expectEqual(a.points[1], b.points[1]);
    EXPECT_EQ(a.bits, b.bits);
    EXPECT_EQ(a.ints, b.ints);
    EXPECT_EQ(a.strings, b.strings);
    ASSERT_EQ(a.angles.size(), b.angles.size());
    for(std::size_t i = 0; i < a.angles.size(); ++i)
      EXPECT_EQ(static_cast<float>(a.angles[i]), static_cast<float>(b.angles[i]));
    EXPECT_EQ(static_cast<float>(a.pose.rotation), static_cast<float>(b.pose.rotation));
    EXPECT_EQ(a.pose.translation, b.pose.translation);
    EXPECT_EQ(a.range, b.range);
  }
}

TEST(CfgParserTest, RoundTripOfEveryKindOfValue)
{
  const TestFwCfgAll original = makeAll();
  const std::string text = writeCfg(original);
  TestFwCfgAll read;
  ASSERT_NO_THROW(readCfg(text, read)) << text;
  expectEqual(original, read);
  EXPECT_EQ(writeCfg(read), text) << "re-written text must be identical";
}

TEST(CfgParserTest, RoundTripOfDefaults)
{
  TestFwCfgAll original;
  original.inner.center = TestFwCfgPoint();
  const std::string text = writeCfg(original);
  TestFwCfgAll read = makeAll();
  readCfg(text, read);
  EXPECT_EQ(writeCfg(read), text);
  EXPECT_TRUE(read.inners.empty());
  EXPECT_TRUE(read.bits.empty());
  EXPECT_TRUE(read.name.empty());
}

TEST(CfgParserTest, WrittenFormat)
{
  TestFwCfgInner inner;
  inner.shape = TestFwCfgInner::square;
  inner.corners.resize(2);
  inner.corners[1].x = 2.5f;
  inner.center.y = -1.f;
  EXPECT_EQ(writeCfg(inner),
    "shape = square;\n"
    "corners = [\n"
    "  {\n"
    "    x = 0;\n"
    "    y = 0;\n"
    "  },\n"
    "  {\n"
    "    x = 2.5;\n"
    "    y = 0;\n"
    "  },\n"
    "];\n"
    "center = {\n"
    "  x = 0;\n"
    "  y = -1;\n"
    "};\n");

  TestFwCfgAll all = makeAll();
  const std::string text = writeCfg(all);
  EXPECT_TRUE(contains(text, "flag = true;\nother = false;\n")) << text;
  EXPECT_TRUE(contains(text, "a = -45deg;\n")) << text;
  EXPECT_TRUE(contains(text, "name = two words;\n")) << text;
  EXPECT_TRUE(contains(text, "empty = \"\";\n")) << text;
  EXPECT_TRUE(contains(text, "special = \"a;b=c,[d]{e}\\\"f\\\\g\\nh\\ti//j/*k\";\n")) << text;
  EXPECT_TRUE(contains(text, "v2 = {\n  x = 1;\n  y = -1;\n};\n")) << text;
  EXPECT_TRUE(contains(text, "v2i = {\n  x = -7;\n  y = 8;\n};\n")) << text;
  EXPECT_TRUE(contains(text, "m2 = {\n  cols = [\n    {\n      x = 1;\n      y = 3;\n    },\n    {\n      x = 2;\n      y = 4;\n    },\n  ];\n};\n")) << text;
  EXPECT_TRUE(contains(text, "arr = [1, -2, 3];\n")) << text;
  EXPECT_TRUE(contains(text, "bits = [true, false, true, true];\n")) << text;
  EXPECT_TRUE(contains(text, "ints = [];\n")) << text;
  EXPECT_TRUE(contains(text, "strings = [a, b c, \"\"];\n")) << text;
  EXPECT_TRUE(contains(text, "pose = {\n  rotation = 90deg;\n  translation = {\n    x = 1000;\n    y = -500;\n  };\n};\n")) << text;
  EXPECT_TRUE(contains(text, "range = {\n  min = -0.5;\n  max = 0.5;\n};\n")) << text;
}

TEST(CfgParserTest, LongArraysAreWrittenOnSeveralLinesAndReadBack)
{
  STREAMABLE(Local,
  {,
    (std::vector<float>) values,
  });
  Local l;
  for(int i = 0; i < 60; ++i)
    l.values.push_back(static_cast<float>(i) + 0.125f);
  const std::string text = writeCfg(l);
  EXPECT_TRUE(startsWith(text, "values = [\n  0.125,\n  1.125,\n")) << text;
  Local r;
  readCfg(text, r);
  EXPECT_EQ(r.values, l.values);
  EXPECT_EQ(writeCfg(r), text);
}

TEST(CfgParserTest, NestedRecordsArraysCommentsAndTrailingCommas)
{
  const std::string text =
    "// a line comment at the start\n"
    "shape = /* inline */ triangle; // after a value\n"
    "/* a comment\n"
    "   over several lines */\n"
    "corners = [\n"
    "  {x = 1; y = 2;}, // first\n"
    "  {x = -3.5; y = 4e2;}, /* second, with trailing comma */\n"
    "];\n"
    "center = {\n"
    "  x = 0.5; /* = 7 */\n"
    "  y = -0.25;\n"
    "};\n"
    "// no newline at the end";
  TestFwCfgInner inner;
  readCfg(text, inner);
  EXPECT_EQ(inner.shape, TestFwCfgInner::triangle);
  ASSERT_EQ(inner.corners.size(), 2u);
  EXPECT_EQ(inner.corners[0].x, 1.f);
  EXPECT_EQ(inner.corners[0].y, 2.f);
  EXPECT_EQ(inner.corners[1].x, -3.5f);
  EXPECT_EQ(inner.corners[1].y, 400.f);
  EXPECT_EQ(inner.center.x, 0.5f);
  EXPECT_EQ(inner.center.y, -0.25f);
}

TEST(CfgParserTest, WhitespaceVariants)
{
  TestFwCfgInner inner;
  readCfg("shape\t=\tsquare\t;\r\ncorners=[{x=1;y=2;}];center={x=3;y=4;};\r\n", inner);
  EXPECT_EQ(inner.shape, TestFwCfgInner::square);
  ASSERT_EQ(inner.corners.size(), 1u);
  EXPECT_EQ(inner.corners[0].y, 2.f);
  EXPECT_EQ(inner.center.x, 3.f);
  readCfg("shape = circle; corners = [ ]; center = { x = 0 ; y = 0 ; } ;", inner);
  EXPECT_TRUE(inner.corners.empty());
}

TEST(CfgParserTest, AttributeOrderInTheFileDoesNotMatter)
{
  TestFwCfgPoint p;
  readCfg("y = 2; x = 1;", p);
  EXPECT_EQ(p.x, 1.f);
  EXPECT_EQ(p.y, 2.f);
}

TEST(CfgParserTest, AngleSuffixes)
{
  TestFwCfgAngles angles;
  readCfg("a = 30deg; b = 0.5rad; c = 0.5pi; d = 1.5; e = -45deg; f = 90\xc2\xb0; g = 180 deg;", angles);
  EXPECT_FLOAT_EQ(angles.a, pi / 6.f);
  EXPECT_FLOAT_EQ(angles.b, 0.5f);
  EXPECT_FLOAT_EQ(angles.c, pi / 2.f);
  EXPECT_FLOAT_EQ(angles.d, 1.5f) << "no suffix means radians";
  EXPECT_FLOAT_EQ(angles.e, -pi / 4.f);
  EXPECT_FLOAT_EQ(angles.f, pi / 2.f);
  EXPECT_FLOAT_EQ(angles.g, pi);
  readCfg("a = 0; b = -1pi; c = 2pi; d = 0deg; e = 360deg; f = 1e-3rad; g = .5;", angles);
  EXPECT_FLOAT_EQ(angles.a, 0.f);
  EXPECT_FLOAT_EQ(angles.b, -pi);
  EXPECT_FLOAT_EQ(angles.c, 2.f * pi) << "angles are not normalised when read";
  EXPECT_FLOAT_EQ(angles.e, 2.f * pi);
  EXPECT_FLOAT_EQ(angles.f, 0.001f);
  EXPECT_FLOAT_EQ(angles.g, 0.5f);
}

TEST(CfgParserTest, AnglesAreWrittenInDegrees)
{
  TestFwCfgAngles angles;
  angles.a = 30_deg;
  angles.b = 0.5f;
  angles.c = pi;
  angles.d = -pi / 2.f;
  angles.e = 0.f;
  angles.f = 1_deg;
  angles.g = 1e-6f;
  const std::string text = writeCfg(angles);
  EXPECT_TRUE(contains(text, "a = 30deg;\n")) << text;
  EXPECT_TRUE(contains(text, "c = 180deg;\n")) << text;
  EXPECT_TRUE(contains(text, "d = -90deg;\n")) << text;
  EXPECT_TRUE(contains(text, "e = 0deg;\n")) << text;
  TestFwCfgAngles read;
  readCfg(text, read);
  EXPECT_EQ(static_cast<float>(read.a), static_cast<float>(angles.a));
  EXPECT_EQ(static_cast<float>(read.b), static_cast<float>(angles.b));
  EXPECT_EQ(static_cast<float>(read.c), static_cast<float>(angles.c));
  EXPECT_EQ(static_cast<float>(read.d), static_cast<float>(angles.d));
  EXPECT_EQ(static_cast<float>(read.f), static_cast<float>(angles.f));
  EXPECT_EQ(static_cast<float>(read.g), static_cast<float>(angles.g));
  EXPECT_EQ(writeCfg(read), text);
}

TEST(CfgParserTest, Bools)
{
  TestFwCfgBools b;
  readCfg("bits = [true, false, 1, 0,]; t = 1; f = 0;", b);
  EXPECT_EQ(b.bits, (std::vector<bool>{true, false, true, false}));
  EXPECT_TRUE(b.t);
  EXPECT_FALSE(b.f);
  readCfg("bits = []; t = true; f = false;", b);
  EXPECT_TRUE(b.bits.empty());
  EXPECT_TRUE(b.t);
  EXPECT_FALSE(b.f);
  EXPECT_EQ(writeCfg(b), "bits = [];\nt = true;\nf = false;\n");
}

TEST(CfgParserTest, Strings)
{
  TestFwCfgStrings s;
  readCfg("plain = GameControlCard;\n"
          "spaces = two inner  spaces   ;\n"
          "quoted = \"  padded, with; specials = [ ] { } \";\n"
          "escapes = \"quote \\\" backslash \\\\ newline \\n tab \\t other \\q\";\n"
          "special = \"// not a comment /* either */\";\n"
          "list = [\"a,b\", plain, \"\", \"]\"];\n",
    s);
  EXPECT_EQ(s.plain, "GameControlCard");
  EXPECT_EQ(s.spaces, "two inner  spaces") << "unquoted literals keep inner spaces and lose trailing ones";
  EXPECT_EQ(s.quoted, "  padded, with; specials = [ ] { } ");
  EXPECT_EQ(s.escapes, "quote \" backslash \\ newline \n tab \t other q");
  EXPECT_EQ(s.special, "// not a comment /* either */");
  EXPECT_EQ(s.list, (std::vector<std::string>{"a,b", "plain", "", "]"}));

  const std::string text = writeCfg(s);
  TestFwCfgStrings read;
  readCfg(text, read);
  EXPECT_EQ(read.plain, s.plain);
  EXPECT_EQ(read.spaces, s.spaces);
  EXPECT_EQ(read.quoted, s.quoted);
  EXPECT_EQ(read.escapes, s.escapes);
  EXPECT_EQ(read.special, s.special);
  EXPECT_EQ(read.list, s.list);
  EXPECT_EQ(writeCfg(read), text);
  EXPECT_TRUE(contains(text, "plain = GameControlCard;\n")) << text;
  EXPECT_TRUE(contains(text, "quoted = \"  padded, with; specials = [ ] { } \";\n")) << text;
}

TEST(CfgParserTest, QuotedValuesAreReadAsNumbersToo)
{
  TestFwCfgPoint p;
  readCfg("x = \"1.5\"; y = \"-2\";", p);
  EXPECT_EQ(p.x, 1.5f);
  EXPECT_EQ(p.y, -2.f);
}

TEST(CfgParserTest, EigenVectorsAndMatrices)
{
  STREAMABLE(Local,
  {,
    (Vector2f) v2,
    (Vector3f) v3,
    (Vector4f) v4,
    (Vector2i) v2i,
    (Matrix2f) m2,
  });
  Local l;
  readCfg("v2 = {x = 1; y = 2;}; v3 = {x = 1; y = 2; z = 3;}; v4 = {x = 1; y = 2; z = 3; w = 4;}; v2i = {x = -1; y = 1;};\n"
          "m2 = {cols = [{x = 1; y = 2;}, {x = 3; y = 4;}];};",
    l);
  EXPECT_EQ(l.v2, Vector2f(1.f, 2.f));
  EXPECT_EQ(l.v3, Vector3f(1.f, 2.f, 3.f));
  EXPECT_EQ(l.v4, Vector4f(1.f, 2.f, 3.f, 4.f));
  EXPECT_EQ(l.v2i, Vector2i(-1, 1));
  EXPECT_EQ(l.m2(0, 0), 1.f);
  EXPECT_EQ(l.m2(1, 0), 2.f) << "the first column is cols[0]";
  EXPECT_EQ(l.m2(0, 1), 3.f);
  EXPECT_EQ(l.m2(1, 1), 4.f);
  EXPECT_THROW(readCfg("v2 = {x = 1; y = 2;}; v3 = {x = 1; y = 2;}; v4 = {x = 1; y = 2; z = 3; w = 4;}; v2i = {x = 1; y = 1;};"
                       "m2 = {cols = [{x = 1; y = 2;}, {x = 3; y = 4;}];};",
                 l),
    ConfigError)
    << "Vector3f needs z";
  EXPECT_THROW(readCfg("v2 = {x = 1; y = 2;}; v3 = {x = 1; y = 2; z = 3;}; v4 = {x = 1; y = 2; z = 3; w = 4;}; v2i = {x = 1.5; y = 1;};"
                       "m2 = {cols = [{x = 1; y = 2;}, {x = 3; y = 4;}];};",
                 l),
    ConfigError)
    << "Vector2i needs integers";
}

TEST(CfgParserTest, StdArray)
{
  STREAMABLE(Local,
  {,
    (std::array<float, 2>) pair,
    (std::array<std::string, 1>) one,
  });
  Local l;
  readCfg("pair = [1, 2,]; one = [\"x y\"];", l);
  EXPECT_EQ(l.pair, (std::array<float, 2>{1.f, 2.f}));
  EXPECT_EQ(l.one[0], "x y");
  EXPECT_EQ(writeCfg(l), "pair = [1, 2];\none = [x y];\n");
}

TEST(CfgParserTest, NumbersAtTheLimits)
{
  STREAMABLE(Local,
  {,
    (int) i,
    (unsigned) u,
    (unsigned char) uc,
    (signed char) sc,
    (std::uint64_t) u64,
    (double) d,
  });
  Local l;
  // Numbers are finite in single precision, doubles too.
  readCfg("i = -2147483648; u = 4294967295; uc = 255; sc = -128; u64 = 18446744073709551615; d = -1.5e38;", l);
  EXPECT_EQ(l.i, INT_MIN);
  EXPECT_EQ(l.u, UINT_MAX);
  EXPECT_EQ(l.uc, 255);
  EXPECT_EQ(l.sc, -128);
  EXPECT_EQ(l.u64, std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(l.d, -1.5e38);
  EXPECT_TRUE(contains(errorOf<ConfigError>([&] { readCfg("i = 0; u = 0; uc = 0; sc = 0; u64 = 0; d = -1.5e300;", l); }), "'-1.5e300' is not a finite number"));
  Local r;
  readCfg(writeCfg(l), r);
  EXPECT_EQ(r.u64, l.u64);
  EXPECT_EQ(r.d, l.d);
}

TEST(CfgParserTest, QuotedAttributeNames)
{
  TestFwCfgPoint p;
  readCfg("\"x\" = 1; y = 2;", p);
  EXPECT_EQ(p.x, 1.f);
}

TEST(CfgParserTest, OutMapFileWritesAtomically)
{
  TemporaryFolder dir;
  const std::string fileName = dir / "point.cfg";
  TestFwCfgPoint p;
  p.x = 1.25f;
  p.y = -3.f;
  {
    OutMapFile stream(fileName);
    stream << p;
    EXPECT_FALSE(std::filesystem::exists(fileName)) << "nothing is written before commit or destruction";
    stream.commit();
    EXPECT_TRUE(std::filesystem::exists(fileName));
  }
  std::string text;
  ASSERT_TRUE(File::readText(fileName, text));
  EXPECT_EQ(text, "x = 1.25;\ny = -3;\n");
  int files = 0;
  for(const auto& entry : std::filesystem::directory_iterator(dir.root()))
  {
    ++files;
    EXPECT_EQ(entry.path().filename(), "point.cfg") << "no temporary file may be left";
  }
  EXPECT_EQ(files, 1);

  // Replacing an existing file; the destructor writes.
  p.x = 7.f;
  {
    OutMapFile stream(fileName);
    stream << p;
  }
  ASSERT_TRUE(File::readText(fileName, text));
  EXPECT_EQ(text, "x = 7;\ny = -3;\n");
  files = 0;
  for([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.root()))
    ++files;
  EXPECT_EQ(files, 1);

  InMapFile in(fileName);
  ASSERT_TRUE(in.exists());
  TestFwCfgPoint r;
  in >> r;
  EXPECT_EQ(r.x, 7.f);
  EXPECT_EQ(r.y, -3.f);
}

TEST(CfgParserTest, OutMapFileToAnUnwritablePathThrowsNamingThePath)
{
  TemporaryFolder dir;
  const std::string fileName = dir / "missingFolder/point.cfg";
  TestFwCfgPoint p;
  OutMapFile stream(fileName);
  stream << p;
  const std::string message = errorOf<std::runtime_error>([&] { stream.commit(); });
  EXPECT_TRUE(contains(message, fileName)) << message;
  EXPECT_FALSE(contains(message, "<nothing thrown>")) << message;
  EXPECT_FALSE(std::filesystem::exists(fileName));
  // The folder's contents stay unchanged.
  EXPECT_TRUE(std::filesystem::is_empty(dir.root()));
}

TEST(CfgParserTest, WriteAtomicallyKeepsTheOldFileIfTheTargetCannotBeReplaced)
{
  TemporaryFolder dir;
  // A folder at the target's path: the rename fails, the temporary file must be removed.
  std::filesystem::create_directories(dir / "target.cfg/sub");
  const std::string message = errorOf<std::runtime_error>([&] { File::writeAtomically(dir / "target.cfg", "x = 1;\n"); });
  EXPECT_TRUE(contains(message, dir / "target.cfg")) << message;
  int files = 0;
  for([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.root()))
    ++files;
  EXPECT_EQ(files, 1) << "no temporary file may be left";
  EXPECT_TRUE(std::filesystem::is_directory(dir / "target.cfg/sub"));
}

TEST(CfgParserTest, InMapFileOfAMissingFile)
{
  TemporaryFolder dir;
  InMapFile in(dir / "none.cfg");
  EXPECT_FALSE(in.exists());
  TestFwCfgPoint p;
  const std::string message = errorOf<ConfigError>([&] { in >> p; });
  EXPECT_TRUE(contains(message, "none.cfg:1: missing attribute 'x'")) << message;
}

TEST(CfgParserTest, InMapFileReportsItsFileName)
{
  TemporaryFolder dir;
  writeFile(dir / "point.cfg", "x = 1;\ny = oops;\n");
  InMapFile in(dir / "point.cfg");
  ASSERT_TRUE(in.exists());
  TestFwCfgPoint p;
  const std::string message = errorOf<ConfigError>([&] { in >> p; });
  EXPECT_TRUE(startsWith(message, (dir / "point.cfg") + ":2: attribute 'y': 'oops' is not a number")) << message;
}

TEST(CfgParserTest, SymbolicValues)
{
  TemporaryFolder dir;
  writeFile(dir / "fieldDimensions.cfg", "a = 4500;\nb = -a;\nc = a;\nn = 3;\nm = -n;\nalpha = 90deg;\nbeta = -alpha;\n");
  InSymbolicMapFile in(dir / "fieldDimensions.cfg");
  ASSERT_TRUE(in.exists());
  TestFwCfgSymbols s;
  in >> s;
  EXPECT_EQ(s.a, 4500.f);
  EXPECT_EQ(s.b, -4500.f);
  EXPECT_EQ(s.c, 4500.f);
  EXPECT_EQ(s.n, 3);
  EXPECT_EQ(s.m, -3);
  EXPECT_FLOAT_EQ(s.alpha, pi / 2.f);
  EXPECT_FLOAT_EQ(s.beta, -pi / 2.f);
}

TEST(CfgParserTest, UnknownSymbolIsAnError)
{
  TemporaryFolder dir;
  const std::string fileName = dir / "fieldDimensions.cfg";
  writeFile(fileName, "a = 4500;\nb = -a;\nc = -xPosUnknown;\nn = 3;\nm = n;\nalpha = 0;\nbeta = 0;\n");
  InSymbolicMapFile in(fileName);
  TestFwCfgSymbols s;
  const std::string message = errorOf<ConfigError>([&] { in >> s; });
  EXPECT_TRUE(startsWith(message, fileName + ":3: attribute 'c': '-xPosUnknown' is not a number")) << message;
}

TEST(CfgParserTest, SymbolsAreNotResolvedByPlainStreams)
{
  TestFwCfgPoint p;
  const std::string message = errorOf<ConfigError>([&] { readCfg("x = 1;\ny = -x;\n", p); });
  EXPECT_TRUE(startsWith(message, "test.cfg:2: attribute 'y': '-x' is not a number")) << message;
}

TEST(CfgParserTest, InfiniteAndNanFloatsAreNotRead)
{
  // Written values of a finite parameter are finite; on reading, nan and inf are errors.
  TestFwCfgInfinite value;
  EXPECT_EQ(errorOf<ConfigError>([&] { readCfg("big = inf;\nsmall = -inf;\nunknown = nan;", value, "inf.cfg"); }),
    "inf.cfg:1: attribute 'big': 'inf' is not a finite number\n"
    "inf.cfg:2: attribute 'small': '-inf' is not a finite number\n"
    "inf.cfg:3: attribute 'unknown': 'nan' is not a finite number");
}
