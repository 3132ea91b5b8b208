// libFuzzer target: the height-map readers (CSV and 16-bit PNG) and the bicubic terrain built
// from what they accept (docs/hardening.md). Input: first byte even -> the rest is a .csv
// file, odd -> a .png file. Contract checked: the reader returns a grid or throws
// towr::InputError; an accepted grid gives finite heights, gradients and Hessians inside and
// outside the grid.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "problem/input_error.h"
#include "terrain/heightmap.h"

namespace {

std::string TempPath(bool png) {
  const char* dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  return std::string(dir) + "/towr_fuzz_heightmap_" + std::to_string(getpid()) +
         (png ? ".png" : ".csv");
}

void Check(bool ok, const char* what, double x, double y) {
  if (ok) return;
  std::fprintf(stderr, "height map: %s not finite at (%g, %g)\n", what, x, y);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const bool png = (data[0] & 1) != 0;
  const std::string path = TempPath(png);
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  towr::HeightGrid grid;
  try {
    grid = towr::ReadHeightGrid(path, png ? 1e-4 : 1.0, 0.0);
  } catch (const towr::InputError&) {
    std::remove(path.c_str());
    return 0;
  }
  std::remove(path.c_str());
  const double res = 0.1;
  const towr::HeightMapTerrain terrain(grid, Eigen::Vector2d(-0.5, -0.5), res, 0.5);
  const double w = (grid.nx - 1) * res, h = (grid.ny - 1) * res;
  for (double fx : {-0.3, 0.0, 0.37, 0.5, 0.999, 1.0, 1.4}) {
    for (double fy : {-0.2, 0.0, 0.61, 1.0, 1.7}) {
      const double x = -0.5 + fx * w, y = -0.5 + fy * h;
      Check(std::isfinite(terrain.Height(x, y)), "height", x, y);
      Check(terrain.Gradient(x, y).allFinite(), "gradient", x, y);
      Check(terrain.Hessian(x, y).allFinite(), "Hessian", x, y);
    }
  }
  return 0;
}
