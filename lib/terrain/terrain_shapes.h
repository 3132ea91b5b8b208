#pragma once
#include <vector>

#include <Eigen/Dense>

#include "terrain/terrain.h"

// The analytic terrain shapes behind MakeTerrain(). Each piece of a piecewise shape is a
// half-open interval [a, b) in x: at a breakpoint the value, gradient and Hessian are those of
// the piece to the right. The chimney walls include their boundary line (y = +-y_start).
// Parameters are taken as given; MakeTerrain() validates them before construction.

namespace towr {

/// Flat ground h(x, y) = height [m].
class FlatTerrain : public Terrain {
 public:
  FlatTerrain(double height, double friction);
  double Height(double x, double y) const override;
  Eigen::Vector2d Gradient(double x, double y) const override;
  Eigen::Matrix2d Hessian(double x, double y) const override;

 private:
  double height_;  ///< [m]
};

/// Block with a linear ramp, a = start, r = ramp, L = length, H = height [m]:
///   h = H (x - a)/r  on [a, a + r),   h = H on [a + r, a + L),   h = 0 elsewhere.
/// Piecewise linear: Hessian 0. With r = 0 the block is a step.
class BlockTerrain : public Terrain {
 public:
  BlockTerrain(double start, double length, double height, double ramp, double friction);
  double Height(double x, double y) const override;
  Eigen::Vector2d Gradient(double x, double y) const override;
  Eigen::Matrix2d Hessian(double x, double y) const override;

 private:
  double start_;   ///< [m] x where the ramp starts
  double length_;  ///< [m] ramp + top length
  double height_;  ///< [m]
  double ramp_;    ///< [m] x-length of the ramp
};

/// Stairs, a = start, w = step_width, h_k = step_heights[k] (k = 0..n-1), t = top_width [m]:
///   h = h_k on [a + k w, a + (k+1) w) for k < n-1,  h = h_{n-1} on [a + (n-1) w, a + (n-1) w + t),
///   h = 0 elsewhere. Piecewise constant: gradient and Hessian 0.
class StairsTerrain : public Terrain {
 public:
  StairsTerrain(double start, double step_width, std::vector<double> step_heights,
                double top_width, double friction);
  double Height(double x, double y) const override;
  Eigen::Vector2d Gradient(double x, double y) const override;
  Eigen::Matrix2d Hessian(double x, double y) const override;

 private:
  double start_;                      ///< [m]
  double step_width_;                 ///< [m]
  std::vector<double> step_heights_;  ///< [m]
  double top_width_;                  ///< [m]
};

/// Parabolic gap (thesis 5.5.1.3), a = start, w = width, d = depth, x_c = a + w/2 [m]:
///   h = 4 d / w^2 (x - x_c)^2 - d  on [a, a + w),  0 elsewhere (continuous, h(a) = h(a+w) = 0).
///   h_x = 8 d / w^2 (x - x_c),  h_xx = 8 d / w^2 [1/m] inside.
class GapTerrain : public Terrain {
 public:
  GapTerrain(double start, double width, double depth, double friction);
  double Height(double x, double y) const override;
  Eigen::Vector2d Gradient(double x, double y) const override;
  Eigen::Matrix2d Hessian(double x, double y) const override;

 private:
  double start_;  ///< [m]
  double width_;  ///< [m]
  double depth_;  ///< [m]
};

/// Ridge, a = start, u = up_length, l = down_length, H = height [m]:
///   h = H (x - a)/u on [a, a + u),  h = H - H (x - a - u)/l on [a + u, a + u + l),  0 elsewhere.
/// Piecewise linear (continuous): Hessian 0.
class SlopeTerrain : public Terrain {
 public:
  SlopeTerrain(double start, double up_length, double down_length, double height,
               double friction);
  double Height(double x, double y) const override;
  Eigen::Vector2d Gradient(double x, double y) const override;
  Eigen::Matrix2d Hessian(double x, double y) const override;

 private:
  double start_;        ///< [m]
  double up_length_;    ///< [m]
  double down_length_;  ///< [m]
  double height_;       ///< [m] crest height
};

/// Chimney with one wall on the left (+y), a = start, L = length, y_s = y_start, s = slope:
///   h = s (y - y_s) for x in [a, a + L) and y >= y_s,  0 elsewhere. Hessian 0.
class ChimneyTerrain : public Terrain {
 public:
  ChimneyTerrain(double start, double length, double y_start, double slope, double friction);
  double Height(double x, double y) const override;
  Eigen::Vector2d Gradient(double x, double y) const override;
  Eigen::Matrix2d Hessian(double x, double y) const override;

 private:
  double start_;    ///< [m]
  double length_;   ///< [m]
  double y_start_;  ///< [m]
  double slope_;    ///< [-] dh/dy of the wall
};

/// Left wall then right wall, a = start, L = length, y_s = y_start, s = slope:
///   h = s (y - y_s)  for x in [a, a + L) and y >= y_s,
///   h = -s (y + y_s) for x in [a + L, a + 2L) and y <= -y_s,  0 elsewhere. Hessian 0.
class ChimneyLRTerrain : public Terrain {
 public:
  ChimneyLRTerrain(double start, double length, double y_start, double slope, double friction);
  double Height(double x, double y) const override;
  Eigen::Vector2d Gradient(double x, double y) const override;
  Eigen::Matrix2d Hessian(double x, double y) const override;

 private:
  double start_;    ///< [m]
  double length_;   ///< [m] x-length of each wall
  double y_start_;  ///< [m]
  double slope_;    ///< [-]
};

}  // namespace towr
