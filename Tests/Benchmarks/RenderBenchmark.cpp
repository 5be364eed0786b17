/**
 * @file RenderBenchmark.cpp
 *
 * Off-screen rendering of the 5 vs 5 scene at 1280x720 (broadcast camera, a frame of a real
 * match), in parts and end to end:
 * - BM_DrawFrame/samples/hd: drawing the scene (until glFinish), at 1280x720 (hd:1) or 64x36 (hd:0:
 *   what the draw calls cost without the pixels).
 * - BM_ReadFrame: the buffer turned into a top-down BGR image.
 * - BM_Overlay/search: the overlay drawn on it, without (0) or with (1) the Monte Carlo search of a
 *   decision (5 actions of 8 rollouts of 4 points, as mcsda train --log records them).
 * - BM_Encode/preset: H.264 encoding alone (rendered frames pushed to the VideoEncoder) with x264's
 *   preset number N of VideoEncoding::presets (0 ultrafast, 2 veryfast, the default, 5 medium),
 *   "fps" and the file's "bytesPerFrame".
 * - BM_ReplayEndToEnd/samples/preset: render + overlay + H.264 encoding (VideoEncoder on its own
 *   thread) with x264's preset number N (2 veryfast, the default; 5 medium, what OpenCV's writer
 *   ran before), frames per second as the counter "fps".
 * - BM_ReplayBHumanScene: end to end for another scene file given by MCSDA_RENDER_SCENE (e.g.
 *   B-Human's full NAO model scene, loaded unchanged); skipped without it.
 */

#include "Rendering/ReplayOverlay.h"
#include "Rendering/ReplayRenderer.h"
#include "Rendering/ScenePosing.h"
#include "Rendering/VideoEncoder.h"
#include "Simulation/Match/Match.h"
#include "Simulation/Match/MatchRecorder.h"
#include "Simulation/Scene/SceneLoader.h"
#include "Unit/TemporaryFolder.h"
#include <benchmark/benchmark.h>
#include <cstdlib>
#include <filesystem>

namespace
{
  const std::string config = std::string(MCSDA_SOURCE_DIR) + "/Config";

  /** Two seconds of play of a match, as a log would hold it. */
  struct Recorded
  {
    SceneModel sceneModel;
    SimModel model;
    MatchLogHeader header;
    std::vector<MatchLogFrame> frames;

    explicit Recorded(const std::string& scene) : sceneModel(SceneLoader::load(scene)), model(SimModel::build(sceneModel, config))
    {
      MatchSetup setup;
      setup.configDirectory = config;
      setup.scene = config + "/Scenes/Game5vs5.ros2";
      setup.scenarios[0] = "MCSDA";
      setup.scenarios[1] = "DirectAttack";
      Match match(setup);
      header = MatchRecorder::header(match, "render benchmark");
      while(match.state().time < 60000 && match.step())
        ;
      while(frames.size() < 60 && match.step())
        if(match.thoughtInLastStep())
          frames.push_back(MatchRecorder::frame(match));
    }
  };

  const Recorded& recorded()
  {
    static const Recorded instance(config + "/Scenes/Game5vs5.ros2");
    return instance;
  }

  void BM_DrawFrame(benchmark::State& state)
  {
    const Recorded& r = recorded();
    const RenderScene scene = RenderScene::build(r.sceneModel);
    const int width = state.range(1) ? 1280 : 64, height = state.range(1) ? 720 : 36;
    OffscreenContext context(width, height, static_cast<int>(state.range(0)));
    SceneRenderer renderer(context, scene);
    BroadcastCamera broadcast(4.5f, 3.f);
    std::size_t f = 0;
    for(auto _ : state)
    {
      const MatchLogFrame& frame = r.frames[f++ % r.frames.size()];
      renderer.draw(broadcast.update(Vector2f(frame.ballX / 1000.f, frame.ballY / 1000.f), 1.f / 30.f, width, height), ScenePosing::fromLog(scene, r.header, frame));
      context.gl().glFinish();
    }
    state.counters["triangles"] = static_cast<double>(scene.triangleCount());
  }
  BENCHMARK(BM_DrawFrame)->ArgNames({"samples", "hd"})->Args({1, 1})->Args({4, 1})->Args({1, 0})->Unit(benchmark::kMillisecond)->UseRealTime();

  void BM_ReadFrame(benchmark::State& state)
  {
    const Recorded& r = recorded();
    const RenderScene scene = RenderScene::build(r.sceneModel);
    OffscreenContext context(1280, 720, 1);
    for(auto _ : state)
      benchmark::DoNotOptimize(context.image().data);
  }
  BENCHMARK(BM_ReadFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

  void BM_Overlay(benchmark::State& state)
  {
    const Recorded& r = recorded();
    cv::Mat image(720, 1280, CV_8UC3, cv::Scalar(40, 140, 40));
    BroadcastCamera broadcast(4.5f, 3.f);
    const CameraView camera = broadcast.update(Vector2f::Zero(), 0.f, 1280, 720);
    const std::string colours[2] = {"red", "blue"};
    MatchLogSearch search;
    search.robot = 1;
    const MatchLogRobotFrame& learner = r.frames.front().robots[1];
    for(std::uint8_t a = 0; a < 5; ++a)
    {
      MatchLogActionValue action;
      action.action = a;
      for(int k = 0; k < 8; ++k)
      {
        MatchLogRollout rollout;
        for(int p = 0; p < 4; ++p)
        {
          rollout.learner.push_back({learner.x + 100.f * static_cast<float>(p * (a % 3)), learner.y + 30.f * static_cast<float>(k - p)});
          rollout.ball.push_back({r.frames.front().ballX + 200.f * static_cast<float>(p), r.frames.front().ballY - 50.f * static_cast<float>(k)});
        }
        action.rollouts.push_back(rollout);
      }
      action.value = 2.f + 0.01f * static_cast<float>(a);
      search.actions.push_back(action);
    }
    search.best = 4;
    for(auto _ : state)
      ReplayOverlay::draw(image, camera, r.header, r.frames.front(), colours, state.range(0) ? &search : nullptr);
  }
  BENCHMARK(BM_Overlay)->ArgName("search")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

  void BM_Encode(benchmark::State& state)
  {
    const Recorded& r = recorded();
    ReplayRenderer::Options options;
    ReplayRenderer renderer(r.sceneModel, r.model.field, r.header, options);
    std::vector<cv::Mat> images;
    for(std::size_t f = 0; f < 30; ++f)
      images.push_back(renderer.render(r.frames[f % r.frames.size()], 1.f / 30.f).clone());
    const TemporaryFolder folder;
    const std::string path = folder.path("mcsda-encode-benchmark.mp4");
    VideoEncoding encoding;
    encoding.preset = VideoEncoding::presets[static_cast<std::size_t>(state.range(0))];
    state.SetLabel(encoding.preset);
    VideoEncoder encoder(path, 30.0, options.width, options.height, encoding);
    std::size_t f = 0;
    for(auto _ : state)
      encoder.push(images[f++ % images.size()]);
    encoder.finish();
    state.counters["fps"] = benchmark::Counter(static_cast<double>(f), benchmark::Counter::kIsRate);
    state.counters["bytesPerFrame"] = static_cast<double>(std::filesystem::file_size(path)) / static_cast<double>(f);
    std::filesystem::remove(path);
  }
  BENCHMARK(BM_Encode)->ArgName("preset")->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Arg(5)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(300);

  void endToEnd(benchmark::State& state, const SceneModel& sceneModel, const Recorded& r, int samples, const VideoEncoding& encoding = {})
  {
    ReplayRenderer::Options options;
    options.samples = samples;
    ReplayRenderer renderer(sceneModel, r.model.field, r.header, options);
    const TemporaryFolder folder;
    const std::string path = folder.path("mcsda-render-benchmark.mp4");
    VideoEncoder encoder(path, 30.0, options.width, options.height, encoding);
    std::size_t f = 0;
    for(auto _ : state)
      encoder.push(renderer.render(r.frames[f++ % r.frames.size()], 1.f / 30.f));
    encoder.finish();
    std::filesystem::remove(path);
    state.counters["fps"] = benchmark::Counter(static_cast<double>(f), benchmark::Counter::kIsRate);
    state.counters["triangles"] = static_cast<double>(renderer.scene().triangleCount());
  }

  void BM_ReplayEndToEnd(benchmark::State& state)
  {
    VideoEncoding encoding;
    encoding.preset = VideoEncoding::presets[static_cast<std::size_t>(state.range(1))];
    state.SetLabel(encoding.preset);
    endToEnd(state, recorded().sceneModel, recorded(), static_cast<int>(state.range(0)), encoding);
  }
  BENCHMARK(BM_ReplayEndToEnd)->ArgNames({"samples", "preset"})->Args({1, 2})->Args({4, 2})->Args({1, 5})->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(300);

  void BM_ReplayBHumanScene(benchmark::State& state)
  {
    const char* scene = std::getenv("MCSDA_RENDER_SCENE");
    if(!scene)
    {
      state.SkipWithError("set MCSDA_RENDER_SCENE to a scene file (e.g. B-Human's Config/Scenes/BH.ros2)");
      return;
    }
    static const SceneModel sceneModel = SceneLoader::load(scene);
    endToEnd(state, sceneModel, recorded(), static_cast<int>(state.range(0)));
  }
  BENCHMARK(BM_ReplayBHumanScene)->ArgName("samples")->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(60);
}
