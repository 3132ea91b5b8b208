#include "formulations/zmp_footholds/support_polygon.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace towr {
namespace {

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

std::vector<int> ConvexHullCcw(const std::vector<Eigen::Vector2d>& points) {
  const int n = static_cast<int>(points.size());
  std::vector<int> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](int a, int b) {
    return points[a].x() < points[b].x() ||
           (points[a].x() == points[b].x() && points[a].y() < points[b].y());
  });
  double spread = 0;
  for (int i = 0; i < n; ++i) spread = std::max(spread, (points[i] - points[idx[0]]).norm());
  // Twice the area of a triangle below this counts as collinear.
  const double eps = 1e-9 * std::max(spread * spread, 1e-12);
  std::vector<int> hull(2 * std::max(n, 1));
  int k = 0;
  for (int i = 0; i < n; ++i) {  // lower chain
    while (k >= 2 && Cross(points[hull[k - 2]], points[hull[k - 1]], points[idx[i]]) <= eps) --k;
    hull[k++] = idx[i];
  }
  for (int i = n - 2, lower = k + 1; i >= 0; --i) {  // upper chain
    while (k >= lower && Cross(points[hull[k - 2]], points[hull[k - 1]], points[idx[i]]) <= eps)
      --k;
    hull[k++] = idx[i];
  }
  hull.resize(std::max(0, k - 1));  // the last point repeats the first
  // Repeated points collapse to one index: drop consecutive duplicates by position.
  std::vector<int> out;
  for (int i : hull) {
    if (out.empty() || (points[i] - points[out.back()]).norm() > 1e-12) out.push_back(i);
  }
  if (out.size() > 1 && (points[out.front()] - points[out.back()]).norm() <= 1e-12) out.pop_back();
  return out;
}

double SignedEdgeDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                          const Eigen::Vector2d& q) {
  const double d = (b - a).norm();
  if (!(d > 0)) throw std::invalid_argument("SignedEdgeDistance: edge of zero length");
  return (q.x() * (a.y() - b.y()) + q.y() * (b.x() - a.x()) + a.x() * b.y() - b.x() * a.y()) / d;
}

double InsideDistance(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& q) {
  double best = std::numeric_limits<double>::infinity();
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    best = std::min(best, SignedEdgeDistance(poly[i], poly[(i + 1) % n], q));
  }
  return best;
}

Eigen::VectorXd SupportWeights(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& q) {
  const int n = static_cast<int>(poly.size());
  if (n < 3) throw std::invalid_argument("SupportWeights: polygon with fewer than 3 vertices");
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  double scale = 0;
  for (int i = 0; i < n; ++i) scale = std::max(scale, (poly[i] - poly[0]).norm());
  // Twice the signed area of (q, v_i, v_{i+1}) per edge i.
  Eigen::VectorXd area(n);
  for (int i = 0; i < n; ++i) area[i] = Cross(q, poly[i], poly[(i + 1) % n]);
  if (area.minCoeff() > 1e-9 * scale * scale) {
    for (int i = 0; i < n; ++i) {
      const int prev = (i + n - 1) % n;
      const double corner = Cross(poly[prev], poly[i], poly[(i + 1) % n]);
      w[i] = corner / (area[prev] * area[i]);
    }
    return w / w.sum();
  }
  // On or outside the boundary: the closest point of the boundary.
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % n];
    const double s = std::clamp((q - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    const double dist = (a + s * (b - a) - q).norm();
    if (dist < best) {
      best = dist;
      w.setZero();
      w[i] = 1 - s;
      w[(i + 1) % n] = s;
    }
  }
  return w;
}

}  // namespace towr
