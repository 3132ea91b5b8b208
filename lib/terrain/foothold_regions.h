#pragma once
#include <functional>
#include <optional>
#include <vector>

#include "terrain/terrain.h"

namespace towr {

/// Where a stance foot may stand: the ground of a terrain minus its near-vertical faces (the
/// block's ramp, stair risers, the walls of a gap) and a margin around them. Built
/// numerically, so it works for every Terrain, analytic or height map:
///   1. h sampled on a grid of spacing `resolution` [m] over the rectangle [lo, hi],
///   2. a sample is an *edge* if h changes by more than `edge_slope` x resolution to a
///      neighbouring sample (a face steeper than atan(edge_slope), or a jump),
///   3. a sample is *blocked* if an edge lies within `margin` [m] of it (square window).
/// Around a point, Around() grows an axis-aligned rectangle of unblocked samples
/// (greedily, one grid step per side in turn); the planner uses it as bounds of a foothold, so
/// that a stance foot stays on one even piece of ground where its height row has a useful
/// gradient, and the swings to and from it have room to clear the edge.
class FootholdRegions {
 public:
  struct Box {
    Eigen::Vector2d lo, hi;   ///< [m] corners; +-infinity on an open side
  };

  FootholdRegions(const Terrain& terrain, Eigen::Vector2d lo, Eigen::Vector2d hi,
                  double resolution, double edge_slope, double margin);

  /// Whether any edge lies in the rectangle (if not, Around() never bounds anything).
  bool has_edges() const { return has_edges_; }

  /// A rectangle of even ground around q (grown greedily, one grid step per side in turn);
  /// a side that gets `reach` [m] from q, or to the grid's border, is left open
  /// (+-infinity): as a variable bound, a finite side far away only changes Ipopt's barrier
  /// path (measured: anymal_stairs 233 -> 518 iterations with the sides at q +- 1 m).
  /// If q itself is blocked (next to an edge), the rectangle grows from
  /// the nearest unblocked sample in square rings of up to `search` [m] whose height is
  /// within `height_tol` [m] of `level` (the foot's height: the same tread, not the ground
  /// across the edge); nullopt if there is none, or q lies outside the grid.
  std::optional<Box> Around(const Eigen::Vector2d& q, double level, double reach, double search,
                            double height_tol) const;

  /// The unblocked sample within `search` [m] of q (square window) that minimises
  /// cost(sample), the sample as (x, y, terrain height); nullopt if there is none or q lies
  /// outside the grid. For a foothold next to an edge with no even ground of its own height
  /// nearby (Around's height_tol), where the level to go to must be chosen by other means.
  std::optional<Eigen::Vector3d> BestEven(
      const Eigen::Vector2d& q, double search,
      const std::function<double(const Eigen::Vector3d&)>& cost) const;

  /// Whether the sample nearest to q is blocked (outside the grid: false).
  bool Blocked(const Eigen::Vector2d& q) const;

 private:
  /// Indices of the sample nearest to q; false if q lies outside the grid.
  bool NearestSample(const Eigen::Vector2d& q, int& i, int& j) const;
  /// Number of blocked samples in [i0, i1] x [j0, j1] (inclusive, clipped to the grid).
  int CountBlocked(int i0, int i1, int j0, int j1) const;

  Eigen::Vector2d origin_;
  double res_;
  int nx_ = 0, ny_ = 0;
  bool has_edges_ = false;
  std::vector<double> h_;  ///< nx x ny heights, row-major (j * nx + i)
  std::vector<int> sum_;   ///< (nx+1) x (ny+1) prefix sums of the blocked flags
};

}  // namespace towr
