#pragma once
// Body meshes read with assimp (the only file that includes it: mesh_loader.cc).
#include <string>

#include "render/mesh.h"

namespace towr {

/// Reads every mesh of a model file (OBJ, STL, DAE, PLY, ... whatever assimp reads), with node
/// transforms applied, triangulated, with smooth normals generated where the file has none.
/// Throws std::runtime_error naming the file and assimp's message on failure or an empty scene.
TriMesh LoadMeshFile(const std::string& path);

/// Same from a file held in memory; `format_hint` is the extension ("obj", "stl", ...),
/// `display_name` names it in messages.
TriMesh LoadMeshFromMemory(const std::string& data, const std::string& format_hint,
                           const std::string& display_name);

/// The body mesh of a robot's `visual.mesh`: a path, or "builtin:NAME" for a mesh compiled into
/// the binary (robots/builtin_meshes.h). Throws std::runtime_error if it cannot be read.
TriMesh LoadRobotMesh(const std::string& mesh);

}  // namespace towr
