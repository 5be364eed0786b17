/**
 * @file Apps/RenderingModule/LiveMatchVideo.cpp
 *
 * The replay of mcsda match --video, rendered while the match is played: each behaviour frame as
 * the match log records it, encoded as it comes.
 */

#include "LiveMatchVideo.h"
#include "Rendering/ReplayRenderer.h"
#include "Rendering/SearchOverlay.h"
#include "Rendering/VideoEncoder.h"
#include "Simulation/Match/Match.h"
#include "Simulation/Match/MatchRecorder.h"
#include "Simulation/Scene/SceneLoader.h"
#include <stdexcept>

namespace
{
  class RenderedMatchVideo : public RenderingLibrary::MatchVideo
  {
  public:
    RenderedMatchVideo(const RenderingLibrary::MatchVideoSettings& settings, const Match& match)
    {
      const SceneModel scene = SceneLoader::load(settings.scene);
      const std::string cameraError = ReplayRenderer::cameraError(RenderScene::build(scene), settings.camera);
      if(!cameraError.empty())
        throw std::invalid_argument(cameraError);
      ReplayRenderer::Options picture;
      picture.camera = settings.camera;
      picture.width = settings.width;
      picture.height = settings.height;
      header = MatchRecorder::header(match, "mcsda match --video");
      renderer = std::make_unique<ReplayRenderer>(scene, match.model().field, header, picture);
      encoder = std::make_unique<VideoEncoder>(settings.file, match.model().match.behaviorRate, picture.width, picture.height, settings.encoding);
      encoder->push(renderer->render(MatchRecorder::frame(match), 0.f)); // the state before the first step, as the log's first frame
    }

    void push(const Match& match, const MatchLogSearch* latest) override
    {
      const MatchLogSearch* shown = latest && SearchOverlay::shows(*latest, match.state().time) ? latest : nullptr;
      MatchRecorder::fill(match, frame);
      encoder->push(renderer->render(frame, 1.f / static_cast<float>(match.model().match.behaviorRate), shown));
    }

    void finish() override
    {
      encoder->finish();
    }

  private:
    MatchLogHeader header; // the renderer refers to it
    MatchLogFrame frame; /**< Refilled for every video frame */
    std::unique_ptr<ReplayRenderer> renderer;
    std::unique_ptr<VideoEncoder> encoder;
  };
}

std::unique_ptr<RenderingLibrary::MatchVideo> LiveMatchVideo::create(const RenderingLibrary::MatchVideoSettings& settings, const Match& match)
{
  return std::make_unique<RenderedMatchVideo>(settings, match);
}
