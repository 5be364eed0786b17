/**
 * @file MalformedCfgTest.cpp
 *
 * Malformed and mistyped .cfg text: every case must throw a ConfigError whose text starts with
 * "file:line: " (the line where the problem is) and says what is wrong. Syntax errors stop at the
 * first one; all errors of the reading stage (types, names, missing and unknown attributes) are
 * reported together.
 */

#include "Unit/Tools/FrameworkTestSupport.h"
#include "Tools/Streams/AutoStreamable.h"
#include <gtest/gtest.h>
#include <sstream>

using FrameworkTest::contains;
using FrameworkTest::errorOf;
using FrameworkTest::readCfg;
using FrameworkTest::startsWith;

STREAMABLE(TestFwMcPoint,
{,
  (float)(0.f) x,
  (float)(0.f) y,
});

STREAMABLE(TestFwMcHolder,
{
  ENUM(TestFwMcMode,
  {,
    alpha,
    beta,
    gamma,
  }),

  (int)(0) i,
  (unsigned)(0) u,
  (unsigned char)(0) uc,
  (float)(0.f) f,
  (bool)(false) b,
  (Angle)(0.f) a,
  (TestFwMcMode)(alpha) mode,
  (std::string) s,
  (TestFwMcPoint) p,
  (std::vector<int>) list,
  (std::array<int, 3>)({0, 0, 0}) arr,
  (std::vector<TestFwMcPoint>) points,
});

STREAMABLE(TestFwMcNested,
{,
  (TestFwMcPoint) p,
  (std::vector<TestFwMcNested>) children,
});

namespace
{
  /** A valid holder in which one line can be replaced. */
  std::string holder(const std::string& replacedKey = "", const std::string& replacement = "")
  {
    const char* const lines[] = {"i = 1;", "u = 2;", "uc = 3;", "f = 4;", "b = true;", "a = 5deg;", "mode = beta;", "s = text;",
      "p = {x = 1; y = 2;};", "list = [1, 2];", "arr = [1, 2, 3];", "points = [{x = 1; y = 2;}];"};
    std::string text;
    for(const char* line : lines)
    {
      const std::string l(line);
      if(!replacedKey.empty() && l.compare(0, replacedKey.size() + 3, replacedKey + " = ") == 0)
        text += replacement + "\n";
      else
        text += l + "\n";
    }
    return text;
  }

  /** The error message of reading text as T from "m.cfg". */
  template<typename T = TestFwMcHolder> std::string errorReading(const std::string& text)
  {
    T value;
    return errorOf<ConfigError>([&] { readCfg(text, value, "m.cfg"); });
  }

  /** The error message of the holder with the line of key replaced. */
  std::string errorWith(const std::string& key, const std::string& replacement)
  {
    return errorReading(holder(key, replacement));
  }
}

TEST(MalformedCfgTest, TheValidHolderIsValid)
{
  TestFwMcHolder h;
  ASSERT_NO_THROW(readCfg(holder(), h, "m.cfg"));
  EXPECT_EQ(h.mode, TestFwMcHolder::beta);
  EXPECT_EQ(h.arr[2], 3);
}

// Syntax errors.

TEST(MalformedCfgTest, MissingSemicolon)
{
  EXPECT_EQ(errorReading<TestFwMcPoint>("x = 1\ny = 2;\n"), "m.cfg:1: expected ';' after the value of 'x', found 'y'");
  EXPECT_EQ(errorReading<TestFwMcPoint>("x = 1; y = 2"), "m.cfg:1: expected ';' after the value of 'y', found end of file");
  EXPECT_EQ(errorWith("p", "p = {x = 1; y = 2;}"), "m.cfg:9: expected ';' after the value of 'p', found 'l'");
  EXPECT_EQ(errorWith("p", "p = {x = 1; y = 2};"), "m.cfg:9: expected ';' after the value of 'y', found '}'");
  EXPECT_EQ(errorReading<TestFwMcPoint>("x = 1 // comment\n\n/* comment */ y = 2;\n"), "m.cfg:1: expected ';' after the value of 'x', found 'y'");
}

TEST(MalformedCfgTest, MissingEquals)
{
  EXPECT_EQ(errorReading<TestFwMcPoint>("x = 1;\ny 2;\n"), "m.cfg:2: expected '=' after attribute name 'y 2', found ';'");
  EXPECT_EQ(errorReading<TestFwMcPoint>("x = 1;\ny;\n"), "m.cfg:2: expected '=' after attribute name 'y', found ';'");
  EXPECT_EQ(errorWith("p", "p {x = 1; y = 2;};"), "m.cfg:9: expected '=' after attribute name 'p', found '{'");
}

TEST(MalformedCfgTest, MissingValueOrName)
{
  EXPECT_EQ(errorReading<TestFwMcPoint>("x = 1;\ny = ;\n"), "m.cfg:2: expected a value, found ';'");
  EXPECT_EQ(errorReading<TestFwMcPoint>("x = 1;\n= 2;\n"), "m.cfg:2: expected an attribute name, found '='");
  EXPECT_EQ(errorReading<TestFwMcPoint>("x = 1;\ny = 2;\n}\n"), "m.cfg:3: expected an attribute name, found '}'");
  EXPECT_EQ(errorReading<TestFwMcPoint>("x = 1;;\ny = 2;\n"), "m.cfg:1: expected an attribute name, found ';'");
}

TEST(MalformedCfgTest, UnclosedRecord)
{
  EXPECT_EQ(errorReading("i = 1;\np = {\n  x = 1;\n  y = 2;\n"), "m.cfg:2: record is not closed (missing })");
  EXPECT_EQ(errorReading("i = 1;\np = {x = 1;\n  y = 2;\n"), "m.cfg:2: record is not closed (missing })");
}

TEST(MalformedCfgTest, UnclosedArray)
{
  EXPECT_EQ(errorReading("i = 1;\nlist = [\n  1,\n  2,\n"), "m.cfg:2: array is not closed (missing ])");
  EXPECT_EQ(errorReading("i = 1;\nlist = [\n  1,\n  2\n"), "m.cfg:2: array is not closed (missing ])");
  EXPECT_EQ(errorReading("i = 1;\nlist = [1, 2;\nu = 2;\n"), "m.cfg:2: expected ',' or ']' in array, found ';'");
}

TEST(MalformedCfgTest, UnclosedString)
{
  EXPECT_EQ(errorWith("s", "s = \"abc;"), "m.cfg:8: string is not closed (missing \")");
  EXPECT_EQ(errorReading<TestFwMcPoint>("x = 1;\ny = \"2"), "m.cfg:2: string is not closed (missing \")");
}

TEST(MalformedCfgTest, UnclosedComment)
{
  EXPECT_EQ(errorReading<TestFwMcPoint>("x = 1;\n/* comment\ny = 2;\n"), "m.cfg:2: comment is not closed (missing */)");
  EXPECT_EQ(errorReading<TestFwMcPoint>("x = 1; y = /* 2;\n\n"), "m.cfg:1: comment is not closed (missing */)");
}

TEST(MalformedCfgTest, DuplicateKey)
{
  EXPECT_EQ(errorReading<TestFwMcPoint>("x = 1;\ny = 2;\nx = 3;\n"), "m.cfg:3: duplicate attribute 'x' (first defined in line 1)");
  EXPECT_EQ(errorWith("p", "p = {x = 1;\n x = 2; y = 3;};"), "m.cfg:10: duplicate attribute 'x' (first defined in line 9)");
  // The same name in different records is no duplicate.
  TestFwMcNested nested;
  EXPECT_NO_THROW(readCfg("p = {x = 1; y = 2;}; children = [{p = {x = 1; y = 2;}; children = [];}];", nested));
}

TEST(MalformedCfgTest, ArraysOfArrays)
{
  EXPECT_EQ(errorWith("list", "list = [[1, 2], [3]];"), "m.cfg:10: arrays of arrays are not allowed");
  EXPECT_EQ(errorWith("list", "list = [1,\n [2]];"), "m.cfg:11: arrays of arrays are not allowed");
}

TEST(MalformedCfgTest, ControlCharacter)
{
  EXPECT_EQ(errorReading<TestFwMcPoint>("x = 1\x01;\ny = 2;\n"), "m.cfg:1: control character in a value");
}

TEST(MalformedCfgTest, NestingDeeperThanTheLimit)
{
  // A value may be enclosed by at most 64 records and arrays (besides the file itself).
  auto records = [](int levels) {
    std::string text = "1";
    for(int i = 0; i < levels; ++i)
      text = "{\na = " + text + ";\n}";
    return "a = " + text + ";\n";
  };
  EXPECT_NO_THROW(SimpleMap(records(64), "m.cfg"));
  EXPECT_EQ(errorOf<ConfigError>([&] { SimpleMap(records(65), "m.cfg"); }), "m.cfg:66: records and arrays are nested more than 64 levels deep");
  EXPECT_NO_THROW(SimpleMap(records(3), "m.cfg", 3));
  EXPECT_EQ(errorOf<ConfigError>([&] { SimpleMap(records(4), "m.cfg", 3); }), "m.cfg:5: records and arrays are nested more than 3 levels deep");

  // Records in arrays: each level of "children" adds an array and a record.
  auto nested = [](int levels) {
    std::string text = "p = {x = 0; y = 0;};\nchildren = [];\n";
    for(int i = 0; i < levels; ++i)
      text = "p = {x = 0; y = 0;};\nchildren = [{\n" + text + "}];\n";
    return text;
  };
  TestFwMcNested value;
  EXPECT_NO_THROW(readCfg(nested(31), value));
  EXPECT_EQ(errorReading<TestFwMcNested>(nested(32)), "m.cfg:65: records and arrays are nested more than 64 levels deep");

  std::string text = "p = {x = 0; y = 0;};\n";
  for(int i = 0; i < 100; ++i)
    text += "children = [{p = {x = 0; y = 0;};\n";
  EXPECT_EQ(errorReading<TestFwMcNested>(text), "m.cfg:33: records and arrays are nested more than 64 levels deep");

  // Far deeper nesting must neither crash nor exhaust the stack.
  std::string deep;
  for(int i = 0; i < 200000; ++i)
    deep += "p = {";
  EXPECT_EQ(errorReading<TestFwMcNested>(deep), "m.cfg:1: records and arrays are nested more than 64 levels deep");
  std::string deepArrays = "children = ";
  for(int i = 0; i < 200000; ++i)
    deepArrays += "[{children = ";
  EXPECT_EQ(errorReading<TestFwMcNested>(deepArrays), "m.cfg:1: records and arrays are nested more than 64 levels deep");
}

// Errors of the reading stage.

TEST(MalformedCfgTest, UnknownAttribute)
{
  EXPECT_EQ(errorReading(holder() + "z = 3;\n"), "m.cfg:13: unknown attribute 'z'");
  EXPECT_EQ(errorWith("p", "p = {x = 1; y = 2;\n  w = 3;};"), "m.cfg:10: unknown attribute 'p.w'");
  EXPECT_EQ(errorWith("points", "points = [{x = 1; y = 2;}, {x = 1; y = 2; v = 0;}];"), "m.cfg:12: unknown attribute 'points[1].v'");
}

TEST(MalformedCfgTest, MissingAttribute)
{
  EXPECT_EQ(errorReading<TestFwMcPoint>("x = 1;\n"), "m.cfg:1: missing attribute 'y'");
  EXPECT_EQ(errorWith("p", "p = {\n  x = 1;\n};"), "m.cfg:9: missing attribute 'p.y'");
  EXPECT_EQ(errorWith("points", "points = [\n  {x = 1; y = 2;},\n  {y = 2;},\n];"), "m.cfg:14: missing attribute 'points[1].x'");
}

TEST(MalformedCfgTest, NotANumber)
{
  EXPECT_EQ(errorWith("f", "f = abc;"), "m.cfg:4: attribute 'f': 'abc' is not a number");
  EXPECT_EQ(errorWith("f", "f = 1.5f;"), "m.cfg:4: attribute 'f': '1.5f' is not a number");
  EXPECT_EQ(errorWith("f", "f = 10mm;"), "m.cfg:4: attribute 'f': '10mm' is not a number");
  EXPECT_EQ(errorWith("f", "f = 1e999;"), "m.cfg:4: attribute 'f': '1e999' is not a finite number");
  EXPECT_EQ(errorWith("p", "p = {x = 1; y = two;};"), "m.cfg:9: attribute 'p.y': 'two' is not a number");
  EXPECT_EQ(errorWith("points", "points = [{x = 1; y = 2;}, {x = a; y = 2;}];"), "m.cfg:12: attribute 'points[1].x': 'a' is not a number");
}

TEST(MalformedCfgTest, NotAnInteger)
{
  EXPECT_EQ(errorWith("i", "i = 1.5;"), "m.cfg:1: attribute 'i': '1.5' is not an integer");
  EXPECT_EQ(errorWith("i", "i = one;"), "m.cfg:1: attribute 'i': 'one' is not an integer");
  EXPECT_EQ(errorWith("i", "i = 3000000000;"), "m.cfg:1: attribute 'i': '3000000000' is out of range [-2147483648, 2147483647]");
  EXPECT_EQ(errorWith("list", "list = [1, 2.5];"), "m.cfg:10: attribute 'list[1]': '2.5' is not an integer");
  EXPECT_EQ(errorWith("list", "list = [1 2];"), "m.cfg:10: attribute 'list[0]': '1 2' is not an integer");
}

TEST(MalformedCfgTest, UnsignedOutOfRange)
{
  EXPECT_EQ(errorWith("uc", "uc = 300;"), "m.cfg:3: attribute 'uc': '300' is out of range [0, 255]");
  EXPECT_EQ(errorWith("uc", "uc = 256;"), "m.cfg:3: attribute 'uc': '256' is out of range [0, 255]");
  EXPECT_EQ(errorWith("u", "u = -1;"), "m.cfg:2: attribute 'u': '-1' is not an unsigned integer");
  EXPECT_EQ(errorWith("u", "u = 4294967296;"), "m.cfg:2: attribute 'u': '4294967296' is out of range [0, 4294967295]");
  EXPECT_EQ(errorWith("u", "u = 1.0;"), "m.cfg:2: attribute 'u': '1.0' is not an unsigned integer");
}

TEST(MalformedCfgTest, NotABool)
{
  EXPECT_EQ(errorWith("b", "b = yes;"), "m.cfg:5: attribute 'b': 'yes' is not a bool (expected true or false)");
  EXPECT_EQ(errorWith("b", "b = 2;"), "m.cfg:5: attribute 'b': '2' is not a bool (expected true or false)");
  EXPECT_EQ(errorWith("b", "b = TRUE;"), "m.cfg:5: attribute 'b': 'TRUE' is not a bool (expected true or false)");
}

TEST(MalformedCfgTest, UnknownEnumName)
{
  EXPECT_EQ(errorWith("mode", "mode = delta;"),
    "m.cfg:7: attribute 'mode': 'delta' is not a value of TestFwMcHolder::TestFwMcMode (expected one of: alpha, beta, gamma)");
  EXPECT_EQ(errorWith("mode", "mode = -1;"),
    "m.cfg:7: attribute 'mode': '-1' is not a value of TestFwMcHolder::TestFwMcMode (expected one of: alpha, beta, gamma)");
  EXPECT_EQ(errorWith("mode", "mode = 256;"),
    "m.cfg:7: attribute 'mode': '256' is not a value of TestFwMcHolder::TestFwMcMode (expected one of: alpha, beta, gamma)");
  EXPECT_EQ(errorWith("mode", "mode = 1.5;"),
    "m.cfg:7: attribute 'mode': '1.5' is not a value of TestFwMcHolder::TestFwMcMode (expected one of: alpha, beta, gamma)");
  EXPECT_EQ(errorWith("mode", "mode = Beta;"),
    "m.cfg:7: attribute 'mode': 'Beta' is not a value of TestFwMcHolder::TestFwMcMode (expected one of: alpha, beta, gamma)")
    << "names are case-sensitive";
  EXPECT_EQ(errorWith("mode", "mode = numOfTestFwMcModes;"),
    "m.cfg:7: attribute 'mode': 'numOfTestFwMcModes' is not a value of TestFwMcHolder::TestFwMcMode (expected one of: alpha, beta, gamma)");
}

TEST(MalformedCfgTest, OnlyTheValueWithoutNameIsReadAsANumber)
{
  // numOfXs has no name: it is written as a number, so it is read back as one; no other number is accepted.
  TestFwMcHolder h;
  h.mode = TestFwMcHolder::numOfTestFwMcModes;
  const std::string text = FrameworkTest::writeCfg(h);
  EXPECT_TRUE(contains(text, "mode = 3;")) << text;
  TestFwMcHolder r;
  readCfg(text, r);
  EXPECT_EQ(r.mode, TestFwMcHolder::numOfTestFwMcModes);
  EXPECT_EQ(errorWith("mode", "mode = 1;"),
    "m.cfg:7: attribute 'mode': '1' is not a value of TestFwMcHolder::TestFwMcMode (expected one of: alpha, beta, gamma)");
  EXPECT_EQ(errorWith("mode", "mode = 4;"),
    "m.cfg:7: attribute 'mode': '4' is not a value of TestFwMcHolder::TestFwMcMode (expected one of: alpha, beta, gamma)");
}

TEST(MalformedCfgTest, RecordOrArrayWhereAValueIsExpected)
{
  EXPECT_EQ(errorWith("f", "f = {x = 1;};"), "m.cfg:4: attribute 'f': expected a number, found a record");
  EXPECT_EQ(errorWith("i", "i = [1];"), "m.cfg:1: attribute 'i': expected an integer, found an array");
  EXPECT_EQ(errorWith("s", "s = {};"), "m.cfg:8: attribute 's': expected a string, found a record");
  EXPECT_EQ(errorWith("mode", "mode = [alpha];"), "m.cfg:7: attribute 'mode': expected an enum value, found an array");
  EXPECT_EQ(errorWith("b", "b = {};"), "m.cfg:5: attribute 'b': expected true or false, found a record");
  EXPECT_EQ(errorWith("a", "a = [];"), "m.cfg:6: attribute 'a': expected an angle, found an array");
}

TEST(MalformedCfgTest, ValueWhereARecordOrArrayIsExpected)
{
  EXPECT_EQ(errorWith("list", "list = 5;"), "m.cfg:10: attribute 'list': expected an array [...], found a value");
  EXPECT_EQ(errorWith("list", "list = {a = 5;};"), "m.cfg:10: attribute 'list': expected an array [...], found a record");
  EXPECT_EQ(errorWith("p", "p = 5;"), "m.cfg:9: attribute 'p': expected a record {...}, found a value");
  EXPECT_EQ(errorWith("p", "p = [1, 2];"), "m.cfg:9: attribute 'p': expected a record {...}, found an array");
  EXPECT_EQ(errorWith("points", "points = [{x = 1; y = 2;}, 3];"), "m.cfg:12: attribute 'points[1]': expected a record {...}, found a value");
}

TEST(MalformedCfgTest, WrongStdArraySize)
{
  EXPECT_EQ(errorWith("arr", "arr = [1, 2];"), "m.cfg:11: attribute 'arr': expected an array of 3 elements, got 2");
  EXPECT_EQ(errorWith("arr", "arr = [1, 2, 3, 4];"), "m.cfg:11: attribute 'arr': expected an array of 3 elements, got 4");
  EXPECT_EQ(errorWith("arr", "arr = [];"), "m.cfg:11: attribute 'arr': expected an array of 3 elements, got 0");
}

TEST(MalformedCfgTest, BadAngleSuffix)
{
  const std::string expected = "' is not an angle (a number with optional suffix deg, rad or pi)";
  EXPECT_EQ(errorWith("a", "a = 30grad;"), "m.cfg:6: attribute 'a': '30grad" + expected);
  EXPECT_EQ(errorWith("a", "a = 30degrees;"), "m.cfg:6: attribute 'a': '30degrees" + expected);
  EXPECT_EQ(errorWith("a", "a = deg;"), "m.cfg:6: attribute 'a': 'deg" + expected);
  EXPECT_EQ(errorWith("a", "a = 30 mm;"), "m.cfg:6: attribute 'a': '30 mm" + expected);
  EXPECT_EQ(errorWith("a", "a = 1pideg;"), "m.cfg:6: attribute 'a': '1pideg" + expected);
}

TEST(MalformedCfgTest, SeveralErrorsAreAllReported)
{
  const std::string text = "i = 1.5;\n"
                           "u = 2;\n"
                           "uc = 300;\n"
                           "f = 4;\n"
                           "b = maybe;\n"
                           "a = 5deg;\n"
                           "mode = omega;\n"
                           "s = text;\n"
                           "p = {x = 1;};\n"
                           "list = [1, 2];\n"
                           "arr = [1, 2, 3];\n"
                           "points = [];\n"
                           "extra = 1;\n";
  const std::string message = errorReading(text);
  std::istringstream lines(message);
  std::vector<std::string> errors;
  for(std::string line; std::getline(lines, line);)
    errors.push_back(line);
  ASSERT_EQ(errors.size(), 6u) << message;
  EXPECT_EQ(errors[0], "m.cfg:1: attribute 'i': '1.5' is not an integer");
  EXPECT_EQ(errors[1], "m.cfg:3: attribute 'uc': '300' is out of range [0, 255]");
  EXPECT_EQ(errors[2], "m.cfg:5: attribute 'b': 'maybe' is not a bool (expected true or false)");
  EXPECT_TRUE(startsWith(errors[3], "m.cfg:7: attribute 'mode': 'omega' is not a value of")) << errors[3];
  EXPECT_EQ(errors[4], "m.cfg:9: missing attribute 'p.y'");
  EXPECT_EQ(errors[5], "m.cfg:13: unknown attribute 'extra'");
}

TEST(MalformedCfgTest, EmptyFileReportsEveryMissingAttribute)
{
  const std::string message = errorReading<TestFwMcPoint>("");
  EXPECT_EQ(message, "m.cfg:1: missing attribute 'x'\nm.cfg:1: missing attribute 'y'");
}

TEST(MalformedCfgTest, ErrorNamesTheFileGiven)
{
  TestFwMcPoint p;
  const std::string message = errorOf<ConfigError>([&] { readCfg("x = 1;\ny = z;\n", p, "Config/Scenarios/Default/some.cfg"); });
  EXPECT_EQ(message, "Config/Scenarios/Default/some.cfg:2: attribute 'y': 'z' is not a number");
}
