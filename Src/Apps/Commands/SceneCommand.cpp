/**
 * @file Apps/Commands/SceneCommand.cpp
 *
 * mcsda scene check|info FILE: loads a SimRobot scene and reports errors or a summary.
 * mcsda scene mesh MESH OUT.rsi2: converts a mesh file into a plain SimRobot include.
 */

#include "CommandLine.h"
#include "Platform/File.h"
#include "Simulation/Scene/ComplexAppearanceWriter.h"
#include "Simulation/Scene/MeshFileImporter.h"
#include "Simulation/Scene/SceneError.h"
#include "Simulation/Scene/SceneLoader.h"
#include <chrono>
#include <filesystem>
#include <iostream>

namespace
{
  const char* const usage =
    "Usage: mcsda scene check FILE\n"
    "       mcsda scene info FILE\n"
    "       mcsda scene mesh MESH OUT.rsi2 [--name NAME] [--unit UNIT] [--color COLOR]\n\n"
    "check and info load a SimRobot scene (.ros2 with its includes) as the simulator does.\n"
    "  check  exit 0 if it loads (warnings are printed), else 'file:line: message' and exit 2\n"
    "  info   also prints robots per team, bodies, hinges, appearances, triangles (primitives\n"
    "         tessellated as SimRobot does), lights, cameras and the load time\n"
    "mesh converts a mesh file (.obj, .stl, .ply, .gltf, .glb or .dae; read with assimp)\n"
    "into a .rsi2 include with one <ComplexAppearance name=NAME> macro, for plain SimRobot:\n"
    "  --name NAME    the macro name (default: the mesh file's stem)\n"
    "  --unit UNIT    the length unit of the file's coordinates: mm, cm, dm, m (default), km\n"
    "  --color COLOR  the Surface's diffuse colour (default: the file's first material, else #cccccc)\n"
    "The output is written atomically; a scene uses it with <Include href=...> and\n"
    "<ComplexAppearance ref=NAME/>.\n";

  void printInfo(const SceneModel& model, double milliseconds)
  {
    int bodies = 0;
    for(const SceneObject& object : model.objects())
      bodies += object.kind == SceneObject::body ? 1 : 0;
    int cameras = 0;
    for(const SceneSensor& sensor : model.sensors())
      cameras += sensor.kind == SceneSensor::camera ? 1 : 0;
    int teamSizes[2] = {0, 0};
    for(const SceneRobot& robot : model.robots())
      ++teamSizes[robot.team];
    std::cout << "scene " << model.settings().name << " (" << model.files().size() << " files, " << model.warnings().size() << " warnings)\n"
              << "robots: " << teamSizes[0] << " + " << teamSizes[1] << "\n";
    for(const SceneRobot& robot : model.robots())
    {
      const SceneObject& object = model.objects()[robot.object];
      std::cout << "  " << robot.name << ": team " << robot.team + 1 << " player " << robot.playerNumber << ", colour "
                << (robot.teamColor.empty() ? "-" : robot.teamColor) << ", at (" << robot.startPose.translation.x() << ", "
                << robot.startPose.translation.y() << ", " << robot.startPose.translation.z() << ") m, " << model.bodyCount(robot.object)
                << " bodies, " << model.jointCount(robot.object) << " hinges, " << model.subtreeMass(robot.object) << " kg, "
                << model.triangleCount(robot.object) << " triangles, " << object.sensors.size() << " sensors on the main body\n";
    }
    if(model.ball())
      std::cout << "ball: radius " << model.ball()->radius << " m, mass " << model.ball()->mass << " kg, friction " << model.ball()->friction
                << ", rolling friction " << model.ball()->rollingFriction << "\n";
    else
      std::cout << "ball: none\n";
    std::size_t meshTriangles = 0, imported = 0;
    for(const SceneMesh& mesh : model.meshes())
    {
      meshTriangles += mesh.triangles.size();
      imported += mesh.importedFrom.empty() ? 0 : 1;
    }
    std::cout << "bodies: " << bodies << ", hinges: " << model.joints().size() << ", appearances: " << model.appearances().size()
              << " (" << model.meshes().size() << " meshes with " << meshTriangles << " triangles, " << imported << " imported from mesh files)\n"
              << "triangles: " << model.triangleCount() << " in all instances\n"
              << "lights: " << model.lights().size() << ", cameras: " << cameras << "\n"
              << "step " << model.settings().stepLength << " s, gravity " << model.settings().gravity << " m/s^2\n"
              << "loaded in " << milliseconds << " ms\n";
  }

  int convertMesh(const std::vector<std::string>& arguments)
  {
    if(arguments.size() < 3 || arguments.size() % 2 == 0)
    {
      std::cerr << usage;
      return CommandLine::badInput;
    }
    const std::string mesh = arguments[1], output = arguments[2];
    std::string name = std::filesystem::path(mesh).stem().string(), unit = "m";
    std::optional<SceneColor> color;
    for(std::size_t i = 3; i < arguments.size(); i += 2)
    {
      const std::string& option = arguments[i];
      const std::string& value = arguments[i + 1];
      if(option == "--name" && !value.empty())
        name = value;
      else if(option == "--unit" && SceneUnits::lengthScale(value))
        unit = value;
      else if(option == "--color" && SceneUnits::parseColor(value))
        color = *SceneUnits::parseColor(value);
      else
      {
        std::cerr << "mcsda scene mesh: bad option '" << option << " " << value << "' (see mcsda scene --help)\n";
        return CommandLine::badInput;
      }
    }
    try
    {
      // Imported unscaled: the unit attribute of the output scales the numbers when a scene loads it.
      const MeshFileImporter::Result imported = MeshFileImporter::import(mesh, 1.f);
      const SceneColor surfaceColor = color ? *color : imported.hasColor ? imported.color
                                                                         : SceneColor{0.8f, 0.8f, 0.8f, 1.f};
      File::writeAtomically(output, ComplexAppearanceWriter::write(imported.mesh, name, unit, surfaceColor, std::filesystem::path(mesh).filename().string()));
      std::cout << output << ": <ComplexAppearance name=\"" << name << "\"> with " << imported.mesh.vertices.size() << " vertices, "
                << imported.mesh.triangles.size() << " triangles\n";
      return 0;
    }
    catch(const MeshFileImporter::Error& error)
    {
      std::cerr << "mcsda scene mesh: " << error.what() << "\n";
      return CommandLine::badInput;
    }
    catch(const std::runtime_error& error)
    {
      std::cerr << "mcsda scene mesh: " << error.what() << "\n";
      return 1;
    }
  }

  int run(const std::vector<std::string>& arguments)
  {
    if(!arguments.empty() && arguments[0] == "mesh")
      return convertMesh(arguments);
    if(arguments.size() != 2 || (arguments[0] != "check" && arguments[0] != "info"))
    {
      std::cerr << usage;
      return CommandLine::badInput;
    }
    try
    {
      const auto start = std::chrono::steady_clock::now();
      const SceneModel model = SceneLoader::load(arguments[1]);
      const double milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      for(const std::string& warning : model.warnings())
        std::cerr << "warning: " << warning << "\n";
      if(arguments[0] == "info")
        printInfo(model, milliseconds);
      else
        std::cout << arguments[1] << ": ok\n";
      return 0;
    }
    catch(const SceneError& error)
    {
      std::cerr << error.what() << "\n";
      return CommandLine::badInput;
    }
  }
}

MCSDA_COMMAND(scene, "scene", "check a SimRobot scene, print its summary, or convert a mesh (scene check|info|mesh)", usage, run);
