#pragma once
// Body meshes shipped in lib/robots/meshes/ and compiled into the binary (like the presets), so
// an installed towr-cli needs no data path. A robot YAML names one as `mesh: builtin:NAME.obj`.
#include <string>
#include <vector>

namespace towr {

struct BuiltinMesh {
  std::string name;  ///< file name, e.g. "anymal.obj"
  std::string data;  ///< the file's content
};

/// All built-in meshes, sorted by name (generated at build time).
const std::vector<BuiltinMesh>& BuiltinMeshes();
/// The mesh called `name` (exact file name), or nullptr.
const BuiltinMesh* FindBuiltinMesh(const std::string& name);
/// "anymal.obj, biped.obj, ..." for messages.
std::string BuiltinMeshNames();

}  // namespace towr
