#include "terrain/terrain_envelope.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "terrain/bicubic_bspline.h"
#include "terrain/height_grid.h"

namespace towr {
namespace {

/// Separable sliding-window filter over a square of half-width k cells (max or mean),
/// clamped at the borders.
std::vector<double> Filter(const std::vector<double>& a, int nx, int ny, int k, bool max) {
  std::vector<double> tmp(a.size()), out(a.size());
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      double acc = max ? -INFINITY : 0;
      int n = 0;
      for (int q = std::max(0, i - k); q <= std::min(nx - 1, i + k); ++q, ++n) {
        const double v = a[static_cast<size_t>(j) * nx + q];
        acc = max ? std::max(acc, v) : acc + v;
      }
      tmp[static_cast<size_t>(j) * nx + i] = max ? acc : acc / n;
    }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      double acc = max ? -INFINITY : 0;
      int n = 0;
      for (int q = std::max(0, j - k); q <= std::min(ny - 1, j + k); ++q, ++n) {
        const double v = tmp[static_cast<size_t>(q) * nx + i];
        acc = max ? std::max(acc, v) : acc + v;
      }
      out[static_cast<size_t>(j) * nx + i] = max ? acc : acc / n;
    }
  return out;
}

/// In place: a[i] = max_q a[q] - step |i - q| along each row (x) and then each column (y),
/// two linear scans per line (the L1 distance makes the 2D maximum separable).
void LimitSlope(std::vector<double>& a, int nx, int ny, double step) {
  auto scan = [&](size_t first, size_t stride, int n) {
    for (int k = 1; k < n; ++k) {
      double& v = a[first + k * stride];
      v = std::max(v, a[first + (k - 1) * stride] - step);
    }
    for (int k = n - 2; k >= 0; --k) {
      double& v = a[first + k * stride];
      v = std::max(v, a[first + (k + 1) * stride] - step);
    }
  };
  for (int j = 0; j < ny; ++j) scan(static_cast<size_t>(j) * nx, 1, nx);
  for (int i = 0; i < nx; ++i) scan(static_cast<size_t>(i), static_cast<size_t>(nx), ny);
}

}  // namespace

std::vector<double> EnvelopeTerrain::Sample(Eigen::Vector2d lo, Eigen::Vector2d hi,
                                            int margin) {
  origin_ = lo - margin * res_ * Eigen::Vector2d::Ones();
  nx_ = static_cast<int>(std::ceil((hi.x() - lo.x()) / res_)) + 2 * margin + 1;
  ny_ = static_cast<int>(std::ceil((hi.y() - lo.y()) / res_)) + 2 * margin + 1;
  return SampleHeights(base_, origin_, res_, nx_, ny_);
}

EnvelopeTerrain::EnvelopeTerrain(const Terrain& base, Eigen::Vector2d lo, Eigen::Vector2d hi,
                                 double resolution, SlopeLimit limit)
    : Terrain(base.friction()), base_(base), res_(resolution) {
  // A 3-cell margin, as the dilated kind's least: a step up to 3 cells outside the
  // rectangle still casts its ramp into it (a taller one's ramp reaches farther and is cut
  // there; the planner's task box is padded by the legs' reach plus 0.5 m). Beyond the
  // spline's domain the envelope is the terrain itself.
  const std::vector<double> h = Sample(lo, hi, 3);
  const double step = limit.max_slope * res_;
  // Where two neighbouring samples differ by more than the limit allows, the edge lies
  // somewhere between them, and on the high side the terrain keeps its full height up to
  // it: the lower sample is raised to the higher, so that the envelope has the full height
  // from the last sample before a rise (the first after a drop) on and its ramp lies wholly
  // on the low side. (Without, the spline there would be up to one cell's ramp too low.)
  // The tolerance keeps a face of exactly the limit's slope as it is.
  const double jump = step * (1 + 1e-9);
  c_ = h;
  ForEachNeighbourPair(nx_, ny_, [&](size_t a, size_t b) {
    if (h[a] - h[b] > jump) c_[b] = std::max(c_[b], h[a]);
    if (h[b] - h[a] > jump) c_[a] = std::max(c_[a], h[b]);
  });
  LimitSlope(c_, nx_, ny_, step);
}

EnvelopeTerrain EnvelopeTerrain::SlopeLimited(const Terrain& base, Eigen::Vector2d lo,
                                              Eigen::Vector2d hi, double resolution,
                                              double max_slope) {
  if (!(max_slope > 0)) throw std::invalid_argument("EnvelopeTerrain: max_slope must be > 0");
  return EnvelopeTerrain(base, lo, hi, resolution, SlopeLimit{max_slope});
}

EnvelopeTerrain::EnvelopeTerrain(const Terrain& base, Eigen::Vector2d lo, Eigen::Vector2d hi,
                                 double resolution, double dilation, double smoothing)
    : Terrain(base.friction()), base_(base), res_(resolution) {
  const int kd = std::max(0, static_cast<int>(std::ceil(dilation / res_ - 1e-9)));
  const int ks = std::max(0, static_cast<int>(std::floor(smoothing / res_ + 1e-9)));
  const std::vector<double> h = Sample(lo, hi, kd + ks + 3);
  c_ = Filter(Filter(h, nx_, ny_, kd, true), nx_, ny_, ks, false);
}

bool EnvelopeTerrain::Eval(double x, double y, double* h, Eigen::Vector2d* g,
                           Eigen::Matrix2d* H) const {
  // The spline value at control point (i, j) sits at origin + (i, j) res; cell (i, j) spans
  // control points i-1..i+2.
  const double fx = (x - origin_.x()) / res_, fy = (y - origin_.y()) / res_;
  const int i = static_cast<int>(std::floor(fx)), j = static_cast<int>(std::floor(fy));
  if (i < 1 || j < 1 || i + 2 >= nx_ || j + 2 >= ny_) return false;
  const BicubicPatch pt =
      EvaluateBicubicPatch(&c_[static_cast<size_t>(j - 1) * nx_ + (i - 1)], nx_, fx - i, fy - j);
  const double v = pt.v, vx = pt.vx, vy = pt.vy, vxx = pt.vxx, vxy = pt.vxy, vyy = pt.vyy;
  if (h) *h = v;
  if (g) *g = Eigen::Vector2d(vx, vy) / res_;
  if (H) *H << vxx / (res_ * res_), vxy / (res_ * res_), vxy / (res_ * res_), vyy / (res_ * res_);
  return true;
}

double EnvelopeTerrain::Height(double x, double y) const {
  double h;
  return Eval(x, y, &h, nullptr, nullptr) ? h : base_.Height(x, y);
}

Eigen::Vector2d EnvelopeTerrain::Gradient(double x, double y) const {
  Eigen::Vector2d g;
  return Eval(x, y, nullptr, &g, nullptr) ? g : base_.Gradient(x, y);
}

Eigen::Matrix2d EnvelopeTerrain::Hessian(double x, double y) const {
  Eigen::Matrix2d H;
  return Eval(x, y, nullptr, nullptr, &H) ? H : base_.Hessian(x, y);
}

}  // namespace towr
