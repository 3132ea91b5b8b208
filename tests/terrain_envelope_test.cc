// EnvelopeTerrain: the smoothed copy of a terrain that the planner's stage 0 solves on
// (dilation 0) and the upper envelope of the swing_envelope option (dilation > 0).
#include "terrain/terrain_envelope.h"

#include <cmath>

#include <gtest/gtest.h>

namespace towr {
namespace {

std::unique_ptr<Terrain> Stairs() { return MakeTerrain(DefaultTerrainConfig(TerrainType::kStairs)); }

TEST(SmoothedTerrain, KeepsAPlaneAwayFromItsKinks) {
  // The slope rises 0.7 m per m on [1, 2): in the middle of the ramp the 5 cm average of a
  // plane is the plane (and the B-spline reproduces linear data exactly).
  const auto slope = MakeTerrain(DefaultTerrainConfig(TerrainType::kSlope));
  const EnvelopeTerrain s(*slope, {0, -1}, {4, 1}, 0.01, 0.0, 0.05);
  for (double x : {1.2, 1.5, 1.8}) {
    EXPECT_NEAR(s.Height(x, 0.1), slope->Height(x, 0.1), 1e-9) << x;
    EXPECT_NEAR(s.Gradient(x, 0.1).x(), 0.7, 1e-9) << x;
    EXPECT_NEAR(s.Gradient(x, 0.1).y(), 0.0, 1e-9) << x;
  }
}

TEST(SmoothedTerrain, TurnsAStepIntoARampWithAGradient) {
  // The first stair rises 0.2 m at x = 1.0. The real terrain has no gradient anywhere; the
  // 5 cm average rises over about [0.95, 1.05] (plus the spline's 2 cells) with a gradient
  // there, and equals the real terrain farther away.
  const auto stairs = Stairs();
  const EnvelopeTerrain s(*stairs, {0, -1}, {3, 1}, 0.01, 0.0, 0.05);
  EXPECT_NEAR(s.Height(1.0, 0), 0.1, 0.01);
  for (double x : {0.97, 1.0, 1.03}) EXPECT_GT(s.Gradient(x, 0).x(), 1.0) << x;
  for (double x : {0.8, 0.9, 1.1, 1.2}) {
    EXPECT_NEAR(s.Height(x, 0), stairs->Height(x, 0), 1e-9) << x;
    EXPECT_NEAR(s.Gradient(x, 0).norm(), 0.0, 1e-9) << x;
  }
  // Outside its rectangle it is the terrain itself.
  EXPECT_DOUBLE_EQ(s.Height(5.0, 0), stairs->Height(5.0, 0));
}

TEST(SmoothedTerrain, DerivativesMatchFiniteDifferences) {
  const auto stairs = Stairs();
  const EnvelopeTerrain s(*stairs, {0, -1}, {3, 1}, 0.01, 0.0, 0.05);
  const double h = 1e-6;
  for (double x : {0.963, 0.998, 1.021, 1.387, 1.412}) {
    const double y = 0.013;
    const Eigen::Vector2d g = s.Gradient(x, y);
    EXPECT_NEAR(g.x(), (s.Height(x + h, y) - s.Height(x - h, y)) / (2 * h), 1e-5) << x;
    EXPECT_NEAR(g.y(), (s.Height(x, y + h) - s.Height(x, y - h)) / (2 * h), 1e-5) << x;
    const Eigen::Matrix2d H = s.Hessian(x, y);
    const Eigen::Vector2d gx = (s.Gradient(x + h, y) - s.Gradient(x - h, y)) / (2 * h);
    EXPECT_NEAR(H(0, 0), gx.x(), 1e-3 * std::max(1.0, std::abs(gx.x()))) << x;
    EXPECT_NEAR(H(0, 1), gx.y(), 1e-3 * std::max(1.0, std::abs(gx.y()))) << x;
  }
}

TEST(EnvelopeTerrain, LiesAboveTheTerrainWhenDilated) {
  // dilation >= smoothing + 2 cells: at or above the terrain at every grid sample.
  const auto stairs = Stairs();
  const double res = 0.01;
  const EnvelopeTerrain e(*stairs, {0, -1}, {3, 1}, res, 0.03, 0.01);
  for (int i = 0; i <= 300; ++i) {
    const double x = i * res;
    EXPECT_GE(e.Height(x, 0) + 1e-9, stairs->Height(x, 0)) << x;
  }
}

}  // namespace
}  // namespace towr
