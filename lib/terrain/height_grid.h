#pragma once
#include <cstddef>
#include <vector>

#include <Eigen/Dense>

#include "terrain/terrain.h"

namespace towr {

/// Heights of `terrain` on a grid of nx x ny samples, sample (i, j) at origin + (i, j) res,
/// row-major in y (index j nx + i).
std::vector<double> SampleHeights(const Terrain& terrain, const Eigen::Vector2d& origin,
                                  double res, int nx, int ny);

/// Calls f(a, b) with the indices (as SampleHeights) of every pair of neighbouring samples of
/// an nx x ny grid, along x and along y.
template <class F>
void ForEachNeighbourPair(int nx, int ny, F&& f) {
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const size_t c = static_cast<size_t>(j) * nx + i;
      if (i + 1 < nx) f(c, c + 1);
      if (j + 1 < ny) f(c, c + static_cast<size_t>(nx));
    }
}

}  // namespace towr
