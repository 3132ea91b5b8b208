// The heightmap terrain (issue 3): C2 bicubic interpolation and its analytic derivatives, the
// behaviour outside the grid, agreement with analytic terrains sampled onto a grid, the CSV and
// 16-bit PNG readers, their errors (file, line, column), and the committed terrains/ maps.
#include "terrain/heightmap.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "problem/input_error.h"
#include "problem/problem_loader.h"
#include "terrain/terrain_shapes.h"

#ifndef TOWR_SOURCE_DIR
#error "TOWR_SOURCE_DIR must be set by tests/CMakeLists.txt"
#endif

namespace towr {
namespace {

namespace fs = std::filesystem;

HeightGrid GridFrom(int nx, int ny, const std::function<double(int, int)>& f) {
  HeightGrid g;
  g.nx = nx;
  g.ny = ny;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) g.z.push_back(f(i, j));
  return g;
}

/// A grid with random heights in [-amplitude, amplitude] (white noise: a rough worst case for
/// the interpolation).
HeightGrid RandomGrid(int nx, int ny, unsigned seed, double amplitude = 0.2) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  return GridFrom(nx, ny, [&](int, int) { return u(rng); });
}

/// Samples `t` at (x0 + i res, y0 + j res).
HeightMapTerrain Sampled(const Terrain& t, Eigen::Vector2d origin, double res, int nx, int ny) {
  HeightGrid g = GridFrom(nx, ny, [&](int i, int j) {
    return t.Height(origin.x() + i * res, origin.y() + j * res);
  });
  return HeightMapTerrain(std::move(g), origin, res, t.friction());
}

/// Relative-or-absolute error check of an analytic value against a central difference.
bool Close(double analytic, double numeric, double tol) {
  return std::abs(analytic - numeric) <= tol * std::max(1.0, std::abs(numeric));
}

/// Gradient vs central differences of Height, Hessian vs central differences of Gradient, and
/// the normal/tangent Jacobians of the Terrain base class vs differences of the unit vectors.
/// Returns "" or a description of the first mismatches.
std::string CheckDerivatives(const Terrain& t, const std::vector<Eigen::Vector2d>& points,
                             double tol) {
  const double eps = 1e-6;
  std::ostringstream out;
  int failures = 0;
  auto fail = [&](const std::string& what, const Eigen::Vector2d& p, double a, double n) {
    if (failures++ < 5) {
      out << what << " at (" << p.x() << ", " << p.y() << "): analytic " << a << ", numeric " << n
          << "\n";
    }
  };
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2d g = t.Gradient(p.x(), p.y());
    const Eigen::Matrix2d H = t.Hessian(p.x(), p.y());
    const Eigen::Matrix<double, 3, 2> dn = t.NormalJacobian(p.x(), p.y());
    const Eigen::Matrix<double, 3, 2> dt1 = t.TangentXJacobian(p.x(), p.y());
    const Eigen::Matrix<double, 3, 2> dt2 = t.TangentYJacobian(p.x(), p.y());
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d d = Eigen::Vector2d::Zero();
      d[k] = eps;
      const Eigen::Vector2d a = p + d, b = p - d;
      const double dh = (t.Height(a.x(), a.y()) - t.Height(b.x(), b.y())) / (2 * eps);
      if (!Close(g[k], dh, tol)) fail("gradient[" + std::to_string(k) + "]", p, g[k], dh);
      const Eigen::Vector2d dg = (t.Gradient(a.x(), a.y()) - t.Gradient(b.x(), b.y())) / (2 * eps);
      for (int r = 0; r < 2; ++r) {
        if (!Close(H(r, k), dg[r], tol)) {
          fail("hessian(" + std::to_string(r) + "," + std::to_string(k) + ")", p, H(r, k), dg[r]);
        }
      }
      const Eigen::Vector3d dn_num = (t.Normal(a.x(), a.y()) - t.Normal(b.x(), b.y())) / (2 * eps);
      const Eigen::Vector3d dt1_num =
          (t.TangentX(a.x(), a.y()) - t.TangentX(b.x(), b.y())) / (2 * eps);
      const Eigen::Vector3d dt2_num =
          (t.TangentY(a.x(), a.y()) - t.TangentY(b.x(), b.y())) / (2 * eps);
      for (int r = 0; r < 3; ++r) {
        if (!Close(dn(r, k), dn_num[r], tol)) fail("normal jacobian", p, dn(r, k), dn_num[r]);
        if (!Close(dt1(r, k), dt1_num[r], tol)) fail("tangent x jacobian", p, dt1(r, k), dt1_num[r]);
        if (!Close(dt2(r, k), dt2_num[r], tol)) fail("tangent y jacobian", p, dt2(r, k), dt2_num[r]);
      }
    }
  }
  if (failures > 5) out << "... " << failures << " mismatches in all\n";
  return out.str();
}

std::vector<Eigen::Vector2d> RandomPoints(Eigen::Vector2d lo, Eigen::Vector2d hi, int n,
                                          unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y());
  std::vector<Eigen::Vector2d> pts;
  for (int k = 0; k < n; ++k) pts.emplace_back(ux(rng), uy(rng));
  return pts;
}

// ---------------------------------------------------------------------------------------------
// Interpolation.

TEST(HeightMapInterpolation, PassesThroughEverySample) {
  const Eigen::Vector2d origin(-0.3, 0.7);
  const double res = 0.05;
  const HeightGrid grid = RandomGrid(13, 9, 1);
  const HeightMapTerrain t(grid, origin, res, 0.5);
  for (int j = 0; j < grid.ny; ++j)
    for (int i = 0; i < grid.nx; ++i) {
      EXPECT_NEAR(t.Height(origin.x() + i * res, origin.y() + j * res), grid.At(i, j), 1e-12)
          << "sample " << i << ", " << j;
    }
  EXPECT_EQ(t.max_corner(), Eigen::Vector2d(-0.3 + 12 * 0.05, 0.7 + 8 * 0.05));
}

TEST(HeightMapInterpolation, DerivativesMatchFiniteDifferences) {
  // White noise of +-3 cm on a 4 cm grid: slopes up to ~60 degrees, curvatures ~100 1/m. (With
  // much rougher grids the central differences' own O(eps^2) error exceeds 1e-6.)
  const HeightMapTerrain t(RandomGrid(17, 11, 2, 0.03), Eigen::Vector2d(1.0, -0.5), 0.04, 0.5);
  // Inside the grid (16 x 10 cells of 4 cm), points anywhere including near cell borders.
  const auto inside = RandomPoints({1.0, -0.5}, {1.64, -0.1}, 600, 3);
  EXPECT_EQ(CheckDerivatives(t, inside, 1e-6), "");
  // Outside the grid (clamped): beyond each border and beyond the corners.
  std::vector<Eigen::Vector2d> outside;
  for (const auto& p : RandomPoints({-1.0, -2.0}, {3.0, 1.5}, 800, 4)) {
    const bool in_x = p.x() > 0.99 && p.x() < 1.65, in_y = p.y() > -0.51 && p.y() < -0.09;
    if (!(in_x && in_y) && std::abs(p.x() - 1.0) > 1e-3 && std::abs(p.x() - 1.64) > 1e-3 &&
        std::abs(p.y() + 0.5) > 1e-3 && std::abs(p.y() + 0.1) > 1e-3) {
      outside.push_back(p);
    }
  }
  ASSERT_GT(outside.size(), 500u);
  EXPECT_EQ(CheckDerivatives(t, outside, 1e-6), "");
}

TEST(HeightMapInterpolation, CheckerCatchesAWrongSpline) {
  // The same check must fail for a terrain whose Hessian is off by 1 %.
  class Wrong : public Terrain {
   public:
    explicit Wrong(const HeightMapTerrain& t) : Terrain(0.5), t_(t) {}
    double Height(double x, double y) const override { return t_.Height(x, y); }
    Eigen::Vector2d Gradient(double x, double y) const override { return t_.Gradient(x, y); }
    Eigen::Matrix2d Hessian(double x, double y) const override { return 1.01 * t_.Hessian(x, y); }

   private:
    const HeightMapTerrain& t_;
  };
  const HeightMapTerrain t(RandomGrid(8, 8, 5), Eigen::Vector2d::Zero(), 0.1, 0.5);
  const std::string failures =
      CheckDerivatives(Wrong(t), RandomPoints({0.0, 0.0}, {0.7, 0.7}, 50, 6), 1e-6);
  EXPECT_NE(failures.find("hessian"), std::string::npos) << failures;
  EXPECT_NE(failures.find("normal jacobian"), std::string::npos) << failures;
}

TEST(HeightMapInterpolation, C2AcrossCellBordersC1AcrossTheGridBorder) {
  const double res = 0.1;
  const HeightMapTerrain t(RandomGrid(10, 7, 7), Eigen::Vector2d::Zero(), res, 0.5);
  const double d = 1e-9;
  // Cell borders inside: value, gradient and Hessian continuous.
  for (int i = 1; i < 9; ++i) {
    const double x = i * res, y = 0.237;
    EXPECT_NEAR(t.Height(x - d, y), t.Height(x + d, y), 1e-8);
    EXPECT_NEAR((t.Gradient(x - d, y) - t.Gradient(x + d, y)).norm(), 0.0, 1e-6);
    EXPECT_NEAR((t.Hessian(x - d, y) - t.Hessian(x + d, y)).norm(), 0.0, 1e-5);
  }
  for (int j = 1; j < 6; ++j) {
    const double x = 0.413, y = j * res;
    EXPECT_NEAR(t.Height(x, y - d), t.Height(x, y + d), 1e-8);
    EXPECT_NEAR((t.Gradient(x, y - d) - t.Gradient(x, y + d)).norm(), 0.0, 1e-6);
    EXPECT_NEAR((t.Hessian(x, y - d) - t.Hessian(x, y + d)).norm(), 0.0, 1e-5);
  }
  // The grid border: height, gradient and normal continuous (zero slope across the border).
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(0.0, 0.33), Eigen::Vector2d(0.9, 0.41),
                                   Eigen::Vector2d(0.52, 0.0), Eigen::Vector2d(0.27, 0.6)}) {
    const Eigen::Vector2d n = p.x() == 0.0   ? Eigen::Vector2d(-1, 0)
                              : p.x() == 0.9 ? Eigen::Vector2d(1, 0)
                              : p.y() == 0.0 ? Eigen::Vector2d(0, -1)
                                             : Eigen::Vector2d(0, 1);
    const Eigen::Vector2d in = p - d * n, out = p + d * n;
    EXPECT_NEAR(t.Height(in.x(), in.y()), t.Height(out.x(), out.y()), 1e-8);
    EXPECT_NEAR((t.Gradient(in.x(), in.y()) - t.Gradient(out.x(), out.y())).norm(), 0.0, 1e-6);
    EXPECT_NEAR((t.Normal(in.x(), in.y()) - t.Normal(out.x(), out.y())).norm(), 0.0, 1e-6);
    EXPECT_NEAR(t.Gradient(p.x(), p.y()).dot(n), 0.0, 1e-9);  // no slope across the border
  }
}

TEST(HeightMapInterpolation, OutsideTheGridClampsToTheEdge) {
  const HeightMapTerrain t(RandomGrid(6, 5, 8), Eigen::Vector2d(2.0, 1.0), 0.2, 0.5);
  // Grid x in [2, 3], y in [1, 1.8].
  for (double y : {1.0, 1.13, 1.5, 1.8}) {
    EXPECT_DOUBLE_EQ(t.Height(-5.0, y), t.Height(2.0, y));
    EXPECT_DOUBLE_EQ(t.Height(100.0, y), t.Height(3.0, y));
    EXPECT_DOUBLE_EQ(t.Gradient(100.0, y).x(), 0.0);
    EXPECT_DOUBLE_EQ(t.Gradient(100.0, y).y(), t.Gradient(3.0, y).y());
    EXPECT_DOUBLE_EQ(t.Hessian(100.0, y)(0, 0), 0.0);
    EXPECT_DOUBLE_EQ(t.Hessian(100.0, y)(0, 1), 0.0);
    EXPECT_DOUBLE_EQ(t.Hessian(100.0, y)(1, 1), t.Hessian(3.0, y)(1, 1));
  }
  EXPECT_DOUBLE_EQ(t.Height(-1.0, -1.0), t.grid().At(0, 0));
  EXPECT_DOUBLE_EQ(t.Height(9.0, 9.0), t.grid().At(5, 4));
  EXPECT_DOUBLE_EQ(t.Height(9.0, -9.0), t.grid().At(5, 0));
  EXPECT_EQ(t.Gradient(9.0, 9.0), Eigen::Vector2d::Zero());
  EXPECT_EQ(t.Hessian(9.0, 9.0), Eigen::Matrix2d::Zero());
  EXPECT_DOUBLE_EQ(t.Height(1e300, -1e300), t.grid().At(5, 0));  // no overflow
  EXPECT_TRUE(std::isnan(t.Height(NAN, 1.2)));
}

TEST(HeightMapInterpolation, FlatMapEqualsFlat) {
  const FlatTerrain flat(0.3, 0.5);
  const HeightMapTerrain map(GridFrom(20, 15, [](int, int) { return 0.3; }),
                             Eigen::Vector2d(-1, -1), 0.1, 0.5);
  for (const auto& p : RandomPoints({-3.0, -3.0}, {3.0, 3.0}, 400, 9)) {
    EXPECT_NEAR(map.Height(p.x(), p.y()), flat.Height(p.x(), p.y()), 1e-14);
    EXPECT_NEAR((map.Gradient(p.x(), p.y()) - flat.Gradient(p.x(), p.y())).norm(), 0.0, 1e-12);
    EXPECT_NEAR((map.Hessian(p.x(), p.y()) - flat.Hessian(p.x(), p.y())).norm(), 0.0, 1e-10);
    EXPECT_NEAR((map.Normal(p.x(), p.y()) - flat.Normal(p.x(), p.y())).norm(), 0.0, 1e-12);
    EXPECT_NEAR((map.TangentY(p.x(), p.y()) - flat.TangentY(p.x(), p.y())).norm(), 0.0, 1e-12);
  }
}

/// A smooth analytic terrain (rolling bumps) for convergence checks.
class Bumps : public Terrain {
 public:
  Bumps() : Terrain(0.5) {}
  double Height(double x, double y) const override {
    return 0.1 * std::sin(2 * x) * std::cos(3 * y) + 0.05 * x;
  }
  Eigen::Vector2d Gradient(double x, double y) const override {
    return {0.2 * std::cos(2 * x) * std::cos(3 * y) + 0.05,
            -0.3 * std::sin(2 * x) * std::sin(3 * y)};
  }
  Eigen::Matrix2d Hessian(double x, double y) const override {
    const double hxy = -0.6 * std::cos(2 * x) * std::sin(3 * y);
    Eigen::Matrix2d H;
    H << -0.4 * std::sin(2 * x) * std::cos(3 * y), hxy, hxy,
        -0.9 * std::sin(2 * x) * std::cos(3 * y);
    return H;
  }
};

/// Max |h_map - h|, |grad_map - grad| over points.
std::pair<double, double> MaxErrors(const Terrain& map, const Terrain& exact,
                                    const std::vector<Eigen::Vector2d>& pts) {
  double eh = 0, eg = 0;
  for (const auto& p : pts) {
    eh = std::max(eh, std::abs(map.Height(p.x(), p.y()) - exact.Height(p.x(), p.y())));
    eg = std::max(eg, (map.Gradient(p.x(), p.y()) - exact.Gradient(p.x(), p.y())).norm());
  }
  return {eh, eg};
}

TEST(HeightMapAccuracy, SmoothTerrainConvergesWithFourthOrder) {
  // Away from the border (the zero end slope is felt within a few cells of it), halving the
  // resolution cuts the height error by ~16 (cubic spline: O(res^4)).
  const Bumps exact;
  const auto pts = RandomPoints({-0.5, -0.5}, {1.5, 1.0}, 2000, 10);
  const HeightMapTerrain coarse = Sampled(exact, {-1.5, -1.5}, 0.04, 101, 89);  // to 2.5, 2.02
  const HeightMapTerrain fine = Sampled(exact, {-1.5, -1.5}, 0.02, 201, 177);
  const auto [eh_coarse, eg_coarse] = MaxErrors(coarse, exact, pts);
  const auto [eh_fine, eg_fine] = MaxErrors(fine, exact, pts);
  EXPECT_LT(eh_coarse, 1e-6);
  EXPECT_LT(eh_fine, 1e-7);
  EXPECT_GT(eh_coarse / eh_fine, 10.0) << eh_coarse << " vs " << eh_fine;
  EXPECT_LT(eg_fine, 1e-5);
  EXPECT_LT(eg_coarse / eg_fine, 20.0);
  EXPECT_GT(eg_coarse / eg_fine, 5.0) << eg_coarse << " vs " << eg_fine;  // O(res^3)
}

TEST(HeightMapAccuracy, SampledGapParabolaReproducesIt) {
  // TOWR's gap (1 m wide, 0.3 m deep here so that it is walkable terrain, not a pit) sampled at
  // 2 cm. Its slope jumps by 1.2 at the rims, which a smooth spline rounds off over a few cells:
  // the error is largest at the rims (a fraction of res x slope jump) and decays by ~0.27 per
  // cell (the spline's decay factor 2 - sqrt(3)); away from the rims the parabola is exact to
  // rounding (a cubic spline reproduces quadratics).
  const GapTerrain gap(1.0, 1.0, 0.3, 0.5);
  const double res = 0.02;
  const HeightMapTerrain map = Sampled(gap, {-0.5, -0.5}, res, 176, 51);  // x to 3.0
  double max_err = 0, far_err = 0, far_grad_err = 0;
  for (double x = 0.0; x <= 2.5; x += 0.0013) {
    const double y = 0.123;
    const double err = std::abs(map.Height(x, y) - gap.Height(x, y));
    max_err = std::max(max_err, err);
    const double to_rim = std::min(std::abs(x - 1.0), std::abs(x - 2.0));
    if (to_rim > 10 * res) {
      far_err = std::max(far_err, err);
      far_grad_err = std::max(far_grad_err, (map.Gradient(x, y) - gap.Gradient(x, y)).norm());
    }
  }
  EXPECT_LT(max_err, 0.1 * res * 1.2);  // 2.4 mm
  EXPECT_LT(far_err, 1e-6);
  EXPECT_LT(far_grad_err, 1e-4);
  // The deepest point is where it should be.
  EXPECT_NEAR(map.Height(1.5, 0.0), -0.3, 1e-9);
  EXPECT_NEAR(map.Gradient(1.5, 0.0).x(), 0.0, 1e-9);
}

TEST(HeightMapAccuracy, SampledSlopeReproducesIt) {
  // TOWR's slope (0.7 m over 1 m up and down) at 2 cm: exact on the planes away from the
  // kinks (a cubic spline reproduces lines), rounded at the three kinks.
  const SlopeTerrain slope(1.0, 1.0, 1.0, 0.7, 0.5);
  const double res = 0.02;
  const HeightMapTerrain map = Sampled(slope, {-0.5, -1.0}, res, 201, 101);  // x to 3.5
  double max_err = 0, far_err = 0, far_grad_err = 0;
  for (double x = 0.0; x <= 3.3; x += 0.0017) {
    const double y = -0.31;
    const double err = std::abs(map.Height(x, y) - slope.Height(x, y));
    max_err = std::max(max_err, err);
    const double to_kink =
        std::min({std::abs(x - 1.0), std::abs(x - 2.0), std::abs(x - 3.0)});
    if (to_kink > 10 * res) {
      far_err = std::max(far_err, err);
      far_grad_err = std::max(far_grad_err, (map.Gradient(x, y) - slope.Gradient(x, y)).norm());
    }
  }
  EXPECT_LT(max_err, 0.1 * res * 1.4);  // slope jump 1.4 at the crest
  EXPECT_LT(far_err, 1e-6);
  EXPECT_LT(far_grad_err, 1e-4);
  EXPECT_NEAR(map.Gradient(1.5, 0.2).x(), 0.7, 1e-6);
  EXPECT_NEAR(map.Gradient(2.5, 0.2).x(), -0.7, 1e-6);
}

// ---------------------------------------------------------------------------------------------
// File readers.

/// A minimal PNG encoder (stored deflate blocks) so that the tests can make any bit depth or
/// colour type without a PNG library.
uint32_t Crc32(const std::string& bytes) {
  uint32_t crc = 0xFFFFFFFFu;
  for (unsigned char c : bytes) {
    crc ^= c;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return crc ^ 0xFFFFFFFFu;
}

std::string Be32(uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
          static_cast<char>(v)};
}

std::string Chunk(const std::string& type, const std::string& data) {
  return Be32(static_cast<uint32_t>(data.size())) + type + data + Be32(Crc32(type + data));
}

std::string ZlibStored(const std::string& data) {
  std::string out = "\x78\x01";
  uint32_t a = 1, b = 0;
  for (unsigned char c : data) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  size_t pos = 0;
  do {
    const size_t n = std::min<size_t>(65535, data.size() - pos);
    out += static_cast<char>(pos + n == data.size() ? 1 : 0);
    out += static_cast<char>(n & 0xFF);
    out += static_cast<char>(n >> 8);
    out += static_cast<char>(~n & 0xFF);
    out += static_cast<char>((~n >> 8) & 0xFF);
    out += data.substr(pos, n);
    pos += n;
  } while (pos < data.size());
  return out + Be32((b << 16) | a);
}

/// PNG of `rows` (already packed pixel bytes per row, without filter byte).
std::string Png(int width, int height, int bit_depth, int color_type,
                const std::vector<std::string>& rows) {
  std::string ihdr = Be32(width) + Be32(height);
  ihdr += static_cast<char>(bit_depth);
  ihdr += static_cast<char>(color_type);
  ihdr += std::string(3, '\0');
  std::string raw;
  for (const auto& r : rows) raw += '\0' + r;
  return std::string("\x89PNG\r\n\x1a\n", 8) + Chunk("IHDR", ihdr) +
         Chunk("IDAT", ZlibStored(raw)) + Chunk("IEND", "");
}

/// 16-bit grayscale PNG with value(i, j) at column i, row j (from the top).
std::string Gray16(int w, int h, const std::function<unsigned(int, int)>& value) {
  std::vector<std::string> rows;
  for (int j = 0; j < h; ++j) {
    std::string r;
    for (int i = 0; i < w; ++i) {
      const unsigned v = value(i, j);
      r += static_cast<char>(v >> 8);
      r += static_cast<char>(v & 0xFF);
    }
    rows.push_back(r);
  }
  return Png(w, h, 16, 0, rows);
}

class HeightMapFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("towr_heightmap_test_" + std::to_string(getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& bytes) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p.string();
  }

  /// The InputError of reading `path`; fails the test if there is none.
  InputError ErrorOf(const std::string& path) const {
    try {
      ReadHeightGrid(path, 1.0, 0.0);
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << "no error for " << path;
    return InputError("", 0, 0, "", "");
  }

  fs::path dir_;
};

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "in: " << (haystack)

TEST_F(HeightMapFiles, CsvRowsAreYColumnsAreX) {
  const std::string path = Write("m.csv",
                                 "# comment line\n"
                                 "0, 1, 2, 3, 4\n"
                                 "\n"
                                 "10,11,12,13,14\r\n"
                                 "  20,21,22,+23,2.4e1\n"
                                 "30,31,32,33,34");  // no newline at the end
  const HeightGrid g = ReadHeightGridCsv(path, 0.01, -0.5);
  ASSERT_EQ(g.nx, 5);
  ASSERT_EQ(g.ny, 4);
  EXPECT_DOUBLE_EQ(g.At(0, 0), -0.5);
  EXPECT_DOUBLE_EQ(g.At(3, 2), -0.5 + 0.23);
  EXPECT_DOUBLE_EQ(g.At(4, 2), -0.5 + 0.24);
  EXPECT_DOUBLE_EQ(g.At(4, 3), -0.5 + 0.34);
  // Row j is y0 + j res, column i is x0 + i res.
  const HeightMapTerrain t(g, Eigen::Vector2d(1.0, 2.0), 0.5, 0.5);
  EXPECT_NEAR(t.Height(1.0 + 3 * 0.5, 2.0 + 1 * 0.5), -0.5 + 0.13, 1e-12);
}

TEST_F(HeightMapFiles, PngPixelsFromTheTopLeft) {
  const std::string path = Write("m.png", Gray16(6, 5, [](int i, int j) {
    return static_cast<unsigned>(1000 * j + 7 * i + (i == 5 && j == 4 ? 60000 : 0));
  }));
  const HeightGrid g = ReadHeightGridPng(path, 1e-4, -0.2);
  ASSERT_EQ(g.nx, 6);
  ASSERT_EQ(g.ny, 5);
  EXPECT_DOUBLE_EQ(g.At(0, 0), -0.2);
  EXPECT_DOUBLE_EQ(g.At(2, 3), -0.2 + 1e-4 * 3014);
  EXPECT_DOUBLE_EQ(g.At(5, 4), -0.2 + 1e-4 * (4035 + 60000));  // high byte used
  const HeightMapTerrain t(g, Eigen::Vector2d(0, 0), 0.1, 0.5);
  EXPECT_NEAR(t.Height(0.2, 0.3), -0.2 + 1e-4 * 3014, 1e-12);
  // Upper-case extension, same reader.
  const std::string upper = Write("M.PNG", Gray16(4, 4, [](int, int) { return 65535u; }));
  EXPECT_DOUBLE_EQ(ReadHeightGrid(upper, 1.0, 0.0).At(3, 3), 65535.0);
}

TEST_F(HeightMapFiles, CsvErrorsNameLineAndColumn) {
  struct Case {
    std::string text;
    int line, column;
    std::string message;
  };
  const std::string ok_row = "0,0,0,0\n";
  const std::vector<Case> cases = {
      {ok_row + ok_row + "0,0,0\n" + ok_row, 3, 6, "ragged rows: row 2 has 3 values, the first row (line 1) has 4"},
      {"# header\n" + ok_row + "0,0,0,0,0\n" + ok_row + ok_row, 3, 9,
       "ragged rows: row 1 has more than 4 values"},
      {ok_row + "0,abc,0,0\n" + ok_row + ok_row, 2, 3, "row 1, value 1: expected a number, got 'abc'"},
      {ok_row + ok_row + "0,0, 1.5m,0\n" + ok_row, 3, 6, "expected a number, got '1.5m'"},
      {ok_row + ok_row + ok_row + "0,0,nan,0\n", 4, 5, "height must be finite, got 'nan'"},
      {ok_row + "0,inf,0,0\n" + ok_row + ok_row, 2, 3, "height must be finite"},
      {ok_row + "0,1e999,0,0\n" + ok_row + ok_row, 2, 3, "number out of range"},
      {ok_row + "0,,0,0\n" + ok_row + ok_row, 2, 3, "empty value"},
      {"x,y,z,w\n" + ok_row + ok_row + ok_row, 1, 1, "expected a number, got 'x'"},
      {"0 0 0 0\n0 0 0 0\n0 0 0 0\n0 0 0 0\n", 1, 1, "expected a number, got '0 0 0 0'"},
      {"0,0,0\n0,0,0\n0,0,0\n0,0,0\n", 1, 1, "too small: 3 x 4 (columns x rows) samples, needs at least 4 x 4"},
      {"# only\n" + ok_row + ok_row + ok_row, 2, 1, "too small: 4 x 3"},
      {"# nothing but comments\n\n", 1, 1, "no data rows"},
      {"", 1, 1, "no data rows"},
  };
  int k = 0;
  for (const Case& c : cases) {
    const std::string path = Write("bad" + std::to_string(k++) + ".csv", c.text);
    const InputError e = ErrorOf(path);
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), c.line) << c.text;
    EXPECT_EQ(e.column(), c.column) << c.text;
    EXPECT_CONTAINS(e.message(), c.message);
    EXPECT_CONTAINS(e.what(), path + ":" + std::to_string(c.line) + ":");
  }
}

TEST_F(HeightMapFiles, ScaledHeightMustStayFinite) {
  const std::string path = Write("big.csv", "0,0,0,0\n0,1e300,0,0\n0,0,0,0\n0,0,0,0\n");
  // 1e300 itself is refused too: beyond +-1e6 m the spline can overflow (docs/hardening.md).
  EXPECT_THROW(ReadHeightGridCsv(path, 1.0, 0.0), InputError);
  try {
    ReadHeightGridCsv(path, 1e10, 0.0);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.column(), 3);
    EXPECT_CONTAINS(e.message(), "overflows");
  }
}

TEST_F(HeightMapFiles, TooLargeIsRefusedBeforeReadingItAll) {
  std::string wide;
  for (int i = 0; i <= kHeightGridMaxSide; ++i) wide += i ? ",0" : "0";
  const InputError e = ErrorOf(Write("wide.csv", wide + "\n"));
  EXPECT_EQ(e.line(), 1);
  EXPECT_CONTAINS(e.message(), "too large");
  // Only the header claims 5000 x 4000 (20 M samples): refused before the pixels are read.
  const InputError p = ErrorOf(Write("wide.png", Png(5000, 4000, 16, 0, {})));
  EXPECT_CONTAINS(p.message(), "too large");
}

TEST_F(HeightMapFiles, PngErrorsNameTheProblem) {
  auto rows = [](int w, int h, int bytes_per_pixel) {
    return std::vector<std::string>(h, std::string(w * bytes_per_pixel, '\x10'));
  };
  struct Case {
    std::string bytes;
    std::string message;
  };
  const std::string good = Gray16(5, 5, [](int i, int j) { return i + j; });
  const std::vector<Case> cases = {
      {Png(5, 5, 8, 0, rows(5, 5, 1)), "expected a 16-bit grayscale PNG, got 8-bit grayscale"},
      {Png(5, 5, 16, 2, rows(5, 5, 6)), "got 16-bit RGB"},
      {Png(5, 5, 16, 4, rows(5, 5, 4)), "got 16-bit grayscale with alpha"},
      {Png(5, 5, 8, 6, rows(5, 5, 4)), "got 8-bit RGBA"},
      {Gray16(3, 8, [](int, int) { return 0u; }), "too small: 3 x 8 (columns x rows)"},
      {good.substr(0, good.size() - 30), "cannot read the PNG"},                // truncated
      {good.substr(0, 20), "cannot read the PNG"},                              // header cut
      {"0,0,0,0\n0,0,0,0\n", "not a PNG file"},                                 // CSV named .png
  };
  int k = 0;
  for (const Case& c : cases) {
    const std::string path = Write("bad" + std::to_string(k++) + ".png", c.bytes);
    const InputError e = ErrorOf(path);
    EXPECT_EQ(e.file(), path);
    EXPECT_CONTAINS(e.message(), c.message);
  }
  const InputError missing = ErrorOf((dir_ / "nothere.png").string());
  EXPECT_CONTAINS(missing.message(), "cannot open");
  const InputError missing_csv = ErrorOf((dir_ / "nothere.csv").string());
  EXPECT_CONTAINS(missing_csv.message(), "cannot open");
  const InputError other = ErrorOf(Write("map.tif", "II*"));
  EXPECT_CONTAINS(other.message(), "unknown height-map format '.tif'");
}

// ---------------------------------------------------------------------------------------------
// Through the problem file and the CLI.

TEST_F(HeightMapFiles, ProblemWithABadMapNamesTheMapAndTheProblem) {
  Write("bad.csv", "0,0,0,0\n0,0,0,0\n0,0,x,0\n0,0,0,0\n");
  const std::string yaml = "terrain:\n  type: heightmap\n  file: bad.csv\n";
  try {
    LoadProblemFromString(yaml, (dir_ / "p.yaml").string(), dir_.string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (dir_ / "bad.csv").string());
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.column(), 5);
    EXPECT_EQ(e.key(), "terrain.file");
    EXPECT_CONTAINS(e.message(), "expected a number, got 'x'");
    EXPECT_CONTAINS(e.message(), "height map named by terrain.file at " + (dir_ / "p.yaml").string() + ":3:9");
  }
}

TEST_F(HeightMapFiles, ProblemResolvesMapPathsAndBuildsTheTerrain) {
  Write("m.csv", "0,0,0,0,0\n0,0.1,0.1,0.1,0\n0,0.1,0.2,0.1,0\n0,0.1,0.1,0.1,0\n0,0,0,0,0\n");
  fs::create_directories(dir_ / "sub");
  std::ofstream(dir_ / "sub" / "t.yaml")
      << "type: heightmap\nfile: ../m.csv\norigin: [1, 2]\nresolution: 0.1\nz_scale: 2\n"
         "z_offset: 0.05\nfriction: 0.8\n";
  // Start and goal must lie on the map (docs/hardening.md).
  const Problem p = LoadProblemFromString(
      "terrain: sub/t.yaml\ninitial: {base: {pos: [1.2, 2.2, nominal]}}\n"
      "goal: {base: {pos: [1.3, 2.2, nominal]}}\n",
      (dir_ / "p.yaml").string(), dir_.string());
  EXPECT_EQ(p.terrain.file, (dir_ / "m.csv").string());
  const auto t = MakeTerrain(p.terrain);
  EXPECT_NEAR(t->Height(1.2, 2.2), 0.05 + 2 * 0.2, 1e-12);
  EXPECT_NEAR(t->Height(-5, -5), 0.05, 1e-12);
  EXPECT_DOUBLE_EQ(t->friction(), 0.8);
  // A bare .csv as the terrain value: origin (0, 0), resolution 0.02.
  const Problem bare =
      LoadProblemFromString("terrain: m.csv\n", (dir_ / "p.yaml").string(), dir_.string());
  EXPECT_NEAR(MakeTerrain(bare.terrain)->Height(0.04, 0.04), 0.2, 1e-12);
}

TEST_F(HeightMapFiles, BadTerrainParametersAreRefused) {
  Write("m.csv", "0,0,0,0\n0,0,0,0\n0,0,0,0\n0,0,0,0\n");
  for (const char* bad : {"resolution: 0", "resolution: -0.1", "origin: [1]",
                                 "z_scale: .nan", "origin: [0, .inf]"}) {
    const std::string yaml = std::string("terrain: {type: heightmap, file: m.csv, ") + bad + "}\n";
    EXPECT_THROW(LoadProblemFromString(yaml, (dir_ / "p.yaml").string(), dir_.string()),
                 InputError)
        << bad;
  }
}

TEST_F(HeightMapFiles, ValidateExitsTwoWithTheMapsLine) {
  Write("bad.csv", "0,0,0,0\n0,0,0,0\n0,0,0\n0,0,0,0\n");
  Write("p.yaml", "name: p\nterrain: bad.csv\n");
  const fs::path err = dir_ / "err.txt";
  const std::string cmd = "'" + std::string(TOWR_CLI_PATH) + "' validate '" +
                          (dir_ / "p.yaml").string() + "' >/dev/null 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream in(err);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_CONTAINS(text.str(), (dir_ / "bad.csv").string() + ":3:6:");
  EXPECT_CONTAINS(text.str(), "ragged rows");
}

// ---------------------------------------------------------------------------------------------
// The committed maps of terrains/ (made by terrains/make_terrains.py).

TEST(HeightMapTerrains, CommittedMapsLoadAndAreFlatAtTheStart) {
  const std::string dir = std::string(TOWR_SOURCE_DIR) + "/terrains/";
  for (const std::string name : {"rough", "stones", "ledge", "hills"}) {
    const Problem p = LoadProblemFromString("terrain: " + name + ".yaml\n", dir + "p.yaml", dir);
    const auto t = MakeTerrain(p.terrain);
    const auto* map = dynamic_cast<const HeightMapTerrain*>(t.get());
    ASSERT_NE(map, nullptr) << name;
    EXPECT_EQ(map->grid().nx, 231) << name;
    EXPECT_EQ(map->grid().ny, 121) << name;
    EXPECT_NEAR(map->max_corner().x(), 3.6, 1e-12);
    // The robots start at x in [-0.5, 0.5] on level ground at z = 0.
    for (double x = -0.5; x <= 0.1; x += 0.05)
      for (double y = -0.4; y <= 0.4; y += 0.05) {
        EXPECT_NEAR(t->Height(x, y), 0.0, 2e-5) << name << " at " << x << ", " << y;
      }
  }
}

TEST(HeightMapTerrains, RoughAndLedgeHaveTheirDesignedSlopes) {
  // rough: bumps up to ~30 degrees; ledge: the rounded edge is ~42 degrees at its steepest;
  // hills: ~20 degrees on the flanks of the hill.
  const std::string dir = std::string(TOWR_SOURCE_DIR) + "/terrains/";
  for (const auto& [name, max_deg] : {std::pair<std::string, double>{"rough", 35.0}, {"ledge", 45.0}, {"hills", 25.0}}) {
    const Problem p = LoadProblemFromString("terrain: " + name + ".yaml\n", dir + "p.yaml", dir);
    const auto t = MakeTerrain(p.terrain);
    double max_slope = 0;
    for (double x = -1.0; x <= 3.6; x += 0.01)
      for (double y = -0.6; y <= 0.6; y += 0.01)
        max_slope = std::max(max_slope, t->Gradient(x, y).norm());
    EXPECT_LT(std::atan(max_slope) * 180.0 / M_PI, max_deg) << name;
  }
}

}  // namespace
}  // namespace towr
