/**
 * @file Apps/Commands/SceneCommand.cpp
 *
 * mcsda scene check|info FILE: loads a SimRobot scene and reports errors or a summary.
 */

#include "CommandLine.h"
#include "Simulation/Scene/SceneError.h"
#include "Simulation/Scene/SceneLoader.h"
#include <chrono>
#include <iostream>

namespace
{
  const char* const usage =
    "Usage: mcsda scene check FILE\n"
    "       mcsda scene info FILE\n\n"
    "Loads a SimRobot scene (.ros2 with its includes) as the simulator does.\n"
    "  check  exit 0 if it loads (warnings are printed), else 'file:line: message' and exit 2\n"
    "  info   also prints robots per team, bodies, hinges, appearances, triangles, lights,\n"
    "         cameras and the load time\n";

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
    std::size_t meshTriangles = 0;
    for(const SceneMesh& mesh : model.meshes())
      meshTriangles += mesh.triangles.size();
    std::cout << "bodies: " << bodies << ", hinges: " << model.joints().size() << ", appearances: " << model.appearances().size()
              << " (" << model.meshes().size() << " meshes with " << meshTriangles << " triangles)\n"
              << "triangles: " << model.triangleCount() << " in all instances\n"
              << "lights: " << model.lights().size() << ", cameras: " << cameras << "\n"
              << "step " << model.settings().stepLength << " s, gravity " << model.settings().gravity << " m/s^2\n"
              << "loaded in " << milliseconds << " ms\n";
  }

  int run(const std::vector<std::string>& arguments)
  {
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

MCSDA_COMMAND(scene, "scene", "check a SimRobot scene or print its summary (scene check|info FILE)", usage, run);
