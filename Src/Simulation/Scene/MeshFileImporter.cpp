/**
 * @file Simulation/Scene/MeshFileImporter.cpp
 */

#include "MeshFileImporter.h"
#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>

namespace
{
  /** A file held in memory, read through the FileReader. */
  class MemoryStream : public Assimp::IOStream
  {
  public:
    explicit MemoryStream(std::shared_ptr<const std::string> content) : content(std::move(content)) {}

    size_t Read(void* buffer, size_t size, size_t count) override
    {
      if(size == 0)
        return 0;
      const size_t available = (content->size() - position) / size;
      const size_t items = std::min(count, available);
      std::memcpy(buffer, content->data() + position, items * size);
      position += items * size;
      return items;
    }

    size_t Write(const void*, size_t, size_t) override { return 0; }

    aiReturn Seek(size_t offset, aiOrigin origin) override
    {
      const size_t base = origin == aiOrigin_SET ? 0 : origin == aiOrigin_CUR ? position
                                                                              : content->size();
      if(base + offset > content->size())
        return aiReturn_FAILURE;
      position = base + offset;
      return aiReturn_SUCCESS;
    }

    size_t Tell() const override { return position; }
    size_t FileSize() const override { return content->size(); }
    void Flush() override {}

  private:
    std::shared_ptr<const std::string> content;
    size_t position = 0;
  };

  /** Assimp's file access, answered by a FileReader; read-only. */
  class ReaderIOSystem : public Assimp::IOSystem
  {
  public:
    explicit ReaderIOSystem(const SceneSource::FileReader& reader) : reader(reader) {}

    bool Exists(const char* path) const override { return content(path) != nullptr; }
    char getOsSeparator() const override { return '/'; }

    Assimp::IOStream* Open(const char* path, const char* mode) override
    {
      if(std::strchr(mode, 'w') || std::strchr(mode, 'a'))
        return nullptr;
      std::shared_ptr<const std::string> file = content(path);
      return file ? new MemoryStream(std::move(file)) : nullptr;
    }

    void Close(Assimp::IOStream* stream) override { delete stream; }

  private:
    std::shared_ptr<const std::string> content(const std::string& path) const
    {
      const auto cached = files.find(path);
      if(cached != files.end())
        return cached->second;
      std::optional<std::string> read = reader(path);
      std::shared_ptr<const std::string> file = read && read->size() <= SceneSource::maxFileSize ? std::make_shared<const std::string>(std::move(*read)) : nullptr;
      files.emplace(path, file);
      return file;
    }

    const SceneSource::FileReader& reader;
    mutable std::map<std::string, std::shared_ptr<const std::string>> files;
  };
}

bool MeshFileImporter::isSupported(const std::string& path)
{
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for(const char* supported : {".obj", ".stl", ".ply", ".gltf", ".glb", ".dae"})
    if(extension == supported)
      return true;
  return false;
}

MeshFileImporter::Result MeshFileImporter::import(const std::string& path, float scale, const SceneSource::FileReader& reader)
{
  if(!isSupported(path))
    throw Error("'" + path + "' is not a mesh file mcsda reads (" + supportedFormats + ")");
  Assimp::Importer importer;
  ReaderIOSystem* files = new ReaderIOSystem(reader);
  importer.SetIOHandler(files); // The importer owns it.
  if(!files->Exists(path.c_str()))
    throw Error("cannot read the mesh file '" + path + "'");
  // Meshes of mixed primitives are split by type (lines and points are skipped below); the node
  // transforms are baked into the vertices.
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals | aiProcess_SortByPType |
    aiProcess_PreTransformVertices | aiProcess_ValidateDataStructure;
  const aiScene* scene = importer.ReadFile(path, flags);
  if(!scene)
    throw Error("cannot import the mesh file '" + path + "': " + importer.GetErrorString());

  Result result;
  SceneMesh& mesh = result.mesh;
  mesh.importedFrom = path;
  std::size_t triangles = 0;
  bool allTextured = scene->mNumMeshes > 0;
  for(unsigned m = 0; m < scene->mNumMeshes; ++m)
  {
    const aiMesh& part = *scene->mMeshes[m];
    if(part.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)
    {
      triangles += part.mNumFaces;
      allTextured = allTextured && part.HasTextureCoords(0);
    }
  }
  if(triangles == 0)
    throw Error("the mesh file '" + path + "' has no triangles");
  if(triangles > maxTriangles)
    throw Error("the mesh file '" + path + "' has " + std::to_string(triangles) + " triangles, more than " + std::to_string(maxTriangles));

  for(unsigned m = 0; m < scene->mNumMeshes; ++m)
  {
    const aiMesh& part = *scene->mMeshes[m];
    if(!(part.mPrimitiveTypes & aiPrimitiveType_TRIANGLE))
      continue;
    const int first = static_cast<int>(mesh.vertices.size());
    for(unsigned v = 0; v < part.mNumVertices; ++v)
    {
      const aiVector3D& p = part.mVertices[v];
      mesh.vertices.emplace_back(p.x * scale, p.y * scale, p.z * scale);
      Vector3f normal = part.HasNormals() ? Vector3f(part.mNormals[v].x, part.mNormals[v].y, part.mNormals[v].z) : Vector3f::Zero();
      mesh.normals.push_back(normal.norm() > 0.f ? Vector3f(normal.normalized()) : Vector3f::UnitZ());
      if(allTextured)
        mesh.texCoords.emplace_back(part.mTextureCoords[0][v].x, part.mTextureCoords[0][v].y);
    }
    for(unsigned f = 0; f < part.mNumFaces; ++f)
    {
      const aiFace& face = part.mFaces[f];
      if(face.mNumIndices != 3)
        continue;
      const std::array<int, 3> corners = {first + static_cast<int>(face.mIndices[0]), first + static_cast<int>(face.mIndices[1]), first + static_cast<int>(face.mIndices[2])};
      mesh.triangles.push_back({corners, corners});
    }
  }

  if(scene->mNumMaterials > 0)
  {
    const aiMaterial& material = *scene->mMaterials[scene->mMeshes[0]->mMaterialIndex];
    aiColor4D diffuse;
    if(material.Get(AI_MATKEY_COLOR_DIFFUSE, diffuse) == AI_SUCCESS)
    {
      result.hasColor = true;
      result.color = SceneColor{std::clamp(diffuse.r, 0.f, 1.f), std::clamp(diffuse.g, 0.f, 1.f), std::clamp(diffuse.b, 0.f, 1.f), std::clamp(diffuse.a, 0.f, 1.f)};
    }
  }
  return result;
}
