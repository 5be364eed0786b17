/**
 * @file FrameHooksTest.cpp
 *
 * FrameHooks::overridden: which objects override a virtual hook of their base (the registries
 * call only those hooks every frame).
 */

#include "Tools/BehaviorControl/Framework/FrameHooks.h"
#include <gtest/gtest.h>

namespace
{
  int calls = 0;

  struct Hooked
  {
    virtual ~Hooked() = default;
    virtual void hook() {}
    virtual void other() {}
  };
  struct Inherits : Hooked
  {};
  struct Overrides : Hooked
  {
    void hook() override { ++calls; }
  };
  struct CallsTheDefault : Hooked
  {
    void hook() override
    {
      Hooked::hook();
      ++calls;
    }
  };
  struct OverridesInAnIntermediate : Overrides
  {};
  struct OverridesTheOther : Hooked
  {
    void other() override { ++calls; }
  };
}

TEST(FrameHooksTest, OnlyObjectsWhoseCallReachesAnotherFunctionOverride)
{
  Hooked plain;
  Inherits inherits;
  Overrides overrides;
  CallsTheDefault callsTheDefault;
  OverridesInAnIntermediate intermediate;
  OverridesTheOther overridesTheOther;
#if defined(__GNUC__) && !defined(__clang__)
  EXPECT_FALSE(FrameHooks::overridden<Hooked>(plain, plain, &Hooked::hook));
  EXPECT_FALSE(FrameHooks::overridden<Hooked>(inherits, plain, &Hooked::hook));
  EXPECT_FALSE(FrameHooks::overridden<Hooked>(overridesTheOther, plain, &Hooked::hook));
  EXPECT_TRUE(FrameHooks::overridden<Hooked>(overridesTheOther, plain, &Hooked::other));
#endif
  EXPECT_TRUE(FrameHooks::overridden<Hooked>(overrides, plain, &Hooked::hook));
  EXPECT_TRUE(FrameHooks::overridden<Hooked>(callsTheDefault, plain, &Hooked::hook));
  EXPECT_TRUE(FrameHooks::overridden<Hooked>(intermediate, plain, &Hooked::hook));
}
