/**
 * @file ShippedScenesTest.cpp
 *
 * Tests of our own scenes in Config/Scenes: Game5vs5 (the default) and Game1vs1 load without
 * errors or warnings, have their robots with team colours and start poses, the ball, the
 * field lights, and a field whose geometry matches Config/Locations/Default/fieldDimensions.cfg.
 */

#include "Representations/Configuration/FieldDimensions.h"
#include "Simulation/Scene/PrimitiveTessellation.h"
#include "Simulation/Scene/SceneLoader.h"
#include "Tools/Global.h"
#include "Tools/Settings.h"
#include <gtest/gtest.h>
#include <cmath>
#include <set>
#include <string>

namespace
{
  const std::string sceneDirectory = std::string(MCSDA_SOURCE_DIR) + "/Config/Scenes/";

  SceneModel loadScene(const std::string& name)
  {
    return SceneLoader::load(sceneDirectory + name);
  }

  FieldDimensions loadFieldDimensions()
  {
    Settings settings;
    Global::Scope scope(settings, std::string(MCSDA_SOURCE_DIR) + "/Config");
    FieldDimensions fieldDimensions;
    fieldDimensions.load();
    return fieldDimensions;
  }

  /** The geometry at a path (fails the test if there is none). */
  const SceneGeometry* geometryAt(const SceneModel& model, const std::string& path)
  {
    const std::optional<ScenePathTarget> target = model.find(path);
    EXPECT_TRUE(target && target->kind == ScenePathTarget::geometry) << path;
    return target && target->kind == ScenePathTarget::geometry ? &model.geometries()[target->index] : nullptr;
  }

  /** The appearance at a path (fails the test if there is none). */
  const SceneAppearance* appearanceAt(const SceneModel& model, const std::string& path)
  {
    const std::optional<ScenePathTarget> target = model.find(path);
    EXPECT_TRUE(target && target->kind == ScenePathTarget::appearance) << path;
    return target && target->kind == ScenePathTarget::appearance ? &model.appearances()[target->index] : nullptr;
  }

  constexpr float mm = 0.001f;
}

TEST(ShippedScenesTest, Game5vs5LoadsWithoutWarnings)
{
  const SceneModel model = loadScene("Game5vs5.ros2");
  EXPECT_TRUE(model.warnings().empty()) << model.warnings().front();
  EXPECT_EQ(model.settings().name, "RoboCup");
  EXPECT_FLOAT_EQ(model.settings().stepLength, 0.012f);
  EXPECT_EQ(model.files().size(), 6u); // the scene, Field, Goal, Ball, LineUps, Robot
}

TEST(ShippedScenesTest, Game5vs5HasFiveRobotsPerTeamInTheirColours)
{
  const SceneModel model = loadScene("Game5vs5.ros2");
  const FieldDimensions fd = loadFieldDimensions();
  ASSERT_EQ(model.robots().size(), 10u);
  int perTeam[2] = {0, 0};
  std::set<std::pair<int, int>> positions;
  for(const SceneRobot& robot : model.robots())
  {
    SCOPED_TRACE(robot.name);
    ASSERT_TRUE(robot.team == 0 || robot.team == 1);
    ++perTeam[robot.team];
    EXPECT_EQ(robot.name, "robot" + std::to_string(robot.team * 20 + robot.playerNumber));
    EXPECT_EQ(robot.teamColor, robot.team == 0 ? "red" : "blue");

    // The jersey shows the team colour.
    const SceneAppearance* jersey = appearanceAt(model, "RoboCup.robots." + robot.name + ".jersey");
    ASSERT_NE(jersey, nullptr);
    if(robot.team == 0)
      EXPECT_GT(jersey->surface.diffuseColor.r, jersey->surface.diffuseColor.b);
    else
      EXPECT_GT(jersey->surface.diffuseColor.b, jersey->surface.diffuseColor.r);

    // Start poses: on the carpet, on the own half, standing upright, facing the field.
    const Vector3f& p = robot.startPose.translation;
    EXPECT_TRUE(fd.isInsideCarpet(Vector2f(p.x() / mm, p.y() / mm)));
    EXPECT_LE(std::abs(p.y() / mm), fd.yPosLeftSideline + 1.f);
    if(robot.team == 0)
      EXPECT_LT(p.x(), 0.f);
    else
      EXPECT_GT(p.x(), 0.f);
    EXPECT_NEAR(p.z(), 0.32f, 1e-4f);
    EXPECT_NEAR(robot.startPose.rotation.getZAngle(), -static_cast<float>(M_PI) / 2.f, 1e-4f);
    EXPECT_NEAR(robot.startPose.rotation.getXAngle(), 0.f, 1e-4f);
    positions.emplace(static_cast<int>(std::lround(p.x() / mm)), static_cast<int>(std::lround(p.y() / mm)));

    // A rigid NAO-like robot with two cameras and a plausible mass.
    EXPECT_EQ(model.bodyCount(robot.object), 1);
    EXPECT_NEAR(model.subtreeMass(robot.object), 5.3f, 0.01f);
    EXPECT_EQ(model.objects()[robot.object].sensors.size(), 2u);
  }
  EXPECT_EQ(perTeam[0], 5);
  EXPECT_EQ(perTeam[1], 5);
  EXPECT_EQ(positions.size(), 10u); // all distinct
  // The goalkeepers stand nearest to their own goals.
  EXPECT_LT(model.robots().front().startPose.translation.x(), model.robots()[1].startPose.translation.x());
  EXPECT_EQ(model.robots()[5].name, "robot21");
  EXPECT_GT(model.robots()[5].startPose.translation.x(), model.robots()[6].startPose.translation.x());
}

TEST(ShippedScenesTest, Game5vs5HasOneBallOnTheCentreMark)
{
  const SceneModel model = loadScene("Game5vs5.ros2");
  ASSERT_TRUE(model.ball().has_value());
  EXPECT_FLOAT_EQ(model.ball()->radius, 0.05f);
  EXPECT_NEAR(model.ball()->mass, 0.044f, 1e-6f);
  EXPECT_FLOAT_EQ(model.ball()->friction, 0.3f);
  EXPECT_FLOAT_EQ(model.ball()->rollingFriction, 0.3f);
  EXPECT_TRUE(model.ball()->startPose.translation.isApprox(Vector3f(0.f, 0.f, 0.05f)));
  EXPECT_EQ(model.findObject("RoboCup.balls.ball"), model.ball()->object);
  const int balls = model.findObject("RoboCup.balls");
  ASSERT_GE(balls, 0);
  EXPECT_EQ(model.objects()[balls].objects.size(), 1u);
}

TEST(ShippedScenesTest, Game5vs5HasFieldLights)
{
  const SceneModel model = loadScene("Game5vs5.ros2");
  ASSERT_EQ(model.lights().size(), 4u);
  for(const SceneLight& light : model.lights())
  {
    EXPECT_EQ(light.kind, SceneLight::point);
    EXPECT_GT(light.position.z(), 3.f);
    EXPECT_LE(std::abs(light.position.x()), 4.5f);
    EXPECT_LE(std::abs(light.position.y()), 3.f);
  }
}

TEST(ShippedScenesTest, Game5vs5FieldMatchesFieldDimensions)
{
  const SceneModel model = loadScene("Game5vs5.ros2");
  const FieldDimensions fd = loadFieldDimensions();

  // The carpet: its top at z = 0, as large as the field borders.
  const SceneGeometry* carpet = geometryAt(model, "RoboCup.field.carpet");
  ASSERT_NE(carpet, nullptr);
  EXPECT_EQ(carpet->kind, SceneGeometry::box);
  EXPECT_NEAR(carpet->depth, (fd.xPosOpponentFieldBorder - fd.xPosOwnFieldBorder) * mm, 1e-5f);
  EXPECT_NEAR(carpet->width, (fd.yPosLeftFieldBorder - fd.yPosRightFieldBorder) * mm, 1e-5f);
  EXPECT_NEAR(carpet->pose.translation.z() + carpet->height / 2.f, 0.f, 1e-6f);
  ASSERT_GE(carpet->material, 0);
  EXPECT_EQ(model.materials()[carpet->material].name, "fieldCarpet");

  // The goal posts of both goals.
  struct Post
  {
    const char* path;
    float x, y;
  };
  const Post posts[] = {
    {"RoboCup.field.opponentGoal.leftPost", fd.xPosOpponentGoalPost, fd.yPosLeftGoal},
    {"RoboCup.field.opponentGoal.rightPost", fd.xPosOpponentGoalPost, fd.yPosRightGoal},
    {"RoboCup.field.ownGoal.leftPost", fd.xPosOwnGoalPost, fd.yPosRightGoal}, // left as seen from the field
    {"RoboCup.field.ownGoal.rightPost", fd.xPosOwnGoalPost, fd.yPosLeftGoal},
  };
  for(const Post& post : posts)
  {
    SCOPED_TRACE(post.path);
    const SceneGeometry* geometry = geometryAt(model, post.path);
    ASSERT_NE(geometry, nullptr);
    EXPECT_EQ(geometry->kind, SceneGeometry::cylinder);
    EXPECT_NEAR(geometry->radius, fd.goalPostRadius * mm, 1e-6f);
    EXPECT_NEAR(geometry->height, fd.goalHeight * mm, 1e-6f);
    EXPECT_NEAR(geometry->pose.translation.x(), post.x * mm, 1e-5f);
    EXPECT_NEAR(geometry->pose.translation.y(), post.y * mm, 1e-5f);
    EXPECT_NEAR(geometry->pose.translation.z(), fd.goalHeight * mm / 2.f, 1e-5f);
  }
  for(const char* path : {"RoboCup.field.opponentGoal.crossbar", "RoboCup.field.ownGoal.crossbar"})
  {
    SCOPED_TRACE(path);
    const SceneGeometry* crossbar = geometryAt(model, path);
    ASSERT_NE(crossbar, nullptr);
    EXPECT_NEAR(crossbar->radius, fd.crossBarRadius * mm, 1e-6f);
    EXPECT_NEAR(crossbar->pose.translation.z() + crossbar->radius, fd.goalHeight * mm, 1e-5f);
    EXPECT_NEAR(crossbar->pose.translation.y(), 0.f, 1e-5f);
    // Its axis (local z) lies along the y axis of the field.
    EXPECT_NEAR(std::abs((crossbar->pose.rotation * Vector3f::UnitZ()).y()), 1.f, 1e-5f);
  }
  const SceneGeometry* backNet = geometryAt(model, "RoboCup.field.opponentGoal.backNet");
  ASSERT_NE(backNet, nullptr);
  EXPECT_NEAR(backNet->pose.translation.x(), fd.xPosOpponentGoal * mm, 1e-5f);

  // The lines.
  struct Line
  {
    const char* name;
    float x, y, depth, width;
  };
  const float w = fd.fieldLinesWidth;
  const Line lines[] = {
    {"leftSideline", 0.f, fd.yPosLeftSideline, fd.xPosOpponentGroundLine - fd.xPosOwnGroundLine + w, w},
    {"rightSideline", 0.f, fd.yPosRightSideline, fd.xPosOpponentGroundLine - fd.xPosOwnGroundLine + w, w},
    {"ownGroundLine", fd.xPosOwnGroundLine, 0.f, w, fd.yPosLeftSideline - fd.yPosRightSideline + w},
    {"opponentGroundLine", fd.xPosOpponentGroundLine, 0.f, w, fd.yPosLeftSideline - fd.yPosRightSideline + w},
    {"halfwayLine", fd.xPosHalfWayLine, 0.f, w, fd.yPosLeftSideline - fd.yPosRightSideline + w},
    {"opponentPenaltyAreaFront", fd.xPosOpponentPenaltyArea, 0.f, w, fd.yPosLeftPenaltyArea - fd.yPosRightPenaltyArea + w},
    {"ownPenaltyAreaFront", fd.xPosOwnPenaltyArea, 0.f, w, fd.yPosLeftPenaltyArea - fd.yPosRightPenaltyArea + w},
    {"opponentPenaltyAreaLeft", (fd.xPosOpponentGroundLine + fd.xPosOpponentPenaltyArea) / 2.f, fd.yPosLeftPenaltyArea, fd.xPosOpponentGroundLine - fd.xPosOpponentPenaltyArea + w, w},
    {"opponentGoalAreaFront", fd.xPosOpponentGoalArea, 0.f, w, fd.yPosLeftGoalArea - fd.yPosRightGoalArea + w},
    {"ownGoalAreaRight", (fd.xPosOwnGroundLine + fd.xPosOwnGoalArea) / 2.f, fd.yPosRightGoalArea, fd.xPosOwnGoalArea - fd.xPosOwnGroundLine + w, w},
    {"opponentPenaltyMarkX", fd.xPosOpponentPenaltyMark, 0.f, fd.penaltyMarkSize, w},
    {"ownPenaltyMarkY", fd.xPosOwnPenaltyMark, 0.f, w, fd.penaltyMarkSize},
  };
  for(const Line& line : lines)
  {
    SCOPED_TRACE(line.name);
    const SceneAppearance* box = appearanceAt(model, std::string("RoboCup.field.") + line.name);
    ASSERT_NE(box, nullptr);
    EXPECT_EQ(box->kind, SceneAppearance::box);
    EXPECT_NEAR(box->pose.translation.x(), line.x * mm, 1e-5f);
    EXPECT_NEAR(box->pose.translation.y(), line.y * mm, 1e-5f);
    EXPECT_NEAR(box->depth, line.depth * mm, 1e-5f);
    EXPECT_NEAR(box->width, line.width * mm, 1e-5f);
  }

  // The centre circle: a ring mesh whose vertices lie half a line width inside and outside its radius.
  const SceneAppearance* circle = appearanceAt(model, "RoboCup.field.centerCircle");
  ASSERT_NE(circle, nullptr);
  ASSERT_GE(circle->mesh, 0);
  const SceneMesh& ring = model.meshes()[circle->mesh];
  EXPECT_EQ(ring.triangles.size(), 128u);
  for(const Vector3f& v : ring.vertices)
  {
    const float r = v.head<2>().norm() / mm;
    EXPECT_TRUE(std::abs(r - (fd.centerCircleRadius - w / 2.f)) < 0.1f || std::abs(r - (fd.centerCircleRadius + w / 2.f)) < 0.1f) << r;
  }
  // Every face points up.
  for(const SceneMesh::Triangle& t : ring.triangles)
  {
    const Vector3f& a = ring.vertices[t.vertices[0]];
    const Vector3f& b = ring.vertices[t.vertices[1]];
    const Vector3f& c = ring.vertices[t.vertices[2]];
    EXPECT_GT((b - a).cross(c - a).z(), 0.f);
  }
}

TEST(ShippedScenesTest, RobotModelStaysSmall)
{
  const SceneModel model = loadScene("Game5vs5.ros2");
  const int robot = model.robots().front().object;
  // Primitives only (no meshes): between one and three thousand triangles once tessellated.
  std::size_t tessellated = 0;
  for(const SceneAppearance& appearance : model.appearances())
    if(appearance.object == robot)
    {
      EXPECT_LT(appearance.mesh, 0);
      tessellated += PrimitiveTessellation::triangleCount(appearance.kind);
    }
  EXPECT_EQ(model.triangleCount(robot), tessellated);
  EXPECT_GT(tessellated, 1000u);
  EXPECT_LT(tessellated, 3000u);
}

TEST(ShippedScenesTest, Game1vs1HasOneRobotPerTeam)
{
  const SceneModel model = loadScene("Game1vs1.ros2");
  EXPECT_TRUE(model.warnings().empty()) << model.warnings().front();
  ASSERT_EQ(model.robots().size(), 2u);
  EXPECT_EQ(model.robots()[0].name, "robot1");
  EXPECT_EQ(model.robots()[0].team, 0);
  EXPECT_EQ(model.robots()[0].teamColor, "red");
  EXPECT_LT(model.robots()[0].startPose.translation.x(), 0.f);
  EXPECT_EQ(model.robots()[1].name, "robot21");
  EXPECT_EQ(model.robots()[1].team, 1);
  EXPECT_EQ(model.robots()[1].playerNumber, 1);
  EXPECT_EQ(model.robots()[1].teamColor, "blue");
  EXPECT_GT(model.robots()[1].startPose.translation.x(), 0.f);
  ASSERT_TRUE(model.ball().has_value());
  EXPECT_FLOAT_EQ(model.ball()->radius, 0.05f);
  EXPECT_EQ(model.lights().size(), 4u);
  EXPECT_NE(model.find("RoboCup.field.carpet"), std::nullopt);
}
