#pragma once
// Triangle meshes for the renderer: primitives built in code (box, sphere, cylinder, cone,
// disc), the terrain height field, and meshes loaded with assimp (mesh_loader.h).
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace towr {

class Terrain;

/// An indexed triangle mesh with per-vertex normals (float, as the GPU wants it).
struct TriMesh {
  std::vector<Eigen::Vector3f> positions;  ///< [m]
  std::vector<Eigen::Vector3f> normals;    ///< unit
  std::vector<uint32_t> indices;           ///< 3 per triangle, counter-clockwise seen from outside

  size_t NumTriangles() const { return indices.size() / 3; }
  /// Appends `other` transformed by `T` (normals by its rotation part).
  void Append(const TriMesh& other, const Eigen::Affine3f& T = Eigen::Affine3f::Identity());
  /// Axis-aligned bounds; both zero for an empty mesh.
  void Bounds(Eigen::Vector3f* lo, Eigen::Vector3f* hi) const;
};

/// Box centred at the origin with the given full side lengths [m] (flat-shaded faces).
TriMesh MakeBox(const Eigen::Vector3f& size);
/// Unit-radius UV sphere at the origin.
TriMesh MakeSphere(int slices = 24, int stacks = 12);
/// Cylinder of radius 1 from z = 0 to z = 1, side and both caps.
TriMesh MakeCylinder(int slices = 20);
/// Cone of base radius 1 at z = 0, apex at z = 1, with its base cap.
TriMesh MakeCone(int slices = 20);

/// Height field z = h(x, y) over [x0, x1] x [y0, y1] on a tensor grid whose spacing adapts to
/// the terrain: fine (>= `fine` [m]) where the height bends or steps, coarse (<= `coarse` [m])
/// where it is flat, so that linear interpolation between samples is within `tol` [m] of the
/// terrain along the grid lines (curvature measured by second differences on 17 lines across).
/// Normals come from the terrain's own gradient.
TriMesh MakeTerrainMesh(const Terrain& terrain, double x0, double x1, double y0, double y1,
                        double fine = 0.01, double coarse = 0.25, double tol = 0.001);

/// A tube of radius r along a polyline (for the CoM path): one capped cylinder per segment
/// with `slices` sides (the caps close the small gaps at the bends). Segments shorter than
/// 1e-6 m are skipped.
TriMesh MakeTube(const std::vector<Eigen::Vector3f>& points, float radius, int slices = 8);

/// The rigid transform that maps the unit z-axis segment [0,1] to the segment from `a` to `b`
/// with radius `radius` (x/y scaled by radius, z by |b - a|). Identity-like if a == b.
Eigen::Affine3f SegmentTransform(const Eigen::Vector3f& a, const Eigen::Vector3f& b, float radius);

}  // namespace towr
