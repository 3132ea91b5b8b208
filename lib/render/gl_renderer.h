#pragma once
// Off-screen OpenGL renderer on OSMesa (software, llvmpipe: no display, no GPU). The only file
// that includes GL/OSMesa is gl_renderer.cc.
#include <memory>
#include <string>

#include "render/draw_list.h"
#include "render/image.h"
#include "render/mesh.h"

namespace towr {

/// Draws DrawLists into images of a fixed size. One per thread; it owns its OSMesa context and
/// makes it current in every call. Meshes are uploaded once (AddMesh) and drawn many times.
/// Shading: Lambert + hemisphere ambient + Blinn-Phong highlight per vertex, two-sided (user
/// meshes with inconsistent winding still look right), a world-xy grid per pixel on items with
/// `grid`, distance fog, and optional multisampling (msaa_samples > 1, when available).
class FrameRenderer {
 public:
  /// Creates a `width` x `height` context (OpenGL 3.3 core). Throws std::runtime_error if
  /// OSMesa cannot create it or the shaders do not compile (the message says which).
  FrameRenderer(int width, int height, int msaa_samples = 1);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  /// Uploads a mesh; returns its handle for DrawItem::mesh.
  int AddMesh(const TriMesh& mesh);
  /// Renders `list` into `out` (resized to width x height).
  void Render(const DrawList& list, Image* out);

  int width() const;
  int height() const;
  /// GL_RENDERER and GL_VERSION strings, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core...)".
  std::string Description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace towr
