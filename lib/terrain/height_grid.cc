#include "terrain/height_grid.h"

namespace towr {

std::vector<double> SampleHeights(const Terrain& terrain, const Eigen::Vector2d& origin,
                                  double res, int nx, int ny) {
  std::vector<double> h(static_cast<size_t>(nx) * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      h[static_cast<size_t>(j) * nx + i] = terrain.Height(origin.x() + i * res, origin.y() + j * res);
  return h;
}

}  // namespace towr
