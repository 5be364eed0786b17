/**
 * @file SceneLoaderTest.cpp
 *
 * Tests of the scene semantics one by one: includes, ref with attribute merge and child
 * override, Set scoping, placeholders, poses, meshes, paths and the simulator's queries.
 */

#include "Unit/Simulation/Scene/SceneTestSupport.h"

using namespace SceneTest;

namespace
{
  void expectNear(const Vector3f& actual, const Vector3f& expected, float tolerance = 1e-5f)
  {
    EXPECT_NEAR(actual.x(), expected.x(), tolerance);
    EXPECT_NEAR(actual.y(), expected.y(), tolerance);
    EXPECT_NEAR(actual.z(), expected.z(), tolerance);
  }

  const SceneObject& object(const SceneModel& model, const std::string& path)
  {
    const int index = model.findObject(path);
    EXPECT_GE(index, 0) << path;
    return model.objects()[std::max(index, 0)];
  }

  const char* const surface = "<Surface diffuseColor=\"#fff\"/>";
}

TEST(SceneLoaderTest, SceneAttributesAndDefaults)
{
  const SceneModel defaults = load(scene(""));
  EXPECT_EQ(defaults.settings().name, "S");
  EXPECT_FLOAT_EQ(defaults.settings().stepLength, 0.01f);
  EXPECT_FLOAT_EQ(defaults.settings().gravity, -9.80665f);
  EXPECT_TRUE(defaults.settings().bodyCollisions);
  EXPECT_TRUE(defaults.warnings().empty());

  const SceneModel model = load("<Simulation><Scene name=\"RoboCup\" controller=\"SimulatedNao\" stepLength=\"0.012\" gravity=\"-9810mm/s^2\" "
                                "bodyCollisions=\"off\" color=\"rgb(65%, 65%, 70%)\" ERP=\"0.8\" CFM=\"0.001\"/></Simulation>");
  EXPECT_EQ(model.settings().controller, "SimulatedNao");
  EXPECT_FLOAT_EQ(model.settings().stepLength, 0.012f);
  EXPECT_FLOAT_EQ(model.settings().gravity, -9.81f);
  EXPECT_FALSE(model.settings().bodyCollisions);
  EXPECT_FLOAT_EQ(model.settings().backgroundColor.b, 0.7f);
  ASSERT_EQ(model.warnings().size(), 2u);
  EXPECT_EQ(model.warnings()[0], "main.ros2:1: attribute 'ERP' of <Scene> is used only by another physics engine; skipped");
  EXPECT_EQ(model.objects()[0].kind, SceneObject::scene);
  EXPECT_EQ(model.objects()[0].path, "RoboCup");
}

TEST(SceneLoaderTest, IncludesAreRelativeToTheIncludingFile)
{
  const Files files = {
    {"main.ros2", "<Simulation><Include href=\"Includes/a.rsi2\"/><Scene name=\"S\"><Compound ref=\"fromB\"/></Scene></Simulation>"},
    {"Includes/a.rsi2", "<Simulation><Include href=\"Sub/b.rsi2\"/><Include href=\"./Sub/../Sub/b.rsi2\"/></Simulation>"},
    {"Includes/Sub/b.rsi2", "<Simulation><Compound name=\"fromB\"/></Simulation>"},
  };
  const SceneModel model = load(files);
  EXPECT_GE(model.findObject("S.fromB"), 0);
  // A file included a second time (not in a cycle) is read once.
  EXPECT_EQ(model.files(), (std::vector<std::string>{"main.ros2", "Includes/a.rsi2", "Includes/Sub/b.rsi2"}));
  EXPECT_TRUE(model.warnings().empty());
}

TEST(SceneLoaderTest, MacrosAreKeyedByTypeAndName)
{
  const SceneModel model = load(scene("<Compound ref=\"x\"/><Appearance ref=\"x\"/>",
    "<Compound name=\"x\"><Appearance name=\"inCompound\"/></Compound><Appearance name=\"x\"><Appearance name=\"inAppearance\"/></Appearance>"));
  EXPECT_EQ(model.find("S.x.inCompound")->kind, ScenePathTarget::appearance);
  EXPECT_EQ(model.find("S.x")->kind, ScenePathTarget::object); // The first element with the path keeps it.
  EXPECT_EQ(model.appearances().size(), 3u);
}

TEST(SceneLoaderTest, RefMergesAttributesInstanceFirst)
{
  const SceneModel model = load(scene("<Body ref=\"ball\"/><Body ref=\"ball\" name=\"other\"/>",
    "<Body name=\"ball\" collideWithParent=\"true\"><SphereMass value=\"45g\" radius=\"5cm\"/></Body>"));
  EXPECT_TRUE(object(model, "S.ball").collideWithParent);
  EXPECT_TRUE(object(model, "S.other").collideWithParent);
  EXPECT_FLOAT_EQ(object(model, "S.other").mass, 0.045f);
}

TEST(SceneLoaderTest, RefChainsMergeAlongTheChain)
{
  const SceneModel model = load(scene("<SphereAppearance ref=\"a\"/>",
    "<SphereAppearance name=\"a\" ref=\"b\" radius=\"2cm\"/><SphereAppearance name=\"b\" radius=\"1m\">" + std::string(surface) + "</SphereAppearance>"));
  ASSERT_EQ(model.appearances().size(), 1u);
  EXPECT_FLOAT_EQ(model.appearances()[0].radius, 0.02f);
  EXPECT_EQ(model.appearances()[0].name, "a");
  EXPECT_TRUE(model.appearances()[0].hasSurface);
}

TEST(SceneLoaderTest, InstanceChildOverridesTheMacrosFirstOfItsClass)
{
  const SceneModel model = load(scene("<Compound ref=\"m\" name=\"i\"><Translation x=\"1\"/></Compound>",
    "<Compound name=\"m\"><Translation x=\"5\" y=\"7\"/><Rotation z=\"90degree\"/></Compound>"));
  const SceneObject& compound = object(model, "S.i");
  // Whole-element override: y is not taken from the macro's Translation; its Rotation stays.
  expectNear(compound.pose.translation, Vector3f(1.f, 0.f, 0.f));
  expectNear(compound.pose.rotation * Vector3f::UnitX(), Vector3f::UnitY());
}

TEST(SceneLoaderTest, RepeatableChildrenAccumulateInstanceFirst)
{
  const SceneModel model = load(scene("<Compound ref=\"m\" name=\"i\"><Appearance name=\"own\"/></Compound>",
    "<Compound name=\"m\"><Appearance name=\"fromMacro1\"/><Appearance name=\"fromMacro2\"/></Compound>"));
  const SceneObject& compound = object(model, "S.i");
  ASSERT_EQ(compound.appearances.size(), 3u);
  EXPECT_EQ(model.appearances()[compound.appearances[0]].name, "own");
  EXPECT_EQ(model.appearances()[compound.appearances[2]].name, "fromMacro2");
}

TEST(SceneLoaderTest, SetFirstWinsAndInstanceOverridesMacroDefault)
{
  const std::string macros = "<Compound name=\"robot\"><Set name=\"Color\" value=\"black\"/><Appearance name=\"$Color\"/></Compound>";
  const SceneModel model = load(scene("<Compound ref=\"robot\" name=\"a\"/>"
                                      "<Compound ref=\"robot\" name=\"b\"><Set name=\"Color\" value=\"blue\"/><Set name=\"Color\" value=\"red\"/></Compound>",
    macros));
  EXPECT_EQ(model.find("S.a.black")->kind, ScenePathTarget::appearance);
  EXPECT_TRUE(model.find("S.b.blue"));
  EXPECT_FALSE(model.find("S.b.red"));
  EXPECT_FALSE(model.find("S.b.black"));
  EXPECT_EQ(model.variable(model.findObject("S.b"), "Color"), std::optional<std::string>("blue"));
}

TEST(SceneLoaderTest, SetScopesNestAndInnerScopesShadow)
{
  const SceneModel model = load(scene("<Set name=\"v\" value=\"outer\"/><Compound name=\"c\"><Appearance name=\"$v\"/>"
                                      "<Compound name=\"d\"><Set name=\"v\" value=\"inner\"/><Appearance name=\"$v\"/></Compound></Compound>"
                                      "<Appearance name=\"after$v\"/>"));
  EXPECT_TRUE(model.find("S.c.outer"));
  EXPECT_TRUE(model.find("S.c.d.inner"));
  EXPECT_TRUE(model.find("S.afterouter"));
}

TEST(SceneLoaderTest, PlaceholderForms)
{
  const SceneModel model = load(scene("<Set name=\"a\" value=\"X\"/><Set name=\"b_2\" value=\"Y\"/>"
                                      "<Appearance name=\"p$a.q\"/><Appearance name=\"$(a)z\"/><Appearance name=\"${b_2}w\"/>"
                                      "<Appearance name=\"$undefined-$(nope)-${none}\"/><Appearance name=\"cost$\"/><Appearance name=\"$(open\"/>"));
  EXPECT_TRUE(model.find("S.pX.q"));
  EXPECT_TRUE(model.find("S.Xz"));
  EXPECT_TRUE(model.find("S.Yw"));
  EXPECT_TRUE(model.find("S.$undefined-$(nope)-${none}"));
  EXPECT_TRUE(model.find("S.cost$"));
  EXPECT_TRUE(model.find("S.$(open"));
}

TEST(SceneLoaderTest, PlaceholdersInRefAndInNumbers)
{
  const SceneModel model = load(scene("<Set name=\"team\" value=\"blue\"/><Set name=\"size\" value=\"30\"/>"
                                      "<BoxAppearance width=\"${size}mm\" height=\"1\" depth=\"1\"><Surface ref=\"nao-$team\"/></BoxAppearance>",
    "<Surface name=\"nao-blue\" diffuseColor=\"#00f\"/><Surface name=\"nao-red\" diffuseColor=\"#f00\"/>"));
  ASSERT_EQ(model.appearances().size(), 1u);
  EXPECT_FLOAT_EQ(model.appearances()[0].width, 0.03f);
  EXPECT_FLOAT_EQ(model.appearances()[0].surface.diffuseColor.b, 1.f);
  EXPECT_FLOAT_EQ(model.appearances()[0].surface.diffuseColor.r, 0.f);
}

TEST(SceneLoaderTest, PosesComposeParentTranslationRotation)
{
  const SceneModel model = load(scene("<Compound name=\"a\"><Rotation z=\"90degree\"/><Translation x=\"1\"/>"
                                      "<Compound name=\"b\"><Translation x=\"2\"/><Rotation x=\"90degree\" y=\"90degree\"/></Compound></Compound>"));
  const SceneObject& a = object(model, "S.a");
  expectNear(a.pose.translation, Vector3f(1.f, 0.f, 0.f)); // T first, then R: the order in the file does not matter.
  const SceneObject& b = object(model, "S.a.b");
  expectNear(b.pose.translation, Vector3f(1.f, 2.f, 0.f));
  const Matrix3f expected = RotationMatrix::aroundZ(pi_2) * RotationMatrix::aroundZ(0.f) * RotationMatrix::aroundY(pi_2) * RotationMatrix::aroundX(pi_2);
  EXPECT_TRUE(Matrix3f(b.pose.rotation).isApprox(expected, 1e-5f));
  expectNear(b.localPose.translation, Vector3f(2.f, 0.f, 0.f));
}

TEST(SceneLoaderTest, HingesWithAxisDeflectionAndMotor)
{
  const SceneModel model = load(scene(massBody("torso", "<Hinge name=\"HeadYaw\"><Translation z=\"0.1\"/>"
                                                        "<Axis z=\"2\"><Deflection min=\"-90degree\" max=\"90degree\" init=\"90degree\"/>"
                                                        "<ServoMotor maxVelocity=\"360degree/s\" maxForce=\"2N\" p=\"5\" i=\"0.1\"/></Axis>" +
      massBody("Head", "<Appearance name=\"eye\"><Translation x=\"1\"/></Appearance>") + "</Hinge>")));
  ASSERT_EQ(model.joints().size(), 1u);
  const SceneJoint& joint = model.joints()[0];
  EXPECT_EQ(joint.path, "S.torso.HeadYaw");
  expectNear(joint.axis, Vector3f::UnitZ());
  EXPECT_FLOAT_EQ(joint.min, -pi_2);
  EXPECT_FLOAT_EQ(joint.init, pi_2);
  EXPECT_EQ(joint.motor.kind, SceneMotor::servo);
  EXPECT_FLOAT_EQ(joint.motor.maxVelocity, pi2);
  EXPECT_FLOAT_EQ(joint.motor.p, 5.f);
  const SceneObject& head = object(model, "S.torso.HeadYaw.Head");
  EXPECT_EQ(head.joint, 0);
  EXPECT_EQ(model.objects()[head.parent].name, "torso");
  // The init deflection turns the subtree: the eye at x = 1 in the head is now at y = 1.
  const SceneAppearance& eye = model.appearances()[model.find("S.torso.HeadYaw.Head.eye")->index];
  expectNear(eye.pose.translation, Vector3f(0.f, 1.f, 0.1f));
  EXPECT_EQ(model.bodyCount(0), 2);
  EXPECT_EQ(model.jointCount(0), 1);
}

TEST(SceneLoaderTest, ServoDelayOfTheNewerEngineIsSkippedWithAWarning)
{
  const SceneModel model = load(scene(massBody("torso", "<Hinge name=\"Knee\"><Axis y=\"1\">"
                                                        "<ServoMotor maxVelocity=\"15\" maxForce=\"15\" p=\"50\" d=\"3\" delay=\"0.01\"/></Axis>" +
      massBody("Shin") + "</Hinge>")));
  ASSERT_EQ(model.joints().size(), 1u);
  EXPECT_FLOAT_EQ(model.joints()[0].motor.p, 50.f);
  ASSERT_EQ(model.warnings().size(), 1u);
  EXPECT_EQ(model.warnings()[0], "main.ros2:3: attribute 'delay' of <ServoMotor> is used only by another physics engine; skipped");
}

TEST(SceneLoaderTest, MassesCombineIntoTheBody)
{
  const SceneModel model = load(scene("<Body name=\"b\"><BoxMass value=\"1\" width=\"1\" height=\"1\" depth=\"1\"><Translation x=\"1\"/></BoxMass>"
                                      "<SphereMass value=\"3kg\" radius=\"0.5\"><Translation x=\"-1\"/></SphereMass>"
                                      "<InertiaMatrixMass value=\"1000g\" x=\"2m\" ixx=\"1\" iyy=\"1\" izz=\"1\"/></Body>"));
  const SceneObject& body = object(model, "S.b");
  EXPECT_FLOAT_EQ(body.mass, 5.f);
  expectNear(body.centerOfMass, Vector3f(0.f, 0.f, 0.f));
  // Box about its centre 1/6, sphere 0.3, matrix 1, plus parallel axes (y: 1·1 + 3·1 + 1·4).
  EXPECT_NEAR(body.inertia(1, 1), 1.f / 6.f + 0.3f + 1.f + 8.f, 1e-4f);
  EXPECT_NEAR(body.inertia(0, 0), 1.f / 6.f + 0.3f + 1.f, 1e-4f);
}

TEST(SceneLoaderTest, GeometriesMaterialsAndFriction)
{
  const std::string macros = "<Material name=\"ballPlastic\"><Friction material=\"carpet\" value=\"0.4\"/><RollingFriction material=\"carpet\" value=\"0.3\"/></Material>"
                             "<Material name=\"carpet\"><Friction material=\"ballPlastic\" value=\"0.6\"/></Material>";
  const SceneModel model = load(scene("<Compound name=\"field\"><BoxGeometry width=\"6m\" height=\"1cm\" depth=\"9m\" color=\"#0f0\"><Material ref=\"carpet\"/></BoxGeometry></Compound>" +
      massBody("b", "<SphereGeometry radius=\"5cm\"><Material ref=\"ballPlastic\"/><Translation z=\"1\"/></SphereGeometry>"
                    "<SphereGeometry radius=\"1cm\"><Material ref=\"ballPlastic\"/></SphereGeometry>"),
    macros));
  ASSERT_EQ(model.geometries().size(), 3u);
  const SceneGeometry& box = model.geometries()[0];
  EXPECT_FLOAT_EQ(box.depth, 9.f);
  EXPECT_FLOAT_EQ(box.width, 6.f);
  EXPECT_TRUE(box.hasColor);
  EXPECT_EQ(model.materials().size(), 2u); // Named materials are shared by their instances.
  const int plastic = model.findMaterial("ballPlastic");
  const int carpet = model.findMaterial("carpet");
  EXPECT_FLOAT_EQ(model.friction(plastic, carpet), 0.5f);
  EXPECT_FLOAT_EQ(model.friction(carpet, plastic), 0.5f);
  EXPECT_FLOAT_EQ(model.rollingFriction(plastic, carpet), 0.3f);
  EXPECT_FLOAT_EQ(model.friction(plastic, -1), 1.f);
  expectNear(model.geometries()[1].pose.translation, Vector3f(0.f, 0.f, 1.f));
}

TEST(SceneLoaderTest, PrimitiveAppearancesAndSurfaces)
{
  const SceneModel model = load(scene("<Compound name=\"c\"><CylinderAppearance name=\"cyl\" radius=\"10mm\" height=\"2cm\">"
                                      "<Surface diffuseColor=\"#ff0000\" specularColor=\"rgb(50%,50%,50%)\" shininess=\"30\" diffuseTexture=\"../Textures/t.png\"/>"
                                      "<CapsuleAppearance radius=\"1\" height=\"3\"><Surface diffuseColor=\"#00f\" ambientColor=\"#0f0\" emissionColor=\"#111\"/></CapsuleAppearance>"
                                      "</CylinderAppearance></Compound>"));
  ASSERT_EQ(model.appearances().size(), 2u);
  const SceneAppearance& cylinder = model.appearances()[0];
  EXPECT_FLOAT_EQ(cylinder.radius, 0.01f);
  EXPECT_FLOAT_EQ(cylinder.height, 0.02f);
  EXPECT_FLOAT_EQ(cylinder.surface.ambientColor.r, 1.f); // Defaults to the diffuse colour.
  EXPECT_FLOAT_EQ(cylinder.surface.shininess, 30.f);
  EXPECT_EQ(cylinder.surface.diffuseTexture, "../Textures/t.png");
  EXPECT_EQ(cylinder.children, std::vector<int>{1});
  EXPECT_FLOAT_EQ(model.appearances()[1].surface.ambientColor.g, 1.f);
}

TEST(SceneLoaderTest, ComplexAppearanceTextListsWithCommentsAndUnit)
{
  const SceneModel model = load(scene("<ComplexAppearance name=\"m\">" + std::string(surface) +
    "<Vertices unit=\"mm\"># corner vertices\n0 0 0\n1000 0 0 # x\n0 1000 0\n</Vertices>"
    "<Triangles>0 1 2 # one face\n</Triangles></ComplexAppearance>"));
  ASSERT_EQ(model.meshes().size(), 1u);
  const SceneMesh& mesh = model.meshes()[0];
  ASSERT_EQ(mesh.vertices.size(), 3u);
  expectNear(mesh.vertices[1], Vector3f(1.f, 0.f, 0.f));
  ASSERT_EQ(mesh.triangles.size(), 1u);
  EXPECT_TRUE(mesh.smoothNormals);
  expectNear(mesh.normals[0], Vector3f::UnitZ());
}

TEST(SceneLoaderTest, QuadsAreSplitAsSimRobotDoes)
{
  const SceneModel model = load(scene("<ComplexAppearance>" + std::string(surface) + "<Vertices>0 0 0 1 0 0 1 1 0 0 1 0</Vertices>"
                                                                                     "<Quads>0 1 2 3</Quads><Triangles>3 2 1</Triangles></ComplexAppearance>"));
  const SceneMesh& mesh = model.meshes()[0];
  ASSERT_EQ(mesh.triangles.size(), 3u);
  EXPECT_EQ(mesh.triangles[0].vertices, (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(mesh.triangles[1].vertices, (std::array<int, 3>{2, 3, 0}));
  EXPECT_EQ(mesh.triangles[2].vertices, (std::array<int, 3>{3, 2, 1}));
  EXPECT_EQ(model.triangleCount(), 3u);
}

TEST(SceneLoaderTest, InterleavedNormalIndices)
{
  const SceneModel model = load(scene("<ComplexAppearance>" + std::string(surface) + "<Vertices>0 0 0 1 0 0 1 1 0 0 1 0</Vertices>"
                                                                                     "<Normals>0 0 2  0 1 0</Normals><Triangles>0 1 1 1 2 0</Triangles><Quads>0 0 1 0 2 1 3 1</Quads>"
                                                                                     "<TexCoords>0 0 1 0 1 1 0 1</TexCoords></ComplexAppearance>"));
  const SceneMesh& mesh = model.meshes()[0];
  EXPECT_FALSE(mesh.smoothNormals);
  ASSERT_EQ(mesh.normals.size(), 2u);
  expectNear(mesh.normals[0], Vector3f::UnitZ()); // Normalised.
  ASSERT_EQ(mesh.triangles.size(), 3u);
  EXPECT_EQ(mesh.triangles[0].vertices, (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(mesh.triangles[0].normals, (std::array<int, 3>{1, 1, 0}));
  EXPECT_EQ(mesh.triangles[1].normals, (std::array<int, 3>{0, 0, 1}));
  EXPECT_EQ(mesh.triangles[2].vertices, (std::array<int, 3>{2, 3, 0}));
  EXPECT_EQ(mesh.triangles[2].normals, (std::array<int, 3>{1, 1, 0}));
  ASSERT_EQ(mesh.texCoords.size(), 4u);
  EXPECT_FLOAT_EQ(mesh.texCoords[2].y(), 1.f);
}

TEST(SceneLoaderTest, MeshesAreSharedBetweenInstances)
{
  const std::string macros = "<Vertices name=\"v\">0 0 0 1 0 0 0 1 0</Vertices>"
                             "<ComplexAppearance name=\"part\"><Surface ref=\"s-$c\"/><Vertices ref=\"v\"/><Triangles>0 1 2</Triangles></ComplexAppearance>"
                             "<Surface name=\"s-red\" diffuseColor=\"#f00\"/><Surface name=\"s-blue\" diffuseColor=\"#00f\"/>"
                             "<Compound name=\"robot\"><Set name=\"c\" value=\"red\"/><ComplexAppearance ref=\"part\"/></Compound>";
  const SceneModel model = load(scene("<Compound ref=\"robot\" name=\"r1\"/><Compound ref=\"robot\" name=\"r2\"><Set name=\"c\" value=\"blue\"/></Compound>", macros));
  ASSERT_EQ(model.appearances().size(), 2u);
  EXPECT_EQ(model.meshes().size(), 1u);
  EXPECT_EQ(model.appearances()[0].mesh, model.appearances()[1].mesh);
  EXPECT_FLOAT_EQ(model.appearances()[0].surface.diffuseColor.r, 1.f);
  EXPECT_FLOAT_EQ(model.appearances()[1].surface.diffuseColor.b, 1.f);
  EXPECT_EQ(model.triangleCount(), 2u);
}

TEST(SceneLoaderTest, LightsAndSensors)
{
  const SceneModel model = load(scene("<Light z=\"9m\" ambientColor=\"rgb(50%, 50%, 50%)\"/><PointLight x=\"1\" linearAttenuation=\"0.5\"/>"
                                      "<DirLight x=\"1\" z=\"1\"/><SpotLight z=\"3\" dirZ=\"-1\" cutoff=\"30degree\" diffuseColor=\"#808080\"/>" +
    massBody("head", "<Camera name=\"CameraTop\" imageWidth=\"640\" imageHeight=\"480\" angleX=\"56.3degree\" angleY=\"43.7degree\">"
                     "<Translation x=\"58.71mm\"/></Camera><Gyroscope name=\"gyro\"/><Accelerometer name=\"acc\"/>"
                     "<ApproxDistanceSensor name=\"sonar\" min=\"0.25\" max=\"2\" angleX=\"60degree\" angleY=\"60degree\"/>")));
  ASSERT_EQ(model.lights().size(), 4u);
  EXPECT_EQ(model.lights()[0].kind, SceneLight::point);
  EXPECT_FLOAT_EQ(model.lights()[0].position.z(), 9.f);
  EXPECT_FLOAT_EQ(model.lights()[0].ambientColor.g, 0.5f);
  EXPECT_FLOAT_EQ(model.lights()[1].linearAttenuation, 0.5f);
  EXPECT_EQ(model.lights()[2].kind, SceneLight::directional);
  expectNear(model.lights()[2].direction, Vector3f(1.f, 0.f, 1.f).normalized());
  EXPECT_EQ(model.lights()[3].kind, SceneLight::spot);
  EXPECT_NEAR(model.lights()[3].cutoff, pi / 6.f, 1e-6f);
  ASSERT_EQ(model.sensors().size(), 4u);
  const SceneSensor& camera = model.sensors()[model.find("S.head.CameraTop")->index];
  EXPECT_EQ(camera.imageWidth, 640);
  EXPECT_NEAR(camera.angleY, 43.7f * pi / 180.f, 1e-6f);
  EXPECT_NEAR(camera.pose.translation.x(), 0.05871f, 1e-6f);
  EXPECT_EQ(model.sensors()[model.find("S.head.sonar")->index].kind, SceneSensor::approxDistance);
}

TEST(SceneLoaderTest, RobotsTeamsAndBall)
{
  const std::string macros = "<Body name=\"Nao\"><Set name=\"TeamColor\" value=\"black\"/><BoxMass value=\"5\" width=\"1\" height=\"1\" depth=\"1\"/></Body>"
                             "<Material name=\"fieldCarpet\"/>"
                             "<Material name=\"ballPlastic\"><Friction material=\"fieldCarpet\" value=\"0.3\"/><RollingFriction material=\"fieldCarpet\" value=\"0.2\"/></Material>"
                             "<Body name=\"ball\"><SphereGeometry radius=\"0.05\"><Material ref=\"ballPlastic\"/></SphereGeometry><SphereMass value=\"0.045\" radius=\"0.005\"/></Body>";
  const SceneModel model = load("<Simulation>" + macros + "<Scene name=\"RoboCup\"><Compound name=\"robots\">"
                                                          "<Body ref=\"Nao\" name=\"robot21\"><Translation x=\"-4\" y=\"3\" z=\"320mm\"/><Rotation z=\"-90degree\"/><Set name=\"TeamColor\" value=\"blue\"/></Body>"
                                                          "<Body ref=\"Nao\" name=\"robot1\"><Translation x=\"4\" y=\"-3\" z=\"320mm\"/><Rotation z=\"90degree\"/><Set name=\"TeamColor\" value=\"purple\"/></Body>"
                                                          "<Body ref=\"Nao\" name=\"robot7\"/><Body ref=\"Nao\" name=\"robot22\"/><Body ref=\"Nao\" name=\"referee\"/>"
                                                          "</Compound><Compound name=\"balls\"><Body ref=\"ball\"><Translation z=\"1m\"/></Body></Compound></Scene></Simulation>");
  const std::vector<SceneRobot>& robots = model.robots();
  ASSERT_EQ(robots.size(), 4u);
  EXPECT_EQ(robots[0].name, "robot1");
  EXPECT_EQ(robots[0].team, 0);
  EXPECT_EQ(robots[0].teamColor, "purple");
  expectNear(robots[0].startPose.translation, Vector3f(4.f, -3.f, 0.32f));
  EXPECT_EQ(robots[1].name, "robot7");
  EXPECT_EQ(robots[1].team, 0); // With robot21.. in the scene, robot7 is on the first team.
  EXPECT_EQ(robots[1].teamColor, "black");
  EXPECT_EQ(robots[2].team, 1);
  EXPECT_EQ(robots[2].playerNumber, 1);
  EXPECT_EQ(robots[2].teamColor, "blue");
  EXPECT_EQ(robots[3].playerNumber, 2);
  ASSERT_TRUE(model.ball());
  EXPECT_FLOAT_EQ(model.ball()->radius, 0.05f);
  EXPECT_FLOAT_EQ(model.ball()->mass, 0.045f);
  EXPECT_FLOAT_EQ(model.ball()->friction, 0.3f);
  EXPECT_FLOAT_EQ(model.ball()->rollingFriction, 0.2f);
  EXPECT_FLOAT_EQ(model.ball()->startPose.translation.z(), 1.f);
  EXPECT_EQ(model.objects()[model.ball()->object].path, "RoboCup.balls.ball");
}

TEST(SceneLoaderTest, SecondTeamFromSevenWithoutRobot21)
{
  const SceneModel model = load("<Simulation>" + massBody("Nao") + "<Scene name=\"R\"><Compound name=\"robots\">"
                                                                   "<Body ref=\"Nao\" name=\"robot1\"/><Body ref=\"Nao\" name=\"robot7\"/><Body ref=\"Nao\" name=\"robot11\"/></Compound></Scene></Simulation>");
  ASSERT_EQ(model.robots().size(), 3u);
  EXPECT_EQ(model.robots()[0].team, 0);
  EXPECT_EQ(model.robots()[1].team, 1);
  EXPECT_EQ(model.robots()[2].playerNumber, 5);
}

TEST(SceneLoaderTest, TestDataSceneFromDisk)
{
  const SceneModel model = SceneLoader::load(MCSDA_SOURCE_DIR "/Tests/Data/Scenes/TwoRobots.ros2");
  EXPECT_EQ(model.robots().size(), 2u);
  EXPECT_TRUE(model.ball());
  EXPECT_EQ(model.meshes().size(), 1u);
  EXPECT_EQ(model.triangleCount(), 2u * 12u + 480u); // Two robot meshes, the ball's sphere.
  EXPECT_EQ(model.lights().size(), 1u);
  EXPECT_TRUE(model.warnings().empty());
}
