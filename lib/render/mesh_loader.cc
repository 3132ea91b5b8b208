#include "render/mesh_loader.h"

#include <stdexcept>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "robots/builtin_meshes.h"

namespace towr {

namespace {

constexpr unsigned kFlags = aiProcess_Triangulate | aiProcess_GenSmoothNormals |
                            aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices |
                            aiProcess_SortByPType;

TriMesh Convert(const aiScene* scene, const std::string& name, const char* error) {
  if (scene == nullptr) {
    throw std::runtime_error(name + ": cannot read mesh: " + (error ? error : "unknown error"));
  }
  TriMesh out;
  for (unsigned mi = 0; mi < scene->mNumMeshes; ++mi) {
    const aiMesh* mesh = scene->mMeshes[mi];
    if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;  // points, lines
    const uint32_t base = static_cast<uint32_t>(out.positions.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      out.positions.emplace_back(p.x, p.y, p.z);
      if (mesh->HasNormals()) {
        const aiVector3D& n = mesh->mNormals[v];
        out.normals.emplace_back(n.x, n.y, n.z);
      } else {
        out.normals.emplace_back(0.f, 0.f, 1.f);
      }
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (int k = 0; k < 3; ++k) out.indices.push_back(base + face.mIndices[k]);
    }
  }
  if (out.indices.empty()) throw std::runtime_error(name + ": the mesh file has no triangles");
  return out;
}

}  // namespace

TriMesh LoadMeshFile(const std::string& path) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, kFlags);
  return Convert(scene, path, importer.GetErrorString());
}

TriMesh LoadMeshFromMemory(const std::string& data, const std::string& format_hint,
                           const std::string& display_name) {
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFileFromMemory(data.data(), data.size(), kFlags, format_hint.c_str());
  return Convert(scene, display_name, importer.GetErrorString());
}

TriMesh LoadRobotMesh(const std::string& mesh) {
  const std::string kPrefix = "builtin:";
  if (mesh.compare(0, kPrefix.size(), kPrefix) == 0) {
    const std::string name = mesh.substr(kPrefix.size());
    const BuiltinMesh* builtin = FindBuiltinMesh(name);
    if (builtin == nullptr) {
      throw std::runtime_error("no built-in mesh '" + name + "' (built in: " +
                               BuiltinMeshNames() + ")");
    }
    const size_t dot = name.rfind('.');
    const std::string hint = dot == std::string::npos ? "obj" : name.substr(dot + 1);
    return LoadMeshFromMemory(builtin->data, hint, mesh);
  }
  return LoadMeshFile(mesh);
}

}  // namespace towr
