#pragma once

namespace towr {

/// Value and derivatives of a uniform bicubic B-spline inside one cell, in cell units
/// (divide first derivatives by the spacing, second ones by its square).
struct BicubicPatch {
  double v = 0, vx = 0, vy = 0, vxx = 0, vxy = 0, vyy = 0;
};

/// Evaluates the cell whose 4 x 4 control points start at `c` (control point (0, 0) of the
/// cell, row-major in y with `stride` values per row) at local coordinates tx, ty in [0, 1].
/// Used by the height-map terrain and the terrain envelope.
BicubicPatch EvaluateBicubicPatch(const double* c, int stride, double tx, double ty);

}  // namespace towr
