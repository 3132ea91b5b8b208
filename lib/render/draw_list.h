#pragma once
// What the OpenGL renderer draws for one frame: a camera and instances of uploaded meshes.
// Pure data and matrix math, no OpenGL (the only file that includes GL is gl_renderer.cc).
#include <vector>

#include <Eigen/Dense>

namespace towr {

/// A pinhole camera looking from `eye` at `target`, z up.
struct Camera {
  Eigen::Vector3f eye = Eigen::Vector3f(0, -3, 1);
  Eigen::Vector3f target = Eigen::Vector3f::Zero();
  Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
  float fov_y_deg = 40.f;  ///< [deg] vertical field of view
  float z_near = 0.05f;    ///< [m]
  float z_far = 60.f;      ///< [m]

  Eigen::Matrix4f View() const;
  Eigen::Matrix4f Projection(float aspect) const;
  /// Projection() * View().
  Eigen::Matrix4f ViewProjection(float aspect) const;
};

/// One mesh instance.
struct DrawItem {
  int mesh = 0;                                        ///< handle from FrameRenderer::AddMesh
  Eigen::Affine3f model = Eigen::Affine3f::Identity(); ///< mesh frame -> world
  Eigen::Vector3f color = Eigen::Vector3f(0.8f, 0.8f, 0.8f);  ///< linear RGB 0..1
  bool grid = false;        ///< draw the world-xy metre grid on it (terrain)
  float specular = 0.25f;   ///< [-] highlight strength
};

struct DrawList {
  Camera camera;
  Eigen::Vector3f background = Eigen::Vector3f(0.87f, 0.91f, 0.96f);
  Eigen::Vector3f light_dir = Eigen::Vector3f(0.35f, -0.45f, 0.82f).normalized();  ///< to light
  float fog_start = 8.f;   ///< [m] from the eye: distant terrain fades into the background
  float fog_end = 30.f;    ///< [m]
  std::vector<DrawItem> items;
};

}  // namespace towr
