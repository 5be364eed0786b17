/**
 * @file EnumTest.cpp
 *
 * ENUM: the numOf<Enum>s element, <Enum>_Info::numOfElements, name lookup through TypeRegistry
 * (also out of range), value lookup by qualified and unqualified type name, aliases, FOREACH_ENUM
 * with and without a limit, and ENUM_INDEXED_ARRAY streamed as a record keyed by element names.
 */

#include "Unit/Tools/FrameworkTestSupport.h"
#include "Tools/Streams/AutoStreamable.h"
#include "Tools/Streams/Enum.h"
#include "Tools/Streams/EnumIndexedArray.h"
#include <gtest/gtest.h>
#include <string>
#include <type_traits>
#include <vector>

using FrameworkTest::contains;
using FrameworkTest::errorOf;
using FrameworkTest::readCfg;
using FrameworkTest::writeCfg;

ENUM(TestFwEnFruit,
{,
  apple,
  banana,
  numOfBerries,
  cherry = numOfBerries,
});

ENUM(TestFwEnCategory,
{,
  first,
  second,
});

namespace TestFwEnSpace
{
  ENUM(TestFwEnColor,
  {,
    red,
    green,
    blue,
  });
}

STREAMABLE(TestFwEnHolder,
{
  ENUM(TestFwEnKind,
  {,
    small,
    medium,
    large,
  }),

  (TestFwEnKind)(medium) kind,
  (ENUM_INDEXED_ARRAY(float, TestFwEnKind)) weights,
  (ENUM_INDEXED_ARRAY(std::string, TestFwEnKind))({"s", "m", "l"}) labels,
  (std::vector<TestFwEnKind>) kinds,
});

TEST(EnumTest, NumOfElements)
{
  static_assert(std::is_same_v<std::underlying_type_t<TestFwEnFruit>, unsigned char>);
  EXPECT_EQ(apple, 0);
  EXPECT_EQ(banana, 1);
  EXPECT_EQ(numOfBerries, 2);
  EXPECT_EQ(cherry, numOfBerries);
  EXPECT_EQ(numOfTestFwEnFruits, 3) << "the alias continues the count";
  EXPECT_EQ(TestFwEnFruit_Info::numOfElements, 3u);
  // The name + "s" rule holds also where English would not add "s".
  EXPECT_EQ(numOfTestFwEnCategorys, 2);
  EXPECT_EQ(TestFwEnCategory_Info::numOfElements, 2u);
  EXPECT_EQ(TestFwEnHolder::numOfTestFwEnKinds, 3);
  EXPECT_EQ(TestFwEnHolder::TestFwEnKind_Info::numOfElements, 3u);
  EXPECT_EQ(TestFwEnSpace::numOfTestFwEnColors, 3);
}

TEST(EnumTest, GetEnumName)
{
  EXPECT_STREQ(TypeRegistry::getEnumName(apple), "apple");
  EXPECT_STREQ(TypeRegistry::getEnumName(banana), "banana");
  EXPECT_STREQ(TypeRegistry::getEnumName(numOfBerries), "numOfBerries");
  EXPECT_STREQ(TypeRegistry::getEnumName(cherry), "numOfBerries") << "an alias has the name of the element it repeats";
  EXPECT_STREQ(TypeRegistry::getEnumName(TestFwEnHolder::large), "large");
  EXPECT_STREQ(TypeRegistry::getEnumName(TestFwEnSpace::blue), "blue");
  EXPECT_STREQ(TypeRegistry::getEnumName(ModuleBase::behaviorControl), "behaviorControl");
}

TEST(EnumTest, GetEnumNameOutOfRangeIsNull)
{
  EXPECT_EQ(TypeRegistry::getEnumName(numOfTestFwEnFruits), nullptr);
  EXPECT_EQ(TypeRegistry::getEnumName(static_cast<TestFwEnFruit>(200)), nullptr);
  EXPECT_EQ(TypeRegistry::getEnumName(TestFwEnHolder::numOfTestFwEnKinds), nullptr);
  enum NotRegistered
  {
    x
  };
  EXPECT_EQ(TypeRegistry::getEnumName(x), nullptr) << "an enum not declared with ENUM has no names";
}

TEST(EnumTest, GetEnumValueByQualifiedAndUnqualifiedName)
{
  EXPECT_EQ(TypeRegistry::getEnumValue("TestFwEnFruit", "banana"), 1);
  EXPECT_EQ(TypeRegistry::getEnumValue("TestFwEnFruit", "cherry"), 2);
  EXPECT_EQ(TypeRegistry::getEnumValue("TestFwEnFruit", "numOfBerries"), 2);
  EXPECT_EQ(TypeRegistry::getEnumValue("TestFwEnFruit", "durian"), -1);
  EXPECT_EQ(TypeRegistry::getEnumValue("TestFwEnHolder::TestFwEnKind", "large"), 2);
  EXPECT_EQ(TypeRegistry::getEnumValue("TestFwEnKind", "small"), 0);
  EXPECT_EQ(TypeRegistry::getEnumValue("TestFwEnSpace::TestFwEnColor", "green"), 1);
  EXPECT_EQ(TypeRegistry::getEnumValue("TestFwEnColor", "blue"), 2);
  EXPECT_EQ(TypeRegistry::getEnumValue("ModuleBase::Category", "motionControl"), 6);
  EXPECT_EQ(TypeRegistry::getEnumValue("NoSuchEnum", "apple"), -1);
  const EnumDescriptor* descriptor = TypeRegistry::getEnum("TestFwEnHolder::TestFwEnKind");
  ASSERT_NE(descriptor, nullptr);
  EXPECT_EQ(descriptor->typeName, "TestFwEnHolder::TestFwEnKind");
  EXPECT_EQ(descriptor->names, (std::vector<std::string>{"small", "medium", "large"}));
  EXPECT_EQ(TypeRegistry::getEnum("TestFwEnKind"), descriptor);
}

TEST(EnumTest, ForeachEnum)
{
  std::vector<std::string> names;
  FOREACH_ENUM(TestFwEnHolder::TestFwEnKind, kind)
  names.push_back(TypeRegistry::getEnumName(kind));
  EXPECT_EQ(names, (std::vector<std::string>{"small", "medium", "large"}));

  std::vector<int> values;
  FOREACH_ENUM(TestFwEnFruit, fruit)
  {
    static_assert(std::is_same_v<decltype(fruit), TestFwEnFruit>);
    values.push_back(fruit);
  }
  EXPECT_EQ(values, (std::vector<int>{0, 1, 2}));

  values.clear();
  FOREACH_ENUM(TestFwEnFruit, fruit, numOfBerries)
  values.push_back(fruit);
  EXPECT_EQ(values, (std::vector<int>{0, 1})) << "the limit is exclusive";

  values.clear();
  FOREACH_ENUM(TestFwEnFruit, fruit, 0)
  values.push_back(fruit);
  EXPECT_TRUE(values.empty());
}

TEST(EnumTest, EnumIndexedArrayIsIndexedByTheEnum)
{
  ENUM_INDEXED_ARRAY(int, TestFwEnFruit)
  counts;
  static_assert(std::is_base_of_v<std::array<int, 3>, ENUM_INDEXED_ARRAY(int, TestFwEnFruit)>);
  EXPECT_EQ(counts.size(), 3u);
  counts.fill(0);
  counts[banana] = 5;
  counts[cherry] = 7;
  EXPECT_EQ(counts[1], 5);
  EXPECT_EQ(counts[numOfBerries], 7);
  const ENUM_INDEXED_ARRAY(int, TestFwEnFruit) init = {1, 2, 3};
  EXPECT_EQ(init[apple], 1);
  EXPECT_EQ(init[numOfBerries], 3);
}

TEST(EnumTest, EnumsAreStreamedByName)
{
  TestFwEnHolder h;
  h.weights.fill(0.5f);
  h.weights[TestFwEnHolder::large] = 2.f;
  h.kinds = {TestFwEnHolder::large, TestFwEnHolder::small};
  const std::string text = writeCfg(h);
  EXPECT_EQ(text,
    "kind = medium;\n"
    "weights = {\n"
    "  small = 0.5;\n"
    "  medium = 0.5;\n"
    "  large = 2;\n"
    "};\n"
    "labels = {\n"
    "  small = s;\n"
    "  medium = m;\n"
    "  large = l;\n"
    "};\n"
    "kinds = [large, small];\n");

  TestFwEnHolder r;
  readCfg("kind = large; weights = {small = 1; medium = 2; large = 3;}; labels = {small = a; medium = b; large = c;}; kinds = [medium];", r);
  EXPECT_EQ(r.kind, TestFwEnHolder::large);
  EXPECT_EQ(r.weights[TestFwEnHolder::small], 1.f);
  EXPECT_EQ(r.weights[TestFwEnHolder::medium], 2.f);
  EXPECT_EQ(r.weights[TestFwEnHolder::large], 3.f);
  EXPECT_EQ(r.labels[TestFwEnHolder::large], "c");
  EXPECT_EQ(r.kinds, (std::vector<TestFwEnHolder::TestFwEnKind>{TestFwEnHolder::medium}));
}

TEST(EnumTest, EnumIndexedArrayNeedsEveryElementName)
{
  TestFwEnHolder r;
  const std::string message = errorOf<ConfigError>([&] {
    readCfg("kind = large;\nweights = {small = 1; large = 3; huge = 4;};\nlabels = {small = a; medium = b; large = c;};\nkinds = [];", r);
  });
  EXPECT_TRUE(contains(message, "test.cfg:2: missing attribute 'weights.medium'")) << message;
  EXPECT_TRUE(contains(message, "test.cfg:2: unknown attribute 'weights.huge'")) << message;
}

TEST(EnumTest, AliasIsAcceptedWhenReading)
{
  STREAMABLE(Local,
  {,
    (TestFwEnFruit)(apple) fruit,
  });
  Local l;
  readCfg("fruit = cherry;", l);
  EXPECT_EQ(l.fruit, cherry);
  EXPECT_EQ(writeCfg(l), "fruit = numOfBerries;\n");
}
