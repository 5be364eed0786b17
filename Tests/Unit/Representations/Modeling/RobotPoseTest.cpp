/**
 * @file RobotPoseTest.cpp
 *
 * Tests of RobotPose: the precomputed inverse pose after assignment and after reading, and the
 * standard deviations.
 */

#include "Representations/Modeling/RobotPose.h"
#include "Tools/Streams/InStreams.h"
#include "Tools/Streams/OutStreams.h"
#include <gtest/gtest.h>
#include <type_traits>

static_assert(std::is_base_of<Pose2f, RobotPose>::value, "RobotPose is a Pose2f");

namespace
{
  /** Whether inversePose undoes the pose. */
  void expectConsistent(const RobotPose& pose)
  {
    const Pose2f identity = static_cast<const Pose2f&>(pose) * pose.inversePose;
    EXPECT_NEAR(Angle::normalize(identity.rotation), 0.f, 1e-5f);
    EXPECT_NEAR(identity.translation.x(), 0.f, 1e-3f);
    EXPECT_NEAR(identity.translation.y(), 0.f, 1e-3f);
    const Vector2f p(1234.f, -567.f);
    const Vector2f back = pose.inversePose * (pose * p);
    EXPECT_NEAR(back.x(), p.x(), 1e-2f);
    EXPECT_NEAR(back.y(), p.y(), 1e-2f);
  }
}

TEST(RobotPoseTest, Defaults)
{
  const RobotPose pose;
  EXPECT_EQ(pose.rotation, 0.f);
  EXPECT_EQ(pose.translation, Vector2f::Zero());
  EXPECT_EQ(pose.inversePose, Pose2f());
  EXPECT_EQ(pose.quality, RobotPose::superb);
  EXPECT_EQ(pose.covariance, Matrix3f::Identity());
  EXPECT_EQ(pose.timestampLastJump, 0u);
}

TEST(RobotPoseTest, AssignmentOfAPoseUpdatesTheInverse)
{
  RobotPose pose;
  pose.quality = RobotPose::poor;
  pose.timestampLastJump = 77;
  pose = Pose2f(90_deg, 1000.f, -500.f);
  EXPECT_EQ(pose.translation, Vector2f(1000.f, -500.f));
  EXPECT_FLOAT_EQ(pose.rotation, pi_2);
  EXPECT_EQ(pose.inversePose, Pose2f(90_deg, 1000.f, -500.f).inverse());
  expectConsistent(pose);
  // The field point (1000, 500) is 1000 mm straight ahead of a robot at (1000, -500) facing +y.
  const Vector2f relative = pose.inversePose * Vector2f(1000.f, 500.f);
  EXPECT_NEAR(relative.x(), 1000.f, 1e-3f);
  EXPECT_NEAR(relative.y(), 0.f, 1e-3f);
  // The rest is kept.
  EXPECT_EQ(pose.quality, RobotPose::poor);
  EXPECT_EQ(pose.timestampLastJump, 77u);
  EXPECT_EQ(pose.inverse(), pose.inversePose);
}

TEST(RobotPoseTest, CopiesKeepTheInverse)
{
  RobotPose pose;
  pose = Pose2f(-30_deg, -2000.f, 1500.f);
  const RobotPose copy = pose;
  EXPECT_EQ(copy.inversePose, pose.inversePose);
  RobotPose assigned;
  assigned = pose;
  EXPECT_EQ(assigned.inversePose, pose.inversePose);
}

TEST(RobotPoseTest, ReadingUpdatesTheInverse)
{
  InMapString stream("rotation = 45deg;\n"
                     "translation = {x = -3000; y = 1000;};\n"
                     "quality = okay;\n"
                     "covariance = {cols = [{x = 4; y = 0; z = 0;}, {x = 0; y = 9; z = 0;}, {x = 0; y = 0; z = 1;}];};\n"
                     "timestampLastJump = 1234;\n",
    "robotPose.cfg");
  RobotPose pose;
  stream >> pose;
  EXPECT_FLOAT_EQ(pose.rotation, pi_4);
  EXPECT_EQ(pose.translation, Vector2f(-3000.f, 1000.f));
  EXPECT_EQ(pose.quality, RobotPose::okay);
  EXPECT_EQ(pose.timestampLastJump, 1234u);
  EXPECT_EQ(pose.inversePose, static_cast<const Pose2f&>(pose).inverse());
  expectConsistent(pose);
  EXPECT_FLOAT_EQ(pose.getXAxisStandardDeviation(), 2.f);
  EXPECT_FLOAT_EQ(pose.getYAxisStandardDeviation(), 3.f);
  EXPECT_FLOAT_EQ(pose.getTranslationalStandardDeviation(), 3.f);
}

TEST(RobotPoseTest, RoundTripKeepsTheInverseConsistent)
{
  RobotPose pose;
  pose = Pose2f(2.5f, 321.f, -123.f);
  pose.covariance(0, 0) = 100.f;
  OutMapString out;
  out << pose;
  EXPECT_EQ(out.text().find("inversePose"), std::string::npos); // not streamed
  InMapString in(out.text(), "robotPose.cfg");
  RobotPose copy;
  in >> copy;
  expectConsistent(copy);
  EXPECT_NEAR(copy.translation.x(), 321.f, 1e-3f);
  EXPECT_NEAR(copy.rotation, 2.5f, 1e-5f);
  EXPECT_FLOAT_EQ(copy.getTranslationalStandardDeviation(), 10.f);
}

TEST(RobotPoseTest, GroundTruthRobotPose)
{
  GroundTruthRobotPose pose;
  pose = Pose2f(1.f, 10.f, 20.f);
  expectConsistent(pose);
  InMapString in("rotation = 0; translation = {x = 5; y = 6;}; quality = superb;\n"
                 "covariance = {cols = [{x = 1; y = 0; z = 0;}, {x = 0; y = 1; z = 0;}, {x = 0; y = 0; z = 1;}];};\n"
                 "timestampLastJump = 0; timestamp = 99;\n",
    "groundTruth.cfg");
  in >> pose;
  EXPECT_EQ(pose.timestamp, 99u);
  EXPECT_EQ(pose.inversePose, Pose2f(0.f, -5.f, -6.f));
}
