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
///
/// A second kind (SlopeLimited): step 2 is instead the least surface above the samples
/// whose slope along x and along y is at most `max_slope`, h1(p) = max_q h(q) - max_slope
/// |p - q|_1 over the grid, after raising the lower of two neighbouring samples that differ
/// by more than max_slope * resolution to the higher one (the edge lies between them). It
/// is h itself wherever h's slopes along x and y are at most the limit and no steeper
/// feature lies within (its height difference) / max_slope (planes, slopes, hills, the
/// chimney walls of slope 3); a step or a steeper face gets a ramp of that slope along x
/// or y in front of it (a 0.2 m stair with slope 5: 4 cm plus one cell; across a diagonal
/// edge the ramp is steeper, up to sqrt(2) max_slope). No averaging: the B-spline alone
/// rounds a kink by (change of slope) * resolution / 6 below the samples: 8 mm where a
/// ramp of slope 5 meets a flat top on the 1 cm grid, twice that on a ridge of two such
/// ramps, more at a peak, and proportionally more on the coarser grid of large tasks.
class EnvelopeTerrain : public Terrain {
 public:
  EnvelopeTerrain(const Terrain& base, Eigen::Vector2d lo, Eigen::Vector2d hi,
                  double resolution, double dilation, double smoothing);
  /// The slope-limited envelope (above); max_slope > 0.
  static EnvelopeTerrain SlopeLimited(const Terrain& base, Eigen::Vector2d lo,
                                      Eigen::Vector2d hi, double resolution, double max_slope);

  double Height(double x, double y) const override;
  Eigen::Vector2d Gradient(double x, double y) const override;
  Eigen::Matrix2d Hessian(double x, double y) const override;

 private:
  /// Value, gradient and Hessian at (x, y); false outside the spline's domain.
  bool Eval(double x, double y, double* h, Eigen::Vector2d* g, Eigen::Matrix2d* H) const;

  struct SlopeLimit {
    double max_slope;
  };
  EnvelopeTerrain(const Terrain& base, Eigen::Vector2d lo, Eigen::Vector2d hi,
                  double resolution, SlopeLimit limit);
  /// Samples base_ on the grid (origin_, nx_, ny_ set from lo, hi and `margin` cells).
  std::vector<double> Sample(Eigen::Vector2d lo, Eigen::Vector2d hi, int margin);

  const Terrain& base_;
  Eigen::Vector2d origin_;  ///< world xy of control point (0, 0)
  double res_;
  int nx_ = 0, ny_ = 0;
  std::vector<double> c_;  ///< control points, row-major in y
};

}  // namespace towr
