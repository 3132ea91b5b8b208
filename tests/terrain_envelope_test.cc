// EnvelopeTerrain: the smoothed copy of a terrain that the planner's stage 0 solves on
// (dilation 0), the upper envelope of the swing_envelope option (dilation > 0) that the check
// rounds use, and the slope-limited envelope of stage 2 (SlopeLimited).
#include "terrain/terrain_envelope.h"

#include <cmath>
#include <initializer_list>
#include <stdexcept>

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

/// Gradient and Hessian of `t` against central differences at (x, 0.013) for each x.
void ExpectDerivativesMatch(const Terrain& t, std::initializer_list<double> xs) {
  const double h = 1e-6;
  for (double x : xs) {
    const double y = 0.013;
    const Eigen::Vector2d g = t.Gradient(x, y);
    EXPECT_NEAR(g.x(), (t.Height(x + h, y) - t.Height(x - h, y)) / (2 * h), 1e-5) << x;
    EXPECT_NEAR(g.y(), (t.Height(x, y + h) - t.Height(x, y - h)) / (2 * h), 1e-5) << x;
    const Eigen::Matrix2d H = t.Hessian(x, y);
    const Eigen::Vector2d gx = (t.Gradient(x + h, y) - t.Gradient(x - h, y)) / (2 * h);
    EXPECT_NEAR(H(0, 0), gx.x(), 1e-3 * std::max(1.0, std::abs(gx.x()))) << x;
    EXPECT_NEAR(H(0, 1), gx.y(), 1e-3 * std::max(1.0, std::abs(gx.y()))) << x;
  }
}

TEST(SmoothedTerrain, DerivativesMatchFiniteDifferences) {
  const auto stairs = Stairs();
  const EnvelopeTerrain s(*stairs, {0, -1}, {3, 1}, 0.01, 0.0, 0.05);
  ExpectDerivativesMatch(s, {0.963, 0.998, 1.021, 1.387, 1.412});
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

TEST(SlopeLimitedEnvelope, IsTheTerrainWhereItIsNoSteeperThanTheLimit) {
  // The 35 deg slope (0.7) and its crest, and the 72 deg chimney wall (slope 3), under a
  // limit of 5: the envelope is the terrain itself, to the B-spline's rounding of the kinks.
  const auto slope = MakeTerrain(DefaultTerrainConfig(TerrainType::kSlope));
  const EnvelopeTerrain e = EnvelopeTerrain::SlopeLimited(*slope, {0, -1}, {4, 1}, 0.01, 5.0);
  for (double x : {0.5, 1.2, 1.5, 1.8, 2.3, 2.7, 3.5}) {
    EXPECT_NEAR(e.Height(x, 0.1), slope->Height(x, 0.1), 1e-9) << x;
    EXPECT_NEAR(e.Gradient(x, 0.1).x(), slope->Gradient(x, 0.1).x(), 1e-9) << x;
  }
  // At a kink the cubic B-spline rounds by (change of slope) * resolution / 6: 2.3 mm at
  // the crest, where the slope changes by 1.4.
  for (double x : {1.0, 2.0, 3.0}) EXPECT_NEAR(e.Height(x, 0.1), slope->Height(x, 0.1), 0.0025) << x;
  const auto chimney = MakeTerrain(DefaultTerrainConfig(TerrainType::kChimney));
  const EnvelopeTerrain c = EnvelopeTerrain::SlopeLimited(*chimney, {0, -1}, {4, 1}, 0.01, 5.0);
  // (Away from the chimney's ends, where the walls and the floor start with a jump.)
  for (double y = 0.3; y <= 0.9; y += 0.05)
    for (double x : {1.5, 1.9})
      EXPECT_NEAR(c.Height(x, y), chimney->Height(x, y), 1e-9) << x << ", " << y;
}

TEST(SlopeLimitedEnvelope, PutsARampOfTheLimitInFrontOfASteeperStep) {
  // The stairs rise 0.2 m at x = 1.0 and 1.4 and drop 0.4 m at 2.4. With slope 5 the
  // envelope has the full height from the last sample before each rise (0.99) and the first
  // after the drop (2.40) on, climbs at 5 over the 4 cm before it and descends at 5 over the
  // 8 cm after; elsewhere it is the terrain, and it is never more than the B-spline's
  // rounding (5 * 1 cm / 6) below it.
  const auto stairs = Stairs();
  const double res = 0.01;
  const EnvelopeTerrain e = EnvelopeTerrain::SlopeLimited(*stairs, {0, -1}, {3, 1}, res, 5.0);
  EXPECT_NEAR(e.Height(0.97, 0), 0.1, 1e-9);
  EXPECT_NEAR(e.Gradient(0.965, 0).x(), 5.0, 1e-9);
  EXPECT_NEAR(e.Height(2.43, 0), 0.25, 1e-9);
  EXPECT_NEAR(e.Gradient(2.425, 0).x(), -5.0, 1e-9);
  for (double x : {0.5, 0.9, 1.2, 1.3, 1.8, 2.2, 2.6}) {
    EXPECT_NEAR(e.Height(x, 0), stairs->Height(x, 0), 1e-9) << x;
    EXPECT_NEAR(e.Gradient(x, 0).norm(), 0.0, 1e-9) << x;
  }
  for (int i = 0; i <= 300; ++i) {
    const double x = i * res + 0.003;
    EXPECT_GE(e.Height(x, 0.02), stairs->Height(x, 0.02) - 5.0 * res / 6 - 1e-9) << x;
  }
  EXPECT_DOUBLE_EQ(e.Height(5.0, 0), stairs->Height(5.0, 0));  // outside: the terrain
  EXPECT_THROW(EnvelopeTerrain::SlopeLimited(*stairs, {0, -1}, {3, 1}, res, 0.0),
               std::invalid_argument);
}

TEST(SlopeLimitedEnvelope, DerivativesMatchFiniteDifferences) {
  const auto stairs = Stairs();
  const EnvelopeTerrain e = EnvelopeTerrain::SlopeLimited(*stairs, {0, -1}, {3, 1}, 0.01, 5.0);
  ExpectDerivativesMatch(e, {0.973, 0.998, 1.387, 2.413, 2.452});
}

}  // namespace
}  // namespace towr
