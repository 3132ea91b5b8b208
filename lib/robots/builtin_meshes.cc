#include "robots/builtin_meshes.h"

namespace towr {

const BuiltinMesh* FindBuiltinMesh(const std::string& name) {
  for (const auto& mesh : BuiltinMeshes()) {
    if (mesh.name == name) return &mesh;
  }
  return nullptr;
}

std::string BuiltinMeshNames() {
  std::string out;
  for (const auto& mesh : BuiltinMeshes()) out += (out.empty() ? "" : ", ") + mesh.name;
  return out;
}

}  // namespace towr
