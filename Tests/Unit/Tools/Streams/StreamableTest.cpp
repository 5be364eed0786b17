/**
 * @file StreamableTest.cpp
 *
 * The macro forms of STREAMABLE and STREAMABLE_WITH_BASE: header declarations (an ENUM, plain
 * members, methods), attributes with and without initialisers (also several constructor
 * arguments), extra bases through COMMA, and the onRead() hook.
 */

#include "Unit/Tools/FrameworkTestSupport.h"
#include "Tools/Range.h"
#include "Tools/Streams/AutoStreamable.h"
#include <gtest/gtest.h>
#include <type_traits>

using FrameworkTest::readCfg;
using FrameworkTest::writeCfg;

STREAMABLE(TestFwStHeader,
{
  ENUM(TestFwStMode,
  {,
    idle,
    active,
    broken,
  });
  int twice() const { return 2 * count; }
  bool isActive() const;
  int cache = 17,

  (int)(3) count,
  (TestFwStMode)(active) mode,
  (Rangef)(-2000.f, 2000.f) yRange,
  (unsigned char)(7) small,
  (std::vector<int>)({1, 2}) list,
  (std::array<int, 3>)({4, 5, 6}) triple,
  (Vector2f)(Vector2f(1.f, -2.f)) position,
  (std::string)("two words") text,
  (Angle)(30_deg) angle,
  (float) noInitFloat,
  (std::string) noInitString,
  (std::vector<float>) noInitVector,
});

bool TestFwStHeader::isActive() const
{
  return mode == active;
}

STREAMABLE(TestFwStBase,
{,
  (int)(1) baseValue,
  (std::string)("base") baseName,
});

STREAMABLE_WITH_BASE(TestFwStDerived, TestFwStBase,
{,
  (int)(2) derivedValue,
});

struct TestFwStOther
{
  int otherValue = 42;
  int other() const { return otherValue; }
};

STREAMABLE(TestFwStMulti, COMMA public TestFwStOther
{,
  (int)(1) own,
});

STREAMABLE_WITH_BASE(TestFwStDerivedMulti, TestFwStBase, COMMA public TestFwStOther
{
  int local = 5,
  (float)(0.5f) ratio,
});

STREAMABLE(TestFwStOnRead,
{
  void onRead()
  {
    sum = a + b;
    ++reads;
  }
  int sum = 0;
  int reads = 0,

  (int)(1) a,
  (int)(2) b,
});

STREAMABLE(TestFwStOnReadOuter,
{,
  (TestFwStOnRead) single,
  (std::vector<TestFwStOnRead>) many,
});

STREAMABLE(TestFwStNoFields,
{
  int notStreamed = 3,
});

TEST(StreamableTest, DerivesFromStreamable)
{
  static_assert(std::is_base_of_v<Streamable, TestFwStHeader>);
  static_assert(std::is_base_of_v<Streamable, TestFwStDerived>);
  static_assert(std::is_base_of_v<TestFwStBase, TestFwStDerived>);
  static_assert(std::is_base_of_v<TestFwStOther, TestFwStMulti>);
  static_assert(std::is_base_of_v<Streamable, TestFwStMulti>);
  static_assert(std::is_base_of_v<TestFwStBase, TestFwStDerivedMulti>);
  static_assert(std::is_base_of_v<TestFwStOther, TestFwStDerivedMulti>);
  SUCCEED();
}

TEST(StreamableTest, HeaderDeclarationsAreMembers)
{
  TestFwStHeader h;
  EXPECT_EQ(h.cache, 17);
  EXPECT_EQ(h.twice(), 6);
  EXPECT_TRUE(h.isActive());
  EXPECT_EQ(TestFwStHeader::numOfTestFwStModes, 3);
  EXPECT_EQ(TestFwStHeader::TestFwStMode_Info::numOfElements, 3u);
  static_assert(std::is_same_v<decltype(TestFwStHeader::idle), TestFwStHeader::TestFwStMode>);
}

TEST(StreamableTest, InitialisersAreApplied)
{
  TestFwStHeader h;
  EXPECT_EQ(h.count, 3);
  EXPECT_EQ(h.mode, TestFwStHeader::active);
  EXPECT_EQ(h.yRange.min, -2000.f);
  EXPECT_EQ(h.yRange.max, 2000.f);
  static_assert(std::is_same_v<decltype(h.small), unsigned char>);
  EXPECT_EQ(h.small, 7);
  EXPECT_EQ(h.list, (std::vector<int>{1, 2}));
  EXPECT_EQ(h.triple, (std::array<int, 3>{4, 5, 6}));
  EXPECT_EQ(h.position, Vector2f(1.f, -2.f));
  EXPECT_EQ(h.text, "two words");
  EXPECT_FLOAT_EQ(h.angle, pi / 6.f);
  EXPECT_TRUE(h.noInitString.empty());
  EXPECT_TRUE(h.noInitVector.empty());
}

TEST(StreamableTest, WritesAttributesInDeclarationOrderAndNoHeaderMembers)
{
  TestFwStHeader h;
  h.noInitFloat = 0.25f;
  const std::string text = writeCfg(h);
  const char* const expectedOrder[] = {"count = 3;", "mode = active;", "yRange = {", "small = 7;", "list = [1, 2];", "triple = [4, 5, 6];",
    "position = {", "text = two words;", "angle = 30", "noInitFloat = 0.25;", "noInitString = \"\";",
    "noInitVector = [];"};
  std::size_t position = 0;
  for(const char* expected : expectedOrder)
  {
    const std::size_t found = text.find(expected, position);
    ASSERT_NE(found, std::string::npos) << expected << " missing after position " << position << " in\n"
                                        << text;
    position = found;
  }
  EXPECT_EQ(text.find("cache"), std::string::npos) << text;
  EXPECT_EQ(text.find("twice"), std::string::npos) << text;
}

TEST(StreamableTest, AttributesWithoutInitialiserAreRead)
{
  TestFwStHeader h;
  readCfg("count = -4; mode = broken; yRange = {min = -1; max = 1.5;}; small = 255; list = []; triple = [7, 8, 9];\n"
          "position = {x = 3; y = 4;}; text = \"a;b\"; angle = 90deg; noInitFloat = 1e-3; noInitString = hello;\n"
          "noInitVector = [1.5, -2.5,];",
    h);
  EXPECT_EQ(h.count, -4);
  EXPECT_EQ(h.mode, TestFwStHeader::broken);
  EXPECT_EQ(h.yRange, Rangef(-1.f, 1.5f));
  EXPECT_EQ(h.small, 255);
  EXPECT_TRUE(h.list.empty());
  EXPECT_EQ(h.triple, (std::array<int, 3>{7, 8, 9}));
  EXPECT_EQ(h.position, Vector2f(3.f, 4.f));
  EXPECT_EQ(h.text, "a;b");
  EXPECT_FLOAT_EQ(h.angle, pi / 2.f);
  EXPECT_FLOAT_EQ(h.noInitFloat, 0.001f);
  EXPECT_EQ(h.noInitString, "hello");
  EXPECT_EQ(h.noInitVector, (std::vector<float>{1.5f, -2.5f}));
  EXPECT_EQ(h.cache, 17) << "header members are not streamed";
}

TEST(StreamableTest, WithBaseStreamsBaseAttributesFirst)
{
  TestFwStDerived d;
  EXPECT_EQ(d.baseValue, 1);
  EXPECT_EQ(d.derivedValue, 2);
  EXPECT_EQ(writeCfg(d), "baseValue = 1;\nbaseName = base;\nderivedValue = 2;\n");
  readCfg("baseValue = 10; baseName = other; derivedValue = 20;", d);
  EXPECT_EQ(d.baseValue, 10);
  EXPECT_EQ(d.baseName, "other");
  EXPECT_EQ(d.derivedValue, 20);
  EXPECT_THROW(readCfg("derivedValue = 20;", d), ConfigError) << "the base attributes are required too";
}

TEST(StreamableTest, CommaInHeaderAddsBases)
{
  TestFwStMulti m;
  EXPECT_EQ(m.other(), 42);
  EXPECT_EQ(m.own, 1);
  EXPECT_EQ(writeCfg(m), "own = 1;\n") << "the extra base is not streamed";

  TestFwStDerivedMulti dm;
  EXPECT_EQ(dm.other(), 42);
  EXPECT_EQ(dm.local, 5);
  EXPECT_EQ(writeCfg(dm), "baseValue = 1;\nbaseName = base;\nratio = 0.5;\n");
}

TEST(StreamableTest, OnReadIsCalledAfterReadingOnly)
{
  TestFwStOnRead r;
  EXPECT_EQ(r.reads, 0);
  const std::string text = writeCfg(r);
  EXPECT_EQ(r.reads, 0) << "writing must not call onRead()";
  EXPECT_EQ(text, "a = 1;\nb = 2;\n");
  readCfg("a = 10; b = 20;", r);
  EXPECT_EQ(r.reads, 1);
  EXPECT_EQ(r.sum, 30) << "onRead() must see the values just read";
}

TEST(StreamableTest, OnReadIsCalledForNestedRecords)
{
  TestFwStOnReadOuter outer;
  readCfg("single = {a = 1; b = 1;}; many = [{a = 2; b = 3;}, {a = 4; b = 5;}];", outer);
  EXPECT_EQ(outer.single.reads, 1);
  EXPECT_EQ(outer.single.sum, 2);
  ASSERT_EQ(outer.many.size(), 2u);
  EXPECT_EQ(outer.many[0].sum, 5);
  EXPECT_EQ(outer.many[1].sum, 9);
  EXPECT_EQ(outer.many[1].reads, 1);
}

TEST(StreamableTest, StructWithoutAttributes)
{
  TestFwStNoFields n;
  EXPECT_EQ(n.notStreamed, 3);
  EXPECT_EQ(writeCfg(n), "");
  readCfg("", n);
  EXPECT_THROW(readCfg("notStreamed = 4;", n), ConfigError);
  EXPECT_EQ(n.notStreamed, 3);
}
