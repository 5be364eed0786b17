/**
 * @file Apps/Commands/SceneCommand.cpp
 *
 * mcsda scene check|info FILE: loads a SimRobot scene and reports errors or a summary.
 * mcsda scene mesh MESH OUT.rsi2: converts a mesh file into a plain SimRobot include.
 */

#include "CommandLine.h"
#include "CommonOptions.h"
#include "Results.h"
#include "Platform/File.h"
#include "Simulation/Scene/ComplexAppearanceWriter.h"
#include "Simulation/Scene/MeshFileImporter.h"
#include "Simulation/Scene/SceneError.h"
#include "Simulation/Scene/SceneLoader.h"
#include "Simulation/Scene/SceneUnits.h"
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

namespace
{
  const char* const description =
    "check and info load a SimRobot scene (.ros2 with its includes) as the simulator does: check exits 0\n"
    "if it loads (warnings are printed), else 'file:line: message' and exit 2; info also prints robots\n"
    "per team, bodies, hinges, appearances, triangles (primitives tessellated as SimRobot does), lights,\n"
    "cameras and the load time. mesh converts a mesh file (.obj, .stl, .ply, .gltf, .glb or .dae; read\n"
    "with assimp) into a .rsi2 include with one <ComplexAppearance name=NAME> macro, for plain SimRobot,\n"
    "written atomically; a scene uses it with <Include href=...> and <ComplexAppearance ref=NAME/>.\n";

  struct Options
  {
    std::string scene, json;
    std::string mesh, output, name, unit = "m", color;
  };

  struct Counts
  {
    int bodies = 0, cameras = 0, teamSizes[2] = {0, 0};
    std::size_t meshTriangles = 0, imported = 0;
  };

  Counts count(const SceneModel& model)
  {
    Counts counts;
    for(const SceneObject& object : model.objects())
      counts.bodies += object.kind == SceneObject::body ? 1 : 0;
    for(const SceneSensor& sensor : model.sensors())
      counts.cameras += sensor.kind == SceneSensor::camera ? 1 : 0;
    for(const SceneRobot& robot : model.robots())
      ++counts.teamSizes[robot.team];
    for(const SceneMesh& mesh : model.meshes())
    {
      counts.meshTriangles += mesh.triangles.size();
      counts.imported += mesh.importedFrom.empty() ? 0 : 1;
    }
    return counts;
  }

  void printInfo(std::ostream& out, const SceneModel& model, const Counts& counts, double milliseconds)
  {
    out << "scene " << model.settings().name << " (" << Figures::count(static_cast<long long>(model.files().size()), "file", "files") << ", "
        << Figures::count(static_cast<long long>(model.warnings().size()), "warning", "warnings") << ")\n"
        << "robots: " << counts.teamSizes[0] << " + " << counts.teamSizes[1] << "\n";
    for(const SceneRobot& robot : model.robots())
    {
      const SceneObject& object = model.objects()[robot.object];
      out << "  " << robot.name << ": team " << robot.team + 1 << " player " << robot.playerNumber << ", colour " << (robot.teamColor.empty() ? "-" : robot.teamColor) << ", at ("
          << robot.startPose.translation.x() << ", " << robot.startPose.translation.y() << ", " << robot.startPose.translation.z() << ") m, "
          << Figures::count(model.bodyCount(robot.object), "body", "bodies") << ", " << Figures::count(model.jointCount(robot.object), "hinge", "hinges") << ", "
          << model.subtreeMass(robot.object) << " kg, " << Figures::count(static_cast<long long>(model.triangleCount(robot.object)), "triangle", "triangles") << ", "
          << Figures::count(static_cast<long long>(object.sensors.size()), "sensor", "sensors") << " on the main body\n";
    }
    if(model.ball())
      out << "ball: radius " << model.ball()->radius << " m, mass " << model.ball()->mass << " kg, friction " << model.ball()->friction << ", rolling friction "
          << model.ball()->rollingFriction << "\n";
    else
      out << "ball: none\n";
    out << "bodies: " << counts.bodies << ", hinges: " << model.joints().size() << ", appearances: " << model.appearances().size() << " ("
        << Figures::count(static_cast<long long>(model.meshes().size()), "mesh", "meshes") << " with " << Figures::count(static_cast<long long>(counts.meshTriangles), "triangle", "triangles")
        << ", " << counts.imported << " imported from mesh files)\n"
        << "triangles: " << model.triangleCount() << " in all instances\n"
        << "lights: " << model.lights().size() << ", cameras: " << counts.cameras << "\n"
        << "step " << model.settings().stepLength << " s, gravity " << model.settings().gravity << " m/s^2\n"
        << "loaded in " << Figures::format("%.1f", milliseconds) << " ms\n";
  }

  nlohmann::json infoJson(const std::string& file, const SceneModel& model, const Counts& counts, double milliseconds)
  {
    nlohmann::json robots = nlohmann::json::array();
    for(const SceneRobot& robot : model.robots())
      robots.push_back({{"name", robot.name}, {"team", robot.team + 1}, {"number", robot.playerNumber}, {"teamColor", robot.teamColor},
        {"start", {robot.startPose.translation.x(), robot.startPose.translation.y(), robot.startPose.translation.z()}}, {"bodies", model.bodyCount(robot.object)},
        {"hinges", model.jointCount(robot.object)}, {"mass", model.subtreeMass(robot.object)}, {"triangles", model.triangleCount(robot.object)}});
    nlohmann::json ball = nullptr;
    if(model.ball())
      ball = {{"radius", model.ball()->radius}, {"mass", model.ball()->mass}, {"friction", model.ball()->friction}, {"rollingFriction", model.ball()->rollingFriction}};
    return {{"file", file}, {"name", model.settings().name}, {"files", model.files().size()}, {"warnings", model.warnings()}, {"robots", robots}, {"ball", ball},
      {"bodies", counts.bodies}, {"hinges", model.joints().size()}, {"appearances", model.appearances().size()}, {"meshes", model.meshes().size()},
      {"meshTriangles", counts.meshTriangles}, {"importedMeshes", counts.imported}, {"triangles", model.triangleCount()}, {"lights", model.lights().size()},
      {"cameras", counts.cameras}, {"stepLength", model.settings().stepLength}, {"gravity", model.settings().gravity}, {"loadMilliseconds", milliseconds}};
  }

  int load(const Options& options, bool info)
  {
    try
    {
      const auto start = std::chrono::steady_clock::now();
      const SceneModel model = SceneLoader::load(options.scene);
      const double milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      for(const std::string& warning : model.warnings())
        std::cerr << "warning: " << warning << "\n";
      if(!info)
      {
        std::cout << options.scene << ": ok\n";
        return CommandLine::done;
      }
      Results results(options.json);
      const Counts counts = count(model);
      printInfo(results.text(), model, counts, milliseconds);
      results.write(infoJson(options.scene, model, counts, milliseconds));
      return CommandLine::done;
    }
    catch(const SceneError& error)
    {
      std::cerr << error.what() << "\n";
      return CommandLine::badInput;
    }
  }

  int convertMesh(const Options& options)
  {
    try
    {
      // Imported unscaled: the unit attribute of the output scales the numbers when a scene loads it.
      const MeshFileImporter::Result imported = MeshFileImporter::import(options.mesh, 1.f);
      const SceneColor surfaceColor = !options.color.empty() ? *SceneUnits::parseColor(options.color) : imported.hasColor ? imported.color
                                                                                                                          : SceneColor{0.8f, 0.8f, 0.8f, 1.f};
      const std::string name = options.name.empty() ? std::filesystem::path(options.mesh).stem().string() : options.name;
      File::writeAtomically(options.output, ComplexAppearanceWriter::write(imported.mesh, name, options.unit, surfaceColor, std::filesystem::path(options.mesh).filename().string()));
      std::cout << options.output << ": <ComplexAppearance name=\"" << name << "\"> with " << Figures::count(static_cast<long long>(imported.mesh.vertices.size()), "vertex", "vertices")
                << ", " << Figures::count(static_cast<long long>(imported.mesh.triangles.size()), "triangle", "triangles") << "\n";
      return CommandLine::done;
    }
    catch(const MeshFileImporter::Error& error)
    {
      std::cerr << "mcsda scene mesh: " << error.what() << "\n";
      return CommandLine::badInput;
    }
    catch(const std::runtime_error& error)
    {
      std::cerr << "mcsda scene mesh: " << error.what() << "\n";
      return CommandLine::failed;
    }
  }

  CommandLine::Run declare(CLI::App& app)
  {
    auto options = std::make_shared<Options>();
    CommandLine::describe(app, description);
    app.require_subcommand(1);
    CLI::App* checkCommand = app.add_subcommand("check", "load a scene and report its errors");
    checkCommand->add_option("FILE", options->scene, "the scene (.ros2)")->required();
    CLI::App* infoCommand = app.add_subcommand("info", "load a scene and print its summary");
    infoCommand->add_option("FILE", options->scene, "the scene (.ros2)")->required();
    CommonOptions::addJson(*infoCommand, options->json);
    CLI::App* meshCommand = app.add_subcommand("mesh", "convert a mesh file into a SimRobot include");
    meshCommand->add_option("MESH", options->mesh, "the mesh file")->required();
    meshCommand->add_option("OUT", options->output, "the include to write (.rsi2)")->required();
    meshCommand->add_option("--name", options->name, "the macro name (default: the mesh file's stem)")->type_name("NAME");
    meshCommand->add_option("--unit", options->unit, "the length unit of the file's coordinates: mm, cm, dm, m or km")
      ->check(CommonOptions::accepts([](const std::string& text) { return SceneUnits::lengthScale(text).has_value(); }, "a length unit"))
      ->capture_default_str()
      ->type_name("UNIT");
    meshCommand->add_option("--color", options->color, "the Surface's diffuse colour, e.g. #ff0000 (default: the file's first material, else #cccccc)")
      ->check(CommonOptions::accepts([](const std::string& text) { return SceneUnits::parseColor(text).has_value(); }, "a colour"))
      ->type_name("COLOR");
    return [options, checkCommand, infoCommand](const std::vector<std::string>&) {
      return checkCommand->parsed() ? load(*options, false) : infoCommand->parsed() ? load(*options, true)
                                                                                    : convertMesh(*options);
    };
  }
}

MCSDA_COMMAND(scene, "scene", "check a SimRobot scene, print its summary, or convert a mesh (scene check|info|mesh)", declare);
