#pragma once
#include <Eigen/Dense>

namespace towr {

/// Cubic Hermite polynomial on [0, T] from end values and derivatives (thesis A.5):
///   x(tau) = a0 + a1 tau + a2 tau^2 + a3 tau^3,
///   a0 = x0, a1 = v0, a2 = -(3(x0 - x1) + T(2 v0 + v1)) / T^2, a3 = (2(x0 - x1) + T(v0 + v1)) / T^3.
/// Weights give x^(k)(tau) = w[k][0] x0 + w[k][1] v0 + w[k][2] x1 + w[k][3] v1 (k = 0, 1, 2, 3)
/// and dT[k] = d x^(k)(tau) / dT at fixed tau, so the same weights apply to every dimension.
struct HermiteWeights {
  double w[4][4];  ///< [derivative order][x0, v0, x1, v1]
  double dT[4][4]; ///< d w / dT at fixed tau
};

/// Computes the weights at local time tau in a polynomial of duration T (T > 0).
HermiteWeights ComputeHermiteWeights(double tau, double T);

/// Bezier control points of the cubic: b0 = x0, b1 = x0 + v0 T/3, b2 = x1 - v1 T/3, b3 = x1.
/// Returns weights c[i][0..3] over (x0, v0, x1, v1) for b_i; dT[i] = d b_i / dT.
struct BezierWeights {
  double c[4][4];
  double dT[4][4];
};
BezierWeights ComputeBezierWeights(double T);

}  // namespace towr
