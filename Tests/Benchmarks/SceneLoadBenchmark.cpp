/**
 * @file SceneLoadBenchmark.cpp
 *
 * How long loading a scene takes (Docs/Benchmarks.md).
 *
 * BM_LoadBHumanSizedScene: a scene of B-Human's size, generated at run time into a temporary
 * directory (no B-Human file is used): a .ros2 with ten robots that all refer to one
 * ComplexAppearance in an included .rsi2 of about 2.7 MB of inline vertex, normal and
 * triangle text (a tessellated wavy surface of about 50,000 triangles with interleaved normal
 * indices, written like SimRobot's NAO meshes), read from disk on every iteration.
 *
 * BM_LoadGame5vs5: our default scene Config/Scenes/Game5vs5.ros2 (registered only if the file
 * exists).
 */

#include "Simulation/Scene/SceneLoader.h"
#include "Simulation/Scene/SceneModel.h"
#include "Unit/TemporaryFolder.h"
#include <benchmark/benchmark.h>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace
{
  namespace fs = std::filesystem;

  /** The generated scene, written once per process and removed at exit. */
  class GeneratedScene
  {
  public:
    GeneratedScene()
    {
      fs::create_directories(directory / "Includes");
      writeMesh(directory / "Includes" / "BigMesh.rsi2");
      writeScene(directory / "Game.ros2");
    }

    std::string scenePath() const { return (directory / "Game.ros2").string(); }
    std::size_t includeBytes() const { return meshBytes; }

  private:
    void writeMesh(const fs::path& path)
    {
      // A wavy 1 m x 1 m surface of n x n vertices, its analytic normals, and two triangles per
      // cell with interleaved (vertex, normal) indices, as B-Human's NAO meshes are written.
      constexpr int n = 159; // 2 * 158^2 = 49,928 triangles, 25,281 vertices and normals
      std::ostringstream out;
      out.setf(std::ios::fixed);
      out.precision(6);
      out << "<Simulation>\n  <ComplexAppearance name=\"bigMesh\">\n    <Surface diffuseColor=\"$TeamColor\" specularColor=\"#333\" shininess=\"10\"/>\n";
      out << "    <Vertices unit=\"mm\">\n";
      out.precision(4);
      const auto height = [](float x, float y) { return 20.f * std::sin(0.02f * x) * std::cos(0.03f * y); };
      for(int i = 0; i < n; ++i)
        for(int j = 0; j < n; ++j)
        {
          const float x = 1000.f * static_cast<float>(i) / (n - 1) - 500.f;
          const float y = 1000.f * static_cast<float>(j) / (n - 1) - 500.f;
          out << x << ' ' << y << ' ' << height(x, y) << '\n';
        }
      out << "    </Vertices>\n    <Normals>\n";
      out.precision(6);
      for(int i = 0; i < n; ++i)
        for(int j = 0; j < n; ++j)
        {
          const float x = 1000.f * static_cast<float>(i) / (n - 1) - 500.f;
          const float y = 1000.f * static_cast<float>(j) / (n - 1) - 500.f;
          const float dx = 0.4f * std::cos(0.02f * x) * std::cos(0.03f * y);
          const float dy = -0.6f * std::sin(0.02f * x) * std::sin(0.03f * y);
          const float length = std::sqrt(dx * dx + dy * dy + 1.f);
          out << -dx / length << ' ' << -dy / length << ' ' << 1.f / length << '\n';
        }
      out << "    </Normals>\n    <Triangles>\n";
      for(int i = 0; i + 1 < n; ++i)
        for(int j = 0; j + 1 < n; ++j)
        {
          const int a = i * n + j, b = a + n, c = b + 1, d = a + 1;
          out << a << ' ' << a << ' ' << b << ' ' << b << ' ' << c << ' ' << c << '\n'
              << c << ' ' << c << ' ' << d << ' ' << d << ' ' << a << ' ' << a << '\n';
        }
      out << "    </Triangles>\n  </ComplexAppearance>\n</Simulation>\n";
      const std::string text = out.str();
      meshBytes = text.size();
      write(path, text);
    }

    void writeScene(const fs::path& path)
    {
      std::string robots;
      for(int team = 0; team < 2; ++team)
        for(int i = 1; i <= 5; ++i)
        {
          const int number = team * 20 + i;
          robots += "      <Body ref=\"robot\" name=\"robot" + std::to_string(number) + "\"><Set name=\"TeamColor\" value=\"" +
            (team ? "#00f" : "#f00") + "\"/><Translation x=\"" + std::to_string(team ? i : -i) + "\" z=\"320mm\"/></Body>\n";
        }
      write(path, "<Simulation>\n"
                  "  <Include href=\"Includes/BigMesh.rsi2\"/>\n"
                  "  <Body name=\"robot\">\n"
                  "    <BoxMass value=\"5.3kg\" width=\"0.1\" height=\"0.2\" depth=\"0.3\"/>\n"
                  "    <BoxGeometry width=\"0.1\" height=\"0.2\" depth=\"0.3\"/>\n"
                  "    <ComplexAppearance ref=\"bigMesh\"/>\n"
                  "  </Body>\n"
                  "  <Body name=\"ball\">\n"
                  "    <SphereMass value=\"0.044\" radius=\"50mm\"/>\n"
                  "    <SphereGeometry radius=\"50mm\"/>\n"
                  "    <SphereAppearance radius=\"50mm\"><Surface diffuseColor=\"#fff\"/></SphereAppearance>\n"
                  "  </Body>\n"
                  "  <Scene name=\"RoboCup\" controller=\"SimulatedNao\" stepLength=\"0.012\">\n"
                  "    <Light z=\"9m\"/>\n"
                  "    <Compound name=\"robots\">\n" +
          robots + "    </Compound>\n"
                   "    <Compound name=\"balls\"><Body ref=\"ball\" name=\"ball\"><Translation z=\"1m\"/></Body></Compound>\n"
                   "  </Scene>\n"
                   "</Simulation>\n");
    }

    static void write(const fs::path& path, const std::string& text)
    {
      std::ofstream file(path, std::ios::binary);
      file << text;
      if(!file)
        throw std::runtime_error("cannot write " + path.string());
    }

    const TemporaryFolder temporary;
    const fs::path directory = temporary.root();
    std::size_t meshBytes = 0;
  };

  void loadScene(benchmark::State& state, const std::string& path)
  {
    std::size_t triangles = 0;
    for(auto _ : state)
    {
      const SceneModel model = SceneLoader::load(path);
      triangles = model.triangleCount();
      benchmark::DoNotOptimize(triangles);
    }
    state.counters["triangles"] = static_cast<double>(triangles);
  }

  void BM_LoadBHumanSizedScene(benchmark::State& state)
  {
    static const GeneratedScene scene;
    state.counters["include_MB"] = static_cast<double>(scene.includeBytes()) / 1e6;
    loadScene(state, scene.scenePath());
  }
  BENCHMARK(BM_LoadBHumanSizedScene)->Unit(benchmark::kMillisecond)->Repetitions(10)->ReportAggregatesOnly(true);

  void BM_LoadGame5vs5(benchmark::State& state, const std::string& path)
  {
    loadScene(state, path);
  }

  /** Our default scene, only if another part of the project has written it. */
  [[maybe_unused]] const bool game5vs5Registered = [] {
    const std::string path = std::string(MCSDA_SOURCE_DIR) + "/Config/Scenes/Game5vs5.ros2";
    if(!fs::exists(path))
    {
      std::fprintf(stderr, "note: %s does not exist; BM_LoadGame5vs5 skipped\n", path.c_str());
      return false;
    }
    benchmark::RegisterBenchmark("BM_LoadGame5vs5", BM_LoadGame5vs5, path)
      ->Unit(benchmark::kMillisecond)
      ->Repetitions(10)
      ->ReportAggregatesOnly(true);
    return true;
  }();
}
