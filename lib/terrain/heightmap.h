#pragma once
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "terrain/terrain.h"

// Height-map terrain (SPEC §5, issue 3): a regular grid of heights read from a CSV file or a
// 16-bit grayscale PNG, interpolated by a C2 bicubic spline. docs/heightmap.md describes the
// file formats, the interpolation and the behaviour outside the grid.

namespace towr {

/// Smallest grid the reader accepts, per side (a bicubic patch needs 4x4 samples).
constexpr int kHeightGridMinSize = 4;
/// Largest grid the reader accepts: per side and in total (4096 x 4096 samples, ~130 MB of
/// spline coefficients); a bigger file is almost certainly a mistake in the resolution.
constexpr int kHeightGridMaxSide = 16384;
constexpr long kHeightGridMaxCells = 4096L * 4096L;

/// Heights on a regular grid: sample (i, j) (column i, row j) belongs to the world point
/// (x0 + i res, y0 + j res); origin and resolution are kept by the terrain, not here.
struct HeightGrid {
  int nx = 0;             ///< number of columns (samples along x)
  int ny = 0;             ///< number of rows (samples along y)
  std::vector<double> z;  ///< [m] heights, z[j * nx + i], z_scale and z_offset applied
  double At(int i, int j) const { return z[static_cast<size_t>(j) * nx + i]; }
};

/// Reads a CSV grid: one line per row j (the first data line is j = 0, i.e. y = y0), comma
/// separated numbers per column i; blank lines and lines starting with '#' are skipped.
/// Heights are z_offset + z_scale * value [m].
/// Throws InputError(path, line, column, "", what) on ragged rows, non-numbers, NaN/inf, a grid
/// smaller than kHeightGridMinSize or larger than the limits, or a file that cannot be read.
HeightGrid ReadHeightGridCsv(const std::string& path, double z_scale, double z_offset);

/// Reads a 16-bit grayscale PNG (no alpha, no palette): pixel (column i, row j counted from the
/// top of the image) is sample (i, j), height z_offset + z_scale * value with value in
/// 0..65535. Throws InputError(path, 0, 0, "", what) for other bit depths or colour types, a
/// corrupt file, or a grid outside the size limits.
HeightGrid ReadHeightGridPng(const std::string& path, double z_scale, double z_offset);

/// Dispatches on the extension (.csv or .png, any case); other extensions are an InputError.
HeightGrid ReadHeightGrid(const std::string& path, double z_scale, double z_offset);

/// Terrain h(x, y) interpolating a height grid with a C2 bicubic spline.
///
/// With u = (x - x0)/res and v = (y - y0)/res, h(x, y) = sum_{a,b} c_ab B(u - a) B(v - b), B the
/// uniform cubic B-spline, a = -1..nx, b = -1..ny. The coefficients c are chosen so that h equals
/// every sample (h(x0 + i res, y0 + j res) = z_ij) and the slope across the grid's border is
/// zero (clamped end condition c_{-1} = c_1, c_n = c_{n-2} in each direction, solved as two
/// passes of a tridiagonal system). Value, gradient and Hessian are analytic; they are
/// continuous inside the grid (C2).
///
/// Outside the grid the point is clamped to the nearest grid point: h(x, y) = h(clamp(x),
/// clamp(y)), the gradient component across the border is 0 and so is the Hessian row. Because
/// the spline's slope across the border is zero, height, gradient and normal stay continuous
/// over the border; only the curvature jumps there. A NaN coordinate gives NaN.
class HeightMapTerrain : public Terrain {
 public:
  /// `grid` must hold at least 2 x 2 samples; `resolution` > 0 [m]; origin [m] is the world xy
  /// of sample (0, 0).
  HeightMapTerrain(HeightGrid grid, Eigen::Vector2d origin, double resolution, double friction);

  double Height(double x, double y) const override;
  Eigen::Vector2d Gradient(double x, double y) const override;
  Eigen::Matrix2d Hessian(double x, double y) const override;

  const HeightGrid& grid() const { return grid_; }
  Eigen::Vector2d origin() const { return origin_; }
  double resolution() const { return res_; }
  /// [m] world xy of the last sample (nx - 1, ny - 1).
  Eigen::Vector2d max_corner() const;

 private:
  /// Value, gradient and Hessian at (x, y) (any output may be null).
  void Eval(double x, double y, double* h, Eigen::Vector2d* g, Eigen::Matrix2d* H) const;

  HeightGrid grid_;
  Eigen::Vector2d origin_;
  double res_;
  std::vector<double> c_;  ///< spline coefficients c_ab, (nx + 2) x (ny + 2), row-major in y
};

}  // namespace towr
