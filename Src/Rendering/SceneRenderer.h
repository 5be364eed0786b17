/**
 * @file Rendering/SceneRenderer.h
 *
 * Draws a RenderScene in an OffscreenContext: the meshes are uploaded once, each batch is drawn
 * with one instanced call (per-instance model matrices), lit per fragment with SimRobot's
 * (OpenGL's classic) Phong model: emission + global ambient + per light (ambient + diffuse
 * N·L + specular (R·V)^shininess) with the light's attenuation and a spot light's cutoff;
 * diffuse textures where a surface has one (PNG and the like, read with OpenCV). The robots and
 * the ball are posed per frame (ScenePoses); the background is the Scene's colour.
 */

#pragma once

#include "CameraView.h"
#include "OffscreenContext.h"
#include "RenderScene.h"
#include <vector>

/** Where the moving owners of a RenderScene are. */
struct ScenePoses
{
  std::vector<Pose3f> robots; /**< World poses of the robots' frames (m), as RenderScene::robots. */
  std::vector<bool> robotVisible; /**< Robots off the field are not drawn. */
  Pose3f ball;
};

class SceneRenderer
{
public:
  /** Uploads the scene into the context (current on this thread). Throws std::runtime_error (a shader, a texture file). */
  SceneRenderer(OffscreenContext& context, const RenderScene& scene);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /** Draws one frame into the context's framebuffer (read it with OffscreenContext::image()). */
  void draw(const CameraView& camera, const ScenePoses& poses);

private:
  /** A shader variant (with specular highlights, with a texture) and its uniforms' locations. */
  struct Program
  {
    unsigned id = 0;
    int viewProjection = -1, eye = -1, ambient = -1, diffuse = -1, specular = -1, emission = -1, shininess = -1, texture = -1;
  };
  enum
  {
    specularVariant = 1,
    textureVariant = 2,
    numOfVariants = 4,
  };

  OffscreenContext& context;
  const RenderScene& scene;
  const GLFunctions& gl;
  Program programs[numOfVariants];
  std::vector<unsigned> vertexArrays;
  std::vector<unsigned> vertexBuffers;
  unsigned instanceBuffer = 0; /**< The model matrices of all instances of a frame, batch after batch. */
  std::vector<std::size_t> batchStart; /**< Scratch: where each batch's matrices begin. */
  std::vector<unsigned> textures;
  std::vector<Matrix4f, Eigen::aligned_allocator<Matrix4f>> models; /**< Scratch, per frame. */
};
