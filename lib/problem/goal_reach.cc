#include "problem/goal_reach.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "math/euler_zyx.h"

namespace towr {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMaxStep = 0.005;  // [m] largest spacing of the height samples
constexpr int kMaxSamples = 400;    // per axis of a footprint
// [m] each box is widened by this: it covers the surface between the samples (a sliver of a
// box narrower than a sample step) and the solver's constraint tolerance.
constexpr double kMargin = 0.01;

struct Interval {
  double lo, hi;
};
using Intervals = std::vector<Interval>;

/// Sorted, disjoint union of the intervals.
Intervals Merge(Intervals v) {
  std::sort(v.begin(), v.end(), [](const Interval& a, const Interval& b) { return a.lo < b.lo; });
  Intervals out;
  for (const Interval& i : v) {
    if (!out.empty() && i.lo <= out.back().hi)
      out.back().hi = std::max(out.back().hi, i.hi);
    else
      out.push_back(i);
  }
  return out;
}

/// Intersection of two sorted, disjoint unions.
Intervals Intersect(const Intervals& a, const Intervals& b) {
  Intervals out;
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const double lo = std::max(a[i].lo, b[j].lo), hi = std::min(a[i].hi, b[j].hi);
    if (lo <= hi) out.push_back({lo, hi});
    (a[i].hi < b[j].hi) ? ++i : ++j;
  }
  return out;
}

std::string Text(const Intervals& v) {
  if (v.empty()) return "no height at all";
  char buf[64];
  if (v.size() > 3) {
    std::snprintf(buf, sizeof buf, "%zu pieces within [%.3f, %.3f] m", v.size(), v.front().lo,
                  v.back().hi);
    return buf;
  }
  std::string s;
  for (const Interval& i : v) {
    std::snprintf(buf, sizeof buf, "%s[%.3f, %.3f]", s.empty() ? "" : " or ", i.lo, i.hi);
    s += buf;
  }
  return s + " m";
}

/// The base heights z for which foot `foot` can stand on the terrain inside its widened box
/// while the base is at (x, y, z) with rotation R. The footprint of the box is cut into cells
/// between height samples; a cell stands for every point above it whose height lies between
/// its lowest and highest corner (on continuous ground the surface takes all of those heights
/// in the cell; across a jump this admits more, never less). For each cell, each row of the
/// box gives an interval of z over the cell's 8 corner points (exact for one row, a superset
/// for the three together), so a cell is only ruled out when no point of it can be in the box.
Intervals FootHeights(const FootModel& foot, const Eigen::Vector2d& xy, const Eigen::Matrix3d& R,
                      double widen, const Terrain& terrain) {
  const Eigen::Vector3d e = foot.range_of_motion + Eigen::Vector3d::Constant(widen);
  const Eigen::Vector3d base0(xy.x(), xy.y(), 0.0);
  // The box's footprint in xy does not depend on z (z only moves it vertically).
  const Eigen::Vector3d c = base0 + R * foot.nominal_B;
  Eigen::Vector2d lo = c.head<2>(), hi = c.head<2>();
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d corner =
        c + R * Eigen::Vector3d((k & 1) ? e.x() : -e.x(), (k & 2) ? e.y() : -e.y(),
                                (k & 4) ? e.z() : -e.z());
    lo = lo.cwiseMin(corner.head<2>());
    hi = hi.cwiseMax(corner.head<2>());
  }
  int n[2];
  for (int d = 0; d < 2; ++d) {
    // Clamped as a double: a huge box must not overflow the cast.
    const double cells = std::ceil((hi[d] - lo[d]) / kMaxStep);
    n[d] = static_cast<int>(std::clamp(std::isfinite(cells) ? cells : kMaxSamples, 1.0,
                                       static_cast<double>(kMaxSamples)));
  }
  auto X = [&](int i) { return lo.x() + (hi.x() - lo.x()) * i / n[0]; };
  auto Y = [&](int j) { return lo.y() + (hi.y() - lo.y()) * j / n[1]; };
  std::vector<double> h((n[0] + 1) * (n[1] + 1));
  for (int i = 0; i <= n[0]; ++i)
    for (int j = 0; j <= n[1]; ++j) h[i * (n[1] + 1) + j] = terrain.Height(X(i), Y(j));
  // q(p, z) = R^T (p - base0 - z e_z) - nominal = a(p) - z b must lie in [-e, e].
  const Eigen::Vector3d b = R.transpose() * Eigen::Vector3d::UnitZ();
  Intervals heights;
  for (int i = 0; i < n[0]; ++i) {
    for (int j = 0; j < n[1]; ++j) {
      double h_lo = kInf, h_hi = -kInf;
      for (int k = 0; k < 4; ++k) {
        const double v = h[(i + (k & 1)) * (n[1] + 1) + j + (k >> 1)];
        h_lo = std::min(h_lo, v);
        h_hi = std::max(h_hi, v);
      }
      if (!(h_lo <= h_hi)) continue;  // NaN heights: nothing known here
      // The range of each row of a(p) over the cell's 8 corner points (a is linear in p).
      Eigen::Vector3d a_lo = Eigen::Vector3d::Constant(kInf), a_hi = -a_lo;
      for (int k = 0; k < 8; ++k) {
        const Eigen::Vector3d p(X(i + (k & 1)), Y(j + ((k >> 1) & 1)), (k & 4) ? h_hi : h_lo);
        const Eigen::Vector3d a = R.transpose() * (p - base0) - foot.nominal_B;
        a_lo = a_lo.cwiseMin(a);
        a_hi = a_hi.cwiseMax(a);
      }
      double z_lo = -kInf, z_hi = kInf;
      for (int d = 0; d < 3 && z_lo <= z_hi; ++d) {
        if (std::abs(b[d]) < 1e-12) {
          if (a_lo[d] > e[d] || a_hi[d] < -e[d]) z_lo = kInf;
          continue;
        }
        // a - z b in [-e, e] for some a in [a_lo, a_hi].
        const double z1 = (a_lo[d] - e[d]) / b[d], z2 = (a_hi[d] + e[d]) / b[d];
        z_lo = std::max(z_lo, std::min(z1, z2));
        z_hi = std::min(z_hi, std::max(z1, z2));
      }
      if (z_lo <= z_hi) heights.push_back({z_lo, z_hi});
    }
  }
  return Merge(std::move(heights));
}

}  // namespace

GoalReach CheckGoalReach(const Problem& problem, const Terrain& terrain,
                         const ContactSchedule& schedule) {
  GoalReach r;
  const GoalState& goal = problem.goal;
  for (const char* c : {"x", "y", "roll", "pitch", "yaw"})
    if (goal.IsFree(c)) return r;
  r.checked = true;
  const Eigen::Matrix3d R = EulerZyx(goal.base.rpy).R;
  const bool z_free = goal.IsFree("z");
  // A fixed z is exact, like the goal row (the boxes carry the margin).
  Intervals common = z_free ? Intervals{{-kInf, kInf}}
                            : Intervals{{goal.base.pos.z(), goal.base.pos.z()}};
  std::string feet;
  for (size_t i = 0; i < problem.robot.feet.size() && i < schedule.size(); ++i) {
    if (!schedule[i].EndsInStance()) continue;
    const FootModel& foot = problem.robot.feet[i];
    const Intervals h = FootHeights(foot, goal.base.pos.head<2>(), R, kMargin, terrain);
    common = Intersect(common, h);
    feet += (feet.empty() ? "" : ", ") + foot.name + " " + Text(h);
  }
  if (!common.empty()) return r;
  r.reachable = false;
  char pose[160];
  std::snprintf(pose, sizeof pose, "at the goal (x = %.3f, y = %.3f m, roll/pitch/yaw = %.3f %.3f %.3f rad)",
                goal.base.pos.x(), goal.base.pos.y(), goal.base.rpy.x(), goal.base.rpy.y(),
                goal.base.rpy.z());
  std::string z_text;
  if (!z_free) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "; the goal fixes base z = %.3f m", goal.base.pos.z());
    z_text = buf;
  }
  char margin[64];
  std::snprintf(margin, sizeof margin, " (widened by %.3f m)", kMargin);
  r.why = std::string("the task cannot be solved: ") + pose +
          " no base height lets every foot that ends in stance stand on the terrain inside its "
          "range-of-motion box" + margin + ", which the plan must meet at t = T. Base heights "
          "each foot allows: " + feet + z_text +
          (z_free ? ". Move the goal, or leave its orientation free (goal.free)"
                  : ". Move the goal, or leave its z or orientation free (goal.free)");
  return r;
}

}  // namespace towr
