/**
 * @file SceneErrorTest.cpp
 *
 * Malformed scenes: each gives one precise "file:line: message", never a crash or a hang.
 */

#include "Unit/Simulation/Scene/SceneTestSupport.h"
#include "Tools/Messages.h"

using namespace SceneTest;

namespace
{
  const char* const surface = "<Surface diffuseColor=\"#fff\"/>";

  std::string mesh(const std::string& lists)
  {
    return scene("<ComplexAppearance>" + std::string(surface) + lists + "</ComplexAppearance>");
  }
}

TEST(SceneErrorTest, MalformedXml)
{
  EXPECT_EQ(errorOf("<Simulation>\n<Scene name=\"S\">\n</Simulation>\n"), "main.ros2:2: malformed XML: element not closed (mismatched end tag)");
  EXPECT_EQ(errorOf("<Simulation>\n<Scene name=S/>\n</Simulation>"), "main.ros2:2: malformed XML: bad attribute");
  EXPECT_EQ(errorOf("<Simulation>\n<!-- never closed\n<Scene/></Simulation>"), "main.ros2:2: malformed XML: unclosed comment");
  EXPECT_EQ(errorOf(""), "main.ros2:0: malformed XML: the document is empty");
  EXPECT_EQ(errorOf("<Simulation/>\n<Simulation/>"), "main.ros2:2: malformed XML: a second root element");
}

TEST(SceneErrorTest, WrongRootAndMissingScene)
{
  EXPECT_EQ(errorOf("<Scene name=\"S\"/>"), "main.ros2:1: the root element must be <Simulation>, not <Scene>");
  EXPECT_EQ(errorOf("<Simulation>\n</Simulation>"), "main.ros2:1: no <Scene> element in the scene or its includes");
  EXPECT_EQ(errorOf("<Simulation>\n<Scene/>\n<Scene/>\n</Simulation>"), "main.ros2:3: a second <Scene> element (the first is at main.ros2:2)");
}

TEST(SceneErrorTest, UnknownElementsAndAttributes)
{
  EXPECT_EQ(errorOf(scene("<Compound>\n<Teapot/>\n</Compound>")), "main.ros2:4: unknown element <Teapot>");
  EXPECT_EQ(errorOf(scene("<Compound colour=\"red\"/>")), "main.ros2:3: unknown attribute 'colour' of <Compound>");
  EXPECT_EQ(errorOf("<Simulation>\n<Bodyy name=\"x\"/>\n<Scene/></Simulation>"), "main.ros2:2: unknown element <Bodyy>");
}

TEST(SceneErrorTest, MisplacedElementsAndText)
{
  EXPECT_EQ(errorOf(scene("<Compound>\n<BoxMass value=\"1\" width=\"1\" height=\"1\" depth=\"1\"/></Compound>")), "main.ros2:4: <BoxMass> is not allowed in <Compound>");
  EXPECT_EQ(errorOf(scene("<Include href=\"x.rsi2\"/>")), "main.ros2:3: <Include> is not allowed in <Scene>");
  EXPECT_EQ(errorOf(scene("<Compound>\nhello\n</Compound>")), "main.ros2:4: text is not allowed in <Compound>");
  EXPECT_EQ(errorOf(scene("<Compound><Translation/>\n<Translation x=\"1\"/></Compound>")), "main.ros2:4: more than one <Translation> in <Compound>");
}

TEST(SceneErrorTest, BadUnits)
{
  EXPECT_EQ(errorOf(scene("<Compound>\n<Translation x=\"5 furlong\"/></Compound>")),
    "main.ros2:4: attribute 'x' of <Translation>: '5 furlong' is not a length (units: mm, cm, dm, m, km)");
  EXPECT_EQ(errorOf(scene("<Compound><Rotation z=\"90deg\"/></Compound>")),
    "main.ros2:3: attribute 'z' of <Rotation>: '90deg' is not an angle (units: degree, radian)");
  EXPECT_EQ(errorOf(scene("<Body><SphereMass value=\"-1kg\" radius=\"1\"/></Body>")),
    "main.ros2:3: attribute 'value' of <SphereMass>: '-1kg' is not a positive mass (units: g, kg)");
  EXPECT_EQ(errorOf("<Simulation><Scene stepLength=\"12ms\"/></Simulation>"),
    "main.ros2:1: attribute 'stepLength' of <Scene>: '12ms' is not a positive time (units: s)");
  EXPECT_EQ(errorOf(mesh("<Vertices unit=\"inch\">0 0 0</Vertices><Triangles>0 0 0</Triangles>")),
    "main.ros2:3: attribute 'unit' of <Vertices>: 'inch' is not a length unit (mm, cm, dm, m, km)");
  EXPECT_EQ(errorOf(scene("<Compound><SphereAppearance radius=\"-1\">" + std::string(surface) + "</SphereAppearance></Compound>")),
    "main.ros2:3: attribute 'radius' of <SphereAppearance> must not be negative");
}

TEST(SceneErrorTest, BadColorsAndBooleans)
{
  EXPECT_EQ(errorOf("<Simulation>\n<Scene color=\"#12345\"/></Simulation>"),
    "main.ros2:2: attribute 'color' of <Scene>: '#12345' is not a colour (#rgb, #rgba, #rrggbb, #rrggbbaa, rgb(r,g,b), rgba(r,g,b,a); r, g, b within [0, 255] or [0%, 100%], a within [0, 1])");
  EXPECT_EQ(errorOf(scene("<Compound><Appearance><BoxAppearance width=\"1\" height=\"1\" depth=\"1\"><Surface diffuseColor=\"rgb(300,0,0)\"/></BoxAppearance></Appearance></Compound>")),
    "main.ros2:3: attribute 'diffuseColor' of <Surface>: 'rgb(300,0,0)' is not a colour (#rgb, #rgba, #rrggbb, #rrggbbaa, rgb(r,g,b), rgba(r,g,b,a); r, g, b within [0, 255] or [0%, 100%], a within [0, 1])");
  EXPECT_EQ(errorOf(scene("<Compound><Appearance><BoxAppearance width=\"1\" height=\"1\" depth=\"1\"><Surface diffuseColor=\"rgb(500%, -5%, 0%)\"/></BoxAppearance></Appearance></Compound>")),
    "main.ros2:3: attribute 'diffuseColor' of <Surface>: 'rgb(500%, -5%, 0%)' is not a colour (#rgb, #rgba, #rrggbb, #rrggbbaa, rgb(r,g,b), rgba(r,g,b,a); r, g, b within [0, 255] or [0%, 100%], a within [0, 1])");
  EXPECT_EQ(errorOf("<Simulation><Scene bodyCollisions=\"yes\"/></Simulation>"),
    "main.ros2:1: attribute 'bodyCollisions' of <Scene>: 'yes' is not a boolean (true/1/on, false/0/off)");
  EXPECT_EQ(errorOf(scene("<Compound><Appearance><BoxAppearance width=\"1\" height=\"1\" depth=\"1\"><Surface diffuseColor=\"#fff\" shininess=\"200\"/></BoxAppearance></Appearance></Compound>")),
    "main.ros2:3: attribute 'shininess' of <Surface> must be in [0, 128]");
}

TEST(SceneErrorTest, MissingRequiredAttributesAndChildren)
{
  EXPECT_EQ(errorOf(scene("<Compound>\n<BoxGeometry width=\"1\" height=\"1\"/></Compound>")), "main.ros2:4: <BoxGeometry> needs attribute 'depth'");
  EXPECT_EQ(errorOf(scene("<Set name=\"x\"/>")), "main.ros2:3: <Set> needs attribute 'value'");
  EXPECT_EQ(errorOf(scene("<Body name=\"b\">\n<BoxGeometry width=\"1\" height=\"1\" depth=\"1\"/></Body>")), "main.ros2:3: <Body name=\"b\"> needs at least one mass");
  EXPECT_EQ(errorOf(scene(massBody("b", "<Hinge>" + massBody("c") + "</Hinge>"))), "main.ros2:3: <Hinge> needs an <Axis>");
  EXPECT_EQ(errorOf(scene(massBody("b", "<Hinge><Axis z=\"1\"/></Hinge>"))), "main.ros2:3: <Hinge> needs a <Body>");
  EXPECT_EQ(errorOf(scene("<Compound><BoxAppearance width=\"1\" height=\"1\" depth=\"1\"/></Compound>")), "main.ros2:3: <BoxAppearance> needs a <Surface>");
  EXPECT_EQ(errorOf(mesh("<Triangles>0 1 2</Triangles>")), "main.ros2:3: <ComplexAppearance> needs <Vertices>");
  EXPECT_EQ(errorOf(mesh("<Vertices>0 0 0</Vertices>")), "main.ros2:3: <ComplexAppearance> needs <Triangles> or <Quads>");
  EXPECT_EQ(errorOf(scene(massBody("b", "<Hinge><Axis/>" + massBody("c") + "</Hinge>"))), "main.ros2:3: <Axis> must not be zero");
  EXPECT_EQ(errorOf("<Simulation>\n<Include/>\n<Scene/></Simulation>"), "main.ros2:2: <Include> needs attribute 'href'");
}

TEST(SceneErrorTest, BadNumberLists)
{
  EXPECT_EQ(errorOf(mesh("<Vertices>0 0 0\n1 x 0</Vertices><Triangles>0 0 0</Triangles>")), "main.ros2:4: 'x' in <Vertices> is not a number");
  EXPECT_EQ(errorOf(mesh("<Vertices>0 0 0 1</Vertices><Triangles>0 0 0</Triangles>")), "main.ros2:3: <Vertices> has 4 numbers, not a multiple of 3");
  EXPECT_EQ(errorOf(mesh("<Vertices>0 0 0 1 0 0 0 1 0</Vertices><Triangles>0 1\n3</Triangles>")),
    "main.ros2:4: vertex index 3 in <Triangles> is out of range (3 vertices)");
  EXPECT_EQ(errorOf(mesh("<Vertices>0 0 0 1 0 0 0 1 0</Vertices><Normals>0 0 1</Normals><Triangles>0 0 1 0 2 1</Triangles>")),
    "main.ros2:3: normal index 1 in <Triangles> is out of range (1 normals)");
  EXPECT_EQ(errorOf(mesh("<Vertices>0 0 0 1 0 0 0 1 0</Vertices><Normals>0 0 1</Normals><Triangles>0 0 1 0 2</Triangles>")),
    "main.ros2:3: <Triangles> has 5 indices, not a multiple of 6 (vertex and normal index per corner)");
  EXPECT_EQ(errorOf(mesh("<Vertices>0 0 0 1 0 0 0 1 0 1 1 0</Vertices><Quads>0 1 2</Quads>")), "main.ros2:3: <Quads> has 3 indices, not a multiple of 4");
  EXPECT_EQ(errorOf(mesh("<Vertices>0 0 0 1 0 0 0 1 0</Vertices><Triangles>0 1 2.5</Triangles>")), "main.ros2:3: '2.5' in <Triangles> is not an index");
  EXPECT_EQ(errorOf(mesh("<Vertices>0 0 0 1 0 0 0 1 0</Vertices><TexCoords>0 0 1 1</TexCoords><Triangles>0 1 2</Triangles>")),
    "main.ros2:3: <TexCoords> has 4 numbers for 3 vertices (2 per vertex)");
  EXPECT_EQ(errorOf(mesh("<Vertices># only a comment\n</Vertices><Triangles>0 1 2</Triangles>")), "main.ros2:3: <Vertices> is empty");
}

TEST(SceneErrorTest, RefToNothingAndRefLoops)
{
  EXPECT_EQ(errorOf(scene("<Compound>\n<Body ref=\"Nao\"/></Compound>")), "main.ros2:4: ref to unknown <Body name=\"Nao\">");
  EXPECT_EQ(errorOf(scene("<Compound ref=\"a\"/>", "<Body name=\"a\"/>\n")), "main.ros2:4: ref to unknown <Compound name=\"a\">");
  EXPECT_EQ(errorOf(scene("<Compound ref=\"a\"/>", "<Compound name=\"a\" ref=\"b\"/>\n<Compound name=\"b\" ref=\"a\"/>\n")),
    "main.ros2:3: ref loop: <Compound name=\"a\"> -> <Compound name=\"b\"> -> <Compound name=\"a\">");
  EXPECT_EQ(errorOf(scene("<Compound ref=\"a\"/>", "<Compound name=\"a\">\n<Compound name=\"c\"><Compound ref=\"a\"/></Compound></Compound>\n")),
    "main.ros2:3: ref loop: <Compound name=\"a\"> is instantiated inside itself");
  EXPECT_EQ(errorOf(scene("<Set name=\"x\" value=\"$x\"/><Compound ref=\"$x\"/>")), "main.ros2:3: ref to unknown <Compound name=\"$x\">");
}

TEST(SceneErrorTest, IncludeCyclesAndMissingIncludes)
{
  EXPECT_EQ(errorOf(Files{{"main.ros2", "<Simulation>\n<Include href=\"Inc/missing.rsi2\"/><Scene/></Simulation>"}}),
    "main.ros2:2: cannot read the included file 'Inc/missing.rsi2'");
  EXPECT_EQ(errorOf(Files{{"main.ros2", "<Simulation><Include href=\"a.rsi2\"/><Scene/></Simulation>"},
              {"a.rsi2", "<Simulation>\n\n<Include href=\"b.rsi2\"/></Simulation>"},
              {"b.rsi2", "<Simulation>\n<Include href=\"a.rsi2\"/></Simulation>"}}),
    "b.rsi2:2: include cycle: a.rsi2 -> b.rsi2 -> a.rsi2");
  EXPECT_EQ(errorOf(Files{{"main.ros2", "<Simulation><Include href=\"main.ros2\"/><Scene/></Simulation>"}}), "main.ros2:1: include cycle: main.ros2 -> main.ros2");
  EXPECT_EQ(errorOf(Files{{"main.ros2", "<Simulation><Include href=\"a.rsi2\"/><Scene/></Simulation>"}, {"a.rsi2", "<Simulation>\n<Body/"}}),
    "a.rsi2:2: malformed XML: bad or unclosed element");
  EXPECT_THROW(load(Files{}), UnreadableFileError); // as every reader says it (Tools/Messages.h)
}

TEST(SceneErrorTest, AbsurdNestingDepth)
{
  std::string deep;
  for(int i = 0; i < 70; ++i)
    deep += "<Compound>";
  for(int i = 0; i < 70; ++i)
    deep += "</Compound>";
  EXPECT_EQ(errorOf("<Simulation><Scene>" + deep + "</Scene></Simulation>"), "main.ros2:1: elements nested deeper than 64 levels");
  std::string deeper;
  for(int i = 0; i < 200; ++i)
    deeper += "<Compound>";
  for(int i = 0; i < 200; ++i)
    deeper += "</Compound>";
  EXPECT_EQ(errorOf("<Simulation><Scene>" + deeper + "</Scene></Simulation>"), "main.ros2:1: elements nested too deeply (limit 100)");

  // Depth through a chain of macros, each nesting the next.
  std::string macros;
  for(int i = 0; i < 120; ++i)
    macros += "<Compound name=\"m" + std::to_string(i) + "\"><Compound ref=\"m" + std::to_string(i + 1) + "\"/></Compound>\n";
  macros += "<Compound name=\"m120\"/>\n";
  const std::string error = errorOf(scene("<Compound ref=\"m0\"/>", macros));
  EXPECT_NE(error.find("elements nested deeper than 100 levels through refs"), std::string::npos) << error;
}

TEST(SceneErrorTest, MacroBlowUpStopsAtTheElementLimit)
{
  // Ten levels of ten refs each would be 10^10 elements; the loader stops counting at its limit
  // (no timing here: the message proves it stopped before instantiating them all).
  std::string macros;
  for(int level = 0; level < 10; ++level)
  {
    macros += "<Compound name=\"l" + std::to_string(level) + "\">";
    for(int i = 0; i < 10; ++i)
      macros += "<Compound ref=\"l" + std::to_string(level + 1) + "\"/>";
    macros += "</Compound>\n";
  }
  macros += "<Compound name=\"l10\"/>\n";
  const std::string error = errorOf(scene("<Compound ref=\"l0\"/>", macros));
  EXPECT_NE(error.find("the scene instantiates more than 500000 elements (macro blow-up?)"), std::string::npos) << error;
}

TEST(SceneErrorTest, PlaceholderBlowUp)
{
  // Each Set doubles the previous one: 2^40 characters unless stopped.
  std::string sets = "<Set name=\"v0\" value=\"xx\"/>";
  for(int i = 1; i <= 40; ++i)
    sets += "<Set name=\"v" + std::to_string(i) + "\" value=\"$v" + std::to_string(i - 1) + "$v" + std::to_string(i - 1) + "\"/>";
  EXPECT_EQ(errorOf(scene(sets)), "main.ros2:3: attribute 'value' is longer than 65536 characters with its placeholders replaced");
}

TEST(SceneErrorTest, MoreBadValues)
{
  EXPECT_EQ(errorOf(scene(massBody("b", "<Camera imageWidth=\"64.5\" imageHeight=\"48\" angleX=\"1\" angleY=\"1\"/>"))),
    "main.ros2:3: attribute 'imageWidth' of <Camera>: '64.5' is not a positive integer");
  EXPECT_EQ(errorOf(scene(massBody("b", "<Hinge><Axis z=\"1\"><Deflection min=\"1\" max=\"-1\"/></Axis>" + massBody("c") + "</Hinge>"))),
    "main.ros2:3: <Deflection> min is greater than max");
  EXPECT_EQ(errorOf(scene(massBody("b", "<Hinge><Axis z=\"1\"><ServoMotor maxVelocity=\"1m/s\" maxForce=\"1\" p=\"1\"/></Axis>" + massBody("c") + "</Hinge>"))),
    "main.ros2:3: attribute 'maxVelocity' of <ServoMotor>: '1m/s' is not an angular velocity (units: degree/s, radian/s)");
  EXPECT_EQ(errorOf(scene(massBody("b", "<Hinge><Axis z=\"1\"/>" + massBody("c") + massBody("d") + "</Hinge>"))),
    "main.ros2:4: a second <Body> in <Hinge> (a joint moves one body)");
  EXPECT_EQ(errorOf(scene("<Compound><Set name=\"\" value=\"1\"/></Compound>")), "main.ros2:3: <Set> has an empty name");
  EXPECT_EQ(errorOf(scene("<DirLight x=\"0\" y=\"0\" z=\"0\"/>")), "main.ros2:3: <DirLight> direction must not be zero");
  EXPECT_EQ(errorOf("<Simulation>\n<Set name=\"a\" value=\"b\"/><Scene/></Simulation>"), "main.ros2:2: <Set> is not allowed in <Simulation>");
  EXPECT_EQ(errorOf(scene("<Compound><Appearance><BoxAppearance width=\"1\" height=\"1\" depth=\"1\"><Surface diffuseColor=\"#fff\" diffuseTexture=\"\"/></BoxAppearance></Appearance></Compound>")),
    "main.ros2:3: attribute 'diffuseTexture' of <Surface> is empty");
}
