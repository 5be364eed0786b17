/**
 * @file BlackboardTest.cpp
 *
 * The blackboard: one object per representation name with a stable address, type checks,
 * access by name, and the thread-local current blackboard (Blackboard::Scope).
 */

#include "Unit/Tools/FrameworkTestSupport.h"
#include "Tools/Module/Blackboard.h"
#include "Tools/Streams/AutoStreamable.h"
#include <gtest/gtest.h>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

using FrameworkTest::errorOf;

STREAMABLE(TestFwBbFirst, {, (int)(1) value, });
STREAMABLE(TestFwBbSecond, {, (float)(2.f) value, });

TEST(BlackboardTest, AllocReturnsOneDefaultConstructedObjectPerName)
{
  Blackboard blackboard;
  EXPECT_FALSE(blackboard.exists("TestFwBbFirst"));
  TestFwBbFirst& first = blackboard.alloc<TestFwBbFirst>("TestFwBbFirst");
  EXPECT_EQ(first.value, 1);
  first.value = 5;
  EXPECT_TRUE(blackboard.exists("TestFwBbFirst"));
  EXPECT_EQ(&blackboard.alloc<TestFwBbFirst>("TestFwBbFirst"), &first);
  EXPECT_EQ(blackboard.alloc<TestFwBbFirst>("TestFwBbFirst").value, 5);

  // Addresses stay valid while more representations are added.
  for(int i = 0; i < 100; ++i)
    blackboard.alloc<TestFwBbSecond>(("TestFwBbSecond" + std::to_string(i)).c_str());
  EXPECT_EQ(&blackboard.alloc<TestFwBbFirst>("TestFwBbFirst"), &first);
  EXPECT_EQ(first.value, 5);
}

TEST(BlackboardTest, AccessByName)
{
  Blackboard blackboard;
  blackboard.alloc<TestFwBbSecond>("TestFwBbSecond");
  blackboard.alloc<TestFwBbFirst>("TestFwBbFirst");
  EXPECT_EQ(blackboard.getNames(), (std::vector<std::string>{"TestFwBbFirst", "TestFwBbSecond"}));
  EXPECT_EQ(static_cast<TestFwBbSecond&>(blackboard["TestFwBbSecond"]).value, 2.f);
  const Blackboard& constant = blackboard;
  EXPECT_EQ(static_cast<const TestFwBbFirst&>(constant["TestFwBbFirst"]).value, 1);
  EXPECT_EQ(errorOf<std::out_of_range>([&] { blackboard["TestFwBbMissing"]; }), "representation 'TestFwBbMissing' does not exist");
  EXPECT_EQ(errorOf<std::out_of_range>([&] { constant["TestFwBbMissing"]; }), "representation 'TestFwBbMissing' does not exist");
}

TEST(BlackboardTest, OneNameCannotHaveTwoTypes)
{
  Blackboard blackboard;
  blackboard.alloc<TestFwBbFirst>("Shared");
  EXPECT_EQ(errorOf<std::logic_error>([&] { blackboard.alloc<TestFwBbSecond>("Shared"); }), "representation 'Shared' is used with two different types");
}

TEST(BlackboardTest, BlackboardsAreIndependent)
{
  Blackboard a;
  Blackboard b;
  a.alloc<TestFwBbFirst>("TestFwBbFirst").value = 10;
  EXPECT_EQ(b.alloc<TestFwBbFirst>("TestFwBbFirst").value, 1);
  EXPECT_NE(&a.alloc<TestFwBbFirst>("TestFwBbFirst"), &b.alloc<TestFwBbFirst>("TestFwBbFirst"));
}

TEST(BlackboardTest, CurrentBlackboardIsScopedAndThreadLocal)
{
  const std::string none = errorOf<std::logic_error>([] { Blackboard::getInstance(); });
  EXPECT_EQ(none, "no blackboard is current on this thread (missing Blackboard::Scope)");
  Blackboard outer;
  Blackboard inner;
  {
    Blackboard::Scope a(outer);
    EXPECT_EQ(&Blackboard::getInstance(), &outer);
    {
      Blackboard::Scope b(inner);
      EXPECT_EQ(&Blackboard::getInstance(), &inner);
      bool otherThreadHasNone = false;
      std::thread thread([&] {
        try
        {
          Blackboard::getInstance();
        }
        catch(const std::logic_error&)
        {
          otherThreadHasNone = true;
        }
      });
      thread.join();
      EXPECT_TRUE(otherThreadHasNone);
    }
    EXPECT_EQ(&Blackboard::getInstance(), &outer);
  }
  EXPECT_THROW(Blackboard::getInstance(), std::logic_error);
}
