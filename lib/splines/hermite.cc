#include "splines/hermite.h"

namespace towr {

HermiteWeights ComputeHermiteWeights(double tau, double T) {
  // Coefficient weights over (x0, v0, x1, v1) and their T-derivatives.
  const double T2 = T * T, T3 = T2 * T, T4 = T3 * T;
  const double a2[4] = {-3 / T2, -2 / T, 3 / T2, -1 / T};
  const double a3[4] = {2 / T3, 1 / T2, -2 / T3, 1 / T2};
  const double da2[4] = {6 / T3, 2 / T2, -6 / T3, 1 / T2};
  const double da3[4] = {-6 / T4, -2 / T3, 6 / T4, -2 / T3};
  const double a0[4] = {1, 0, 0, 0};
  const double a1[4] = {0, 1, 0, 0};
  const double t = tau, t2 = tau * tau, t3 = t2 * tau;
  HermiteWeights h;
  for (int j = 0; j < 4; ++j) {
    h.w[0][j] = a0[j] + a1[j] * t + a2[j] * t2 + a3[j] * t3;
    h.w[1][j] = a1[j] + 2 * a2[j] * t + 3 * a3[j] * t2;
    h.w[2][j] = 2 * a2[j] + 6 * a3[j] * t;
    h.w[3][j] = 6 * a3[j];
    h.dT[0][j] = da2[j] * t2 + da3[j] * t3;
    h.dT[1][j] = 2 * da2[j] * t + 3 * da3[j] * t2;
    h.dT[2][j] = 2 * da2[j] + 6 * da3[j] * t;
    h.dT[3][j] = 6 * da3[j];
  }
  return h;
}

BezierWeights ComputeBezierWeights(double T) {
  BezierWeights b = {};
  b.c[0][0] = 1;
  b.c[1][0] = 1;
  b.c[1][1] = T / 3;
  b.dT[1][1] = 1.0 / 3;
  b.c[2][2] = 1;
  b.c[2][3] = -T / 3;
  b.dT[2][3] = -1.0 / 3;
  b.c[3][2] = 1;
  return b;
}

}  // namespace towr
