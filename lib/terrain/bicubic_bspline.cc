#include "terrain/bicubic_bspline.h"

namespace towr {
namespace {

/// Uniform cubic B-spline basis at t in [0, 1] and its first two derivatives (per cell).
void Basis(double t, double b[4], double db[4], double ddb[4]) {
  const double t2 = t * t, t3 = t2 * t, s = 1 - t;
  b[0] = s * s * s / 6;
  b[1] = (3 * t3 - 6 * t2 + 4) / 6;
  b[2] = (-3 * t3 + 3 * t2 + 3 * t + 1) / 6;
  b[3] = t3 / 6;
  db[0] = -s * s / 2;
  db[1] = (3 * t2 - 4 * t) / 2;
  db[2] = (-3 * t2 + 2 * t + 1) / 2;
  db[3] = t2 / 2;
  ddb[0] = s;
  ddb[1] = 3 * t - 2;
  ddb[2] = 1 - 3 * t;
  ddb[3] = t;
}

}  // namespace

BicubicPatch EvaluateBicubicPatch(const double* c, int stride, double tx, double ty) {
  double bx[4], dbx[4], ddbx[4], by[4], dby[4], ddby[4];
  Basis(tx, bx, dbx, ddbx);
  Basis(ty, by, dby, ddby);
  // Partial sums over x for each row q: s = sum_p c B, sx = sum_p c B', sxx = sum_p c B''.
  BicubicPatch r;
  for (int q = 0; q < 4; ++q) {
    const double* row = c + static_cast<long>(q) * stride;
    double s = 0, sx = 0, sxx = 0;
    for (int p = 0; p < 4; ++p) {
      s += row[p] * bx[p];
      sx += row[p] * dbx[p];
      sxx += row[p] * ddbx[p];
    }
    r.v += s * by[q];
    r.vx += sx * by[q];
    r.vy += s * dby[q];
    r.vxx += sxx * by[q];
    r.vxy += sx * dby[q];
    r.vyy += s * ddby[q];
  }
  return r;
}

}  // namespace towr
