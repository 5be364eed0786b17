/**
 * @file Rendering/SceneRenderer.cpp
 */

#include "SceneRenderer.h"
#include "GLProgram.h"
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <algorithm>
#include <cstdio>
#include <cmath>
#include <stdexcept>
#include <string>

namespace
{
  const char* const vertexShader = R"(
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 texCoord;
layout(location = 3) in mat4 model;
uniform mat4 viewProjection;
out vec3 worldPosition;
out vec3 worldNormal;
out vec2 uv;
void main()
{
  vec4 world = model * vec4(position, 1.0);
  worldPosition = world.xyz;
  worldNormal = mat3(model) * normal;
  uv = texCoord;
  gl_Position = viewProjection * world;
}
)";

  std::string literal(float value)
  {
    char text[32];
    std::snprintf(text, sizeof(text), "%.9g", value);
    std::string result = text;
    if(result.find_first_of(".eEn") == std::string::npos)
      result += ".0";
    return result;
  }

  std::string vec3Literal(float x, float y, float z)
  {
    return "vec3(" + literal(x) + ", " + literal(y) + ", " + literal(z) + ")";
  }

  std::string vec3Literal(const SceneColor& color)
  {
    return vec3Literal(color.r, color.g, color.b);
  }

  /**
   * The fragment shader, made for the scene's lights: each light's terms written out with its
   * values as constants (llvmpipe runs a loop over uniform arrays several times slower). Compiled
   * in variants with and without SPECULAR and TEXTURE: llvmpipe runs both sides of a branch.
   */
  std::string fragmentShader(const std::vector<SceneLight>& lights)
  {
    std::string code = R"(
uniform vec3 eye;
uniform vec4 ambientColor;
uniform vec4 diffuseColor;
uniform vec4 specularColor;
uniform vec4 emissionColor;
uniform float shininess;
uniform sampler2D diffuseTexture;
in vec3 worldPosition;
in vec3 worldNormal;
in vec2 uv;
out vec4 color;
void main()
{
  vec3 n = normalize(gl_FrontFacing ? worldNormal : -worldNormal);
#ifdef SPECULAR
  vec3 v = normalize(eye - worldPosition);
#endif
  vec4 diffuse = diffuseColor;
#ifdef TEXTURE
  diffuse *= texture(diffuseTexture, uv);
#endif
  // OpenGL's global ambient light (0.2), then each light.
  vec3 ambientLight = vec3(0.2);
  vec3 diffuseLight = vec3(0.0);
  vec3 specularLight = vec3(0.0);
  vec3 l;
  float attenuation;
  float nl;
)";
    for(const SceneLight& light : lights)
    {
      code += "  // a " + std::string(light.kind == SceneLight::directional ? "directional" : light.kind == SceneLight::spot ? "spot"
                                                                                                                             : "point") +
        " light\n";
      if(light.kind == SceneLight::directional)
      {
        const Vector3f d = light.direction.normalized();
        code += "  l = " + vec3Literal(d.x(), d.y(), d.z()) + ";\n  attenuation = 1.0;\n";
      }
      else
      {
        code += "  l = " + vec3Literal(light.position.x(), light.position.y(), light.position.z()) + " - worldPosition;\n";
        const bool constant = light.linearAttenuation == 0.f && light.quadraticAttenuation == 0.f;
        if(constant)
          code += "  l = normalize(l);\n  attenuation = " + literal(1.f / std::max(light.constantAttenuation, 1e-6f)) + ";\n";
        else
          code += "  {\n    float d = length(l);\n    l /= max(d, 1e-6);\n    attenuation = 1.0 / max(" + literal(light.constantAttenuation) + " + " +
            literal(light.linearAttenuation) + " * d + " + literal(light.quadraticAttenuation) + " * d * d, 1e-6);\n  }\n";
        if(light.kind == SceneLight::spot)
        {
          const Vector3f d = light.direction.normalized();
          code += "  if(dot(-l, " + vec3Literal(d.x(), d.y(), d.z()) + ") < " + literal(std::cos(light.cutoff)) + ")\n    attenuation = 0.0;\n";
        }
      }
      code += "  nl = max(dot(n, l), 0.0);\n";
      code += "  ambientLight += attenuation * " + vec3Literal(light.ambientColor) + ";\n";
      code += "  diffuseLight += (attenuation * nl) * " + vec3Literal(light.diffuseColor) + ";\n";
      code += "#ifdef SPECULAR\n  if(nl > 0.0)\n    specularLight += (attenuation * pow(max(dot(reflect(-l, n), v), 0.0), shininess)) * " +
        vec3Literal(light.specularColor) + ";\n#endif\n";
    }
    code += R"(  vec3 c = emissionColor.rgb + ambientLight * ambientColor.rgb + diffuseLight * diffuse.rgb + specularLight * specularColor.rgb;
  color = vec4(min(c, vec3(1.0)), diffuse.a);
}
)";
    return code;
  }

  void setColor(const GLFunctions& gl, int location, const SceneColor& color)
  {
    const float values[4] = {color.r, color.g, color.b, color.a};
    gl.glUniform4fv(location, 1, values);
  }

  Matrix4f toMatrix(const Pose3f& pose)
  {
    Matrix4f m = Matrix4f::Identity();
    m.block<3, 3>(0, 0) = pose.rotation;
    m.block<3, 1>(0, 3) = pose.translation;
    return m;
  }
}

SceneRenderer::SceneRenderer(OffscreenContext& context, const RenderScene& scene) : context(context), scene(scene), gl(context.gl())
{
  const std::string fragmentCode = fragmentShader(scene.lights);
  for(int variant = 0; variant < numOfVariants; ++variant)
  {
    const std::string defines = std::string("#version 330 core\n") + (variant & specularVariant ? "#define SPECULAR\n" : "") + (variant & textureVariant ? "#define TEXTURE\n" : "");
    const std::string vertexCode = std::string("#version 330 core\n") + vertexShader;
    const std::string code = defines + fragmentCode;
    Program& program = programs[variant];
    program.id = GLProgram::link(gl, vertexCode, code, "the scene shader");
    const auto location = [&](const char* name) { return gl.glGetUniformLocation(program.id, name); };
    program.viewProjection = location("viewProjection");
    program.eye = location("eye");
    program.ambient = location("ambientColor");
    program.diffuse = location("diffuseColor");
    program.specular = location("specularColor");
    program.emission = location("emissionColor");
    program.shininess = location("shininess");
    program.texture = location("diffuseTexture");
  }

  // Meshes: one vertex array each; the instance matrices come from the batch's buffer, bound per draw.
  vertexArrays.resize(scene.meshes.size());
  vertexBuffers.resize(scene.meshes.size());
  gl.glGenVertexArrays(static_cast<GLsizei>(vertexArrays.size()), vertexArrays.data());
  gl.glGenBuffers(static_cast<GLsizei>(vertexBuffers.size()), vertexBuffers.data());
  for(std::size_t m = 0; m < scene.meshes.size(); ++m)
  {
    gl.glBindVertexArray(vertexArrays[m]);
    gl.glBindBuffer(GL_ARRAY_BUFFER, vertexBuffers[m]);
    gl.glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(scene.meshes[m].vertices.size() * sizeof(float)), scene.meshes[m].vertices.data(), GL_STATIC_DRAW);
    for(unsigned attribute = 0; attribute < 3; ++attribute)
    {
      gl.glEnableVertexAttribArray(attribute);
      gl.glVertexAttribPointer(attribute, attribute == 2 ? 2 : 3, GL_FLOAT, GL_FALSE, 8 * sizeof(float), reinterpret_cast<const void*>(static_cast<std::size_t>(attribute) * 3 * sizeof(float)));
    }
  }
  gl.glGenBuffers(1, &instanceBuffer);
  gl.glBindBuffer(GL_ARRAY_BUFFER, instanceBuffer);
  for(const unsigned vertexArray : vertexArrays)
  {
    gl.glBindVertexArray(vertexArray);
    for(unsigned column = 0; column < 4; ++column)
    {
      gl.glEnableVertexAttribArray(3 + column);
      gl.glVertexAttribDivisor(3 + column, 1);
    }
  }

  // Textures, bottom row first as OpenGL expects.
  textures.resize(scene.textures.size());
  gl.glGenTextures(static_cast<GLsizei>(textures.size()), textures.data());
  for(std::size_t t = 0; t < scene.textures.size(); ++t)
  {
    const cv::Mat image = cv::imread(scene.textures[t], cv::IMREAD_UNCHANGED);
    if(image.empty())
      throw std::runtime_error(scene.textures[t] + ": cannot read this texture image");
    cv::Mat rgba;
    if(image.channels() == 4)
      cv::cvtColor(image, rgba, cv::COLOR_BGRA2RGBA);
    else if(image.channels() == 3)
      cv::cvtColor(image, rgba, cv::COLOR_BGR2RGBA);
    else
      cv::cvtColor(image, rgba, cv::COLOR_GRAY2RGBA);
    if(rgba.depth() != CV_8U)
      rgba.convertTo(rgba, CV_8U, rgba.depth() == CV_16U ? 1.0 / 257.0 : 1.0);
    cv::flip(rgba, rgba, 0);
    gl.glBindTexture(GL_TEXTURE_2D, textures[t]);
    gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, rgba.cols, rgba.rows, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data);
    gl.glGenerateMipmap(GL_TEXTURE_2D);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  }
}

SceneRenderer::~SceneRenderer()
{
  gl.glDeleteTextures(static_cast<GLsizei>(textures.size()), textures.data());
  gl.glDeleteBuffers(1, &instanceBuffer);
  gl.glDeleteBuffers(static_cast<GLsizei>(vertexBuffers.size()), vertexBuffers.data());
  gl.glDeleteVertexArrays(static_cast<GLsizei>(vertexArrays.size()), vertexArrays.data());
  for(const Program& program : programs)
    gl.glDeleteProgram(program.id);
}

void SceneRenderer::draw(const CameraView& camera, const ScenePoses& poses)
{
  context.beginFrame();
  gl.glClearColor(scene.background.r, scene.background.g, scene.background.b, 1.f);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glEnable(GL_DEPTH_TEST);
  gl.glDepthFunc(GL_LESS);
  gl.glDisable(GL_CULL_FACE); // SimRobot's meshes are not all closed or consistently wound
  gl.glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  Matrix4f viewProjection = camera.projection * camera.view;
  if(context.flipped())
    viewProjection.row(1) *= -1.f;
  for(const Program& program : programs)
  {
    gl.glUseProgram(program.id);
    gl.glUniformMatrix4fv(program.viewProjection, 1, GL_FALSE, viewProjection.data());
    gl.glUniform3fv(program.eye, 1, camera.eye.data());
    gl.glUniform1i(program.texture, 0);
  }
  int current = -1;

  // All instance matrices of the frame in one upload (replacing a buffer that queued draws still
  // use would make llvmpipe render the frame so far first), then one instanced draw per batch.
  const int ballOwner = static_cast<int>(scene.robots.size());
  models.clear();
  batchStart.assign(scene.batches.size() + 1, 0);
  for(std::size_t b = 0; b < scene.batches.size(); ++b)
  {
    batchStart[b] = models.size();
    for(const int i : scene.batches[b].items)
    {
      const RenderScene::Item& item = scene.items[i];
      if(item.owner < 0)
        models.push_back(toMatrix(item.local));
      else if(item.owner == ballOwner)
        models.push_back(toMatrix(poses.ball * item.local));
      else if(item.owner < static_cast<int>(poses.robots.size()) && (item.owner >= static_cast<int>(poses.robotVisible.size()) || poses.robotVisible[item.owner]))
        models.push_back(toMatrix(poses.robots[item.owner] * item.local));
    }
  }
  batchStart.back() = models.size();
  gl.glBindBuffer(GL_ARRAY_BUFFER, instanceBuffer);
  gl.glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(models.size() * sizeof(Matrix4f)), models.data(), GL_STREAM_DRAW);
  for(std::size_t b = 0; b < scene.batches.size(); ++b)
  {
    const std::size_t count = batchStart[b + 1] - batchStart[b];
    if(!count)
      continue;
    const RenderScene::Batch& batch = scene.batches[b];
    const RenderScene::Surface& surface = scene.surfaces[batch.surface];
    const SceneColor& specularColor = surface.surface.specularColor;
    const int variant = (specularColor.r > 0.f || specularColor.g > 0.f || specularColor.b > 0.f ? specularVariant : 0) | (surface.texture >= 0 ? textureVariant : 0);
    const Program& program = programs[variant];
    if(variant != current)
    {
      gl.glUseProgram(program.id);
      current = variant;
    }
    setColor(gl, program.ambient, surface.surface.ambientColor);
    setColor(gl, program.diffuse, surface.surface.diffuseColor);
    setColor(gl, program.specular, surface.surface.specularColor);
    setColor(gl, program.emission, surface.surface.emissionColor);
    gl.glUniform1f(program.shininess, surface.surface.shininess);
    if(surface.texture >= 0)
    {
      gl.glActiveTexture(GL_TEXTURE0);
      gl.glBindTexture(GL_TEXTURE_2D, textures[surface.texture]);
    }
    // Translucent surfaces (the batches are ordered so that they come last) are blended.
    if(surface.surface.diffuseColor.a < 1.f)
      gl.glEnable(GL_BLEND);
    else
      gl.glDisable(GL_BLEND);
    gl.glBindVertexArray(vertexArrays[batch.mesh]);
    for(unsigned column = 0; column < 4; ++column) // the batch's matrices in this frame's instance buffer
      gl.glVertexAttribPointer(3 + column, 4, GL_FLOAT, GL_FALSE, sizeof(Matrix4f), reinterpret_cast<const void*>((batchStart[b] * 16 + column * 4) * sizeof(float)));
    gl.glDrawArraysInstanced(GL_TRIANGLES, 0, static_cast<GLsizei>(scene.meshes[batch.mesh].triangles() * 3), static_cast<GLsizei>(count));
  }
  gl.glBindVertexArray(0);
}
