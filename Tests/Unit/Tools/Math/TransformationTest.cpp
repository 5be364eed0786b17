/**
 * @file TransformationTest.cpp
 *
 * Tests of the conversions between robot-relative and field coordinates.
 */

#include "Tools/Math/Transformation.h"
#include <gtest/gtest.h>

TEST(TransformationTest, RobotToField)
{
  const Pose2f robot(90_deg, 1000.f, 0.f);
  const Vector2f field = Transformation::robotToField(robot, Vector2f(100.f, 0.f));
  EXPECT_NEAR(field.x(), 1000.f, 1e-3f);
  EXPECT_NEAR(field.y(), 100.f, 1e-3f);
}

TEST(TransformationTest, FieldToRobot)
{
  const Pose2f robot(90_deg, 1000.f, 0.f);
  const Vector2f relative = Transformation::fieldToRobot(robot, Vector2f(1000.f, -200.f));
  EXPECT_NEAR(relative.x(), -200.f, 1e-3f);
  EXPECT_NEAR(relative.y(), 0.f, 1e-3f);
}

TEST(TransformationTest, RoundTripsAndMatchesInverse)
{
  const Pose2f robot(-2.2f, -3000.f, 1500.f);
  const Vector2f p(250.f, -750.f);
  const Vector2f back = Transformation::fieldToRobot(robot, Transformation::robotToField(robot, p));
  EXPECT_NEAR(back.x(), p.x(), 1e-2f);
  EXPECT_NEAR(back.y(), p.y(), 1e-2f);
  const Vector2f viaInverse = robot.inverse() * p;
  const Vector2f direct = Transformation::fieldToRobot(robot, p);
  EXPECT_NEAR(direct.x(), viaInverse.x(), 1e-2f);
  EXPECT_NEAR(direct.y(), viaInverse.y(), 1e-2f);
}
