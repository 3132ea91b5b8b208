#pragma once
#include <vector>

#include "terrain/terrain.h"

namespace towr {

/// A smooth upper envelope of another terrain over an xy rectangle, for constraints that keep
/// something *above* the ground (swinging feet). Built numerically, so it works for any
/// Terrain (analytic shapes and height maps):
///   1. h sampled on a grid of spacing `resolution` [m] over the rectangle (plus a margin),
///   2. max-filtered over a square of half-width `dilation` [m],
///   3. averaged over a square of half-width `smoothing` [m],
///   4. represented by a uniform bicubic B-spline with these grid values as control points
///      (C2, analytic gradient and Hessian, no overshoot: every value is a convex
///      combination of the 4x4 neighbouring control points).
/// With dilation >= smoothing + 2 resolution, the envelope is >= h at every grid sample it
/// covers: edges and steps become smooth ramps that start `dilation` before them instead of
/// near-vertical walls, so clearance rows against it have informative gradients. On a plane
/// of slope s it lies about s * dilation above the plane. Outside the rectangle it is the
/// original terrain. With dilation 0 it is not an envelope but a smoothed copy (the planner's
/// stage 0): steps become ramps of 2 `smoothing`, planes stay planes.
class EnvelopeTerrain : public Terrain {
 public:
  EnvelopeTerrain(const Terrain& base, Eigen::Vector2d lo, Eigen::Vector2d hi,
                  double resolution, double dilation, double smoothing);

  double Height(double x, double y) const override;
  Eigen::Vector2d Gradient(double x, double y) const override;
  Eigen::Matrix2d Hessian(double x, double y) const override;

 private:
  /// Value, gradient and Hessian at (x, y); false outside the spline's domain.
  bool Eval(double x, double y, double* h, Eigen::Vector2d* g, Eigen::Matrix2d* H) const;

  const Terrain& base_;
  Eigen::Vector2d origin_;  ///< world xy of control point (0, 0)
  double res_;
  int nx_ = 0, ny_ = 0;
  std::vector<double> c_;  ///< control points, row-major in y
};

}  // namespace towr
