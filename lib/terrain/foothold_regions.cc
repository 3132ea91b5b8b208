#include "terrain/foothold_regions.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "terrain/height_grid.h"

namespace towr {
namespace {

/// (nx+1) x (ny+1) prefix sums of a row-major nx x ny flag grid.
std::vector<int> PrefixSums(const std::vector<char>& flag, int nx, int ny) {
  std::vector<int> s(static_cast<size_t>(nx + 1) * (ny + 1), 0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      s[static_cast<size_t>(j + 1) * (nx + 1) + i + 1] =
          flag[static_cast<size_t>(j) * nx + i] + s[static_cast<size_t>(j) * (nx + 1) + i + 1] +
          s[static_cast<size_t>(j + 1) * (nx + 1) + i] - s[static_cast<size_t>(j) * (nx + 1) + i];
  return s;
}

/// Sum of a flag grid over [i0, i1] x [j0, j1] from its prefix sums (indices already clipped).
int BoxSum(const std::vector<int>& s, int nx, int i0, int i1, int j0, int j1) {
  if (i0 > i1 || j0 > j1) return 0;
  const size_t w = nx + 1;
  return s[(j1 + 1) * w + i1 + 1] - s[j0 * w + i1 + 1] - s[(j1 + 1) * w + i0] + s[j0 * w + i0];
}

}  // namespace

FootholdRegions::FootholdRegions(const Terrain& terrain, Eigen::Vector2d lo, Eigen::Vector2d hi,
                                 double resolution, double edge_slope, double margin)
    : origin_(lo), res_(resolution) {
  nx_ = std::max(2, static_cast<int>(std::ceil((hi.x() - lo.x()) / res_)) + 1);
  ny_ = std::max(2, static_cast<int>(std::ceil((hi.y() - lo.y()) / res_)) + 1);
  h_ = SampleHeights(terrain, lo, res_, nx_, ny_);
  const std::vector<double>& h = h_;
  const double jump = edge_slope * res_;
  std::vector<char> edge(h.size(), 0);
  ForEachNeighbourPair(nx_, ny_, [&](size_t a, size_t b) {
    if (std::abs(h[b] - h[a]) > jump) edge[a] = edge[b] = 1;
  });
  has_edges_ = std::find(edge.begin(), edge.end(), 1) != edge.end();
  const std::vector<int> edge_sum = PrefixSums(edge, nx_, ny_);
  const int k = static_cast<int>(std::ceil(margin / res_ - 1e-9));
  std::vector<char> blocked(h.size(), 0);
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i)
      blocked[static_cast<size_t>(j) * nx_ + i] =
          BoxSum(edge_sum, nx_, std::max(0, i - k), std::min(nx_ - 1, i + k), std::max(0, j - k),
                 std::min(ny_ - 1, j + k)) > 0;
  sum_ = PrefixSums(blocked, nx_, ny_);
}

int FootholdRegions::CountBlocked(int i0, int i1, int j0, int j1) const {
  return BoxSum(sum_, nx_, std::max(0, i0), std::min(nx_ - 1, i1), std::max(0, j0),
                std::min(ny_ - 1, j1));
}

bool FootholdRegions::NearestSample(const Eigen::Vector2d& q, int& i, int& j) const {
  i = static_cast<int>(std::lround((q.x() - origin_.x()) / res_));
  j = static_cast<int>(std::lround((q.y() - origin_.y()) / res_));
  return i >= 0 && j >= 0 && i < nx_ && j < ny_;
}

bool FootholdRegions::Blocked(const Eigen::Vector2d& q) const {
  int i, j;
  return NearestSample(q, i, j) && CountBlocked(i, i, j, j) > 0;
}

std::optional<Eigen::Vector3d> FootholdRegions::BestEven(
    const Eigen::Vector2d& q, double search,
    const std::function<double(const Eigen::Vector3d&)>& cost) const {
  int qi, qj;
  if (!NearestSample(q, qi, qj)) return std::nullopt;
  const int n = static_cast<int>(std::ceil(search / res_));
  std::optional<Eigen::Vector3d> best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int j = std::max(0, qj - n); j <= std::min(ny_ - 1, qj + n); ++j)
    for (int i = std::max(0, qi - n); i <= std::min(nx_ - 1, qi + n); ++i) {
      if (CountBlocked(i, i, j, j) > 0) continue;
      const Eigen::Vector3d s(origin_.x() + i * res_, origin_.y() + j * res_,
                              h_[static_cast<size_t>(j) * nx_ + i]);
      const double c = cost(s);
      if (c < best_cost) best_cost = c, best = s;
    }
  return best;
}

std::optional<FootholdRegions::Box> FootholdRegions::Around(const Eigen::Vector2d& q,
                                                            double level, double reach,
                                                            double search,
                                                            double height_tol) const {
  int qi, qj;
  if (!NearestSample(q, qi, qj)) return std::nullopt;
  // Start sample: q, or the nearest unblocked sample within `search` (ring by ring) on the
  // foot's level.
  int si = -1, sj = -1;
  const int rings = static_cast<int>(std::ceil(search / res_));
  for (int r = 0; r <= rings && si < 0; ++r) {
    double best = std::numeric_limits<double>::infinity();
    for (int j = qj - r; j <= qj + r; ++j)
      for (int i = qi - r; i <= qi + r; ++i) {
        if (std::max(std::abs(i - qi), std::abs(j - qj)) != r) continue;
        if (i < 0 || j < 0 || i >= nx_ || j >= ny_ || CountBlocked(i, i, j, j) > 0) continue;
        if (r > 0 && std::abs(h_[static_cast<size_t>(j) * nx_ + i] - level) > height_tol)
          continue;
        const double d = std::hypot(i - qi, j - qj);
        if (d < best) best = d, si = i, sj = j;
      }
  }
  if (si < 0) return std::nullopt;
  // Grow one step per side in turn while the new strip is unblocked, inside the grid and
  // within `reach` of q. Sides: 0 = -x, 1 = +x, 2 = -y, 3 = +y; b[side] is the grid index
  // of that side (i0, i1, j0, j1).
  const int n_reach = static_cast<int>(std::floor(reach / res_));
  int b[4] = {si, si, sj, sj};
  const int step[4] = {-1, 1, -1, 1};
  const int centre[4] = {qi, qi, qj, qj};
  const int size[4] = {nx_, nx_, ny_, ny_};
  bool open[4] = {false, false, false, false};  // reached `reach` or the grid's border
  for (bool grew = true; grew;) {
    grew = false;
    for (int side = 0; side < 4; ++side) {
      if (open[side]) continue;
      const int next = b[side] + step[side];
      // The grid's border is not an edge: the side is left open there.
      if (next < 0 || next >= size[side]) {
        open[side] = true;
        continue;
      }
      // The strip one step beyond the side: a column (x sides) or a row (y sides).
      const int blocked = side < 2 ? CountBlocked(next, next, b[2], b[3])
                                   : CountBlocked(b[0], b[1], next, next);
      if (blocked > 0) continue;
      b[side] = next;
      grew = true;
      if (step[side] * (next - centre[side]) >= n_reach) open[side] = true;
    }
  }
  const double inf = std::numeric_limits<double>::infinity();
  Box box;
  box.lo = Eigen::Vector2d(open[0] ? -inf : origin_.x() + b[0] * res_,
                           open[2] ? -inf : origin_.y() + b[2] * res_);
  box.hi = Eigen::Vector2d(open[1] ? inf : origin_.x() + b[1] * res_,
                           open[3] ? inf : origin_.y() + b[3] * res_);
  return box;
}

}  // namespace towr
