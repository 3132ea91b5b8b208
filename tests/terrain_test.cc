#include "terrain/terrain.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace towr {
namespace {

const std::vector<TerrainType> kAnalyticTypes = {
    TerrainType::kFlat,  TerrainType::kBlock,   TerrainType::kStairs,   TerrainType::kGap,
    TerrainType::kSlope, TerrainType::kChimney, TerrainType::kChimneyLR};

std::unique_ptr<Terrain> MakeDefault(TerrainType t) { return MakeTerrain(DefaultTerrainConfig(t)); }

// ---------------------------------------------------------------------------------------------
// Name table and defaults.

TEST(TerrainNames, TableCoversEveryTypeOnce) {
  const auto& names = TerrainTypeNames();
  EXPECT_EQ(names.size(), 8u);
  std::vector<std::string> seen;
  for (const auto& [type, name] : names) {
    EXPECT_EQ(TerrainTypeName(type), name);
    EXPECT_EQ(std::count(seen.begin(), seen.end(), name), 0) << name;
    seen.push_back(name);
  }
  EXPECT_EQ(TerrainTypeName(TerrainType::kChimneyLR), "chimney_lr");
  EXPECT_EQ(TerrainTypeName(TerrainType::kHeightmap), "heightmap");
  EXPECT_EQ(TerrainTypeName(TerrainType::kGap), "gap");
}

TEST(TerrainDefaults, MatchTowr) {
  for (const auto& [type, name] : TerrainTypeNames()) {
    const TerrainConfig c = DefaultTerrainConfig(type);
    EXPECT_EQ(c.type, type) << name;
    EXPECT_DOUBLE_EQ(c.friction, 0.5) << name;
  }
  EXPECT_DOUBLE_EQ(DefaultTerrainConfig(TerrainType::kFlat).height, 0.0);
  const TerrainConfig block = DefaultTerrainConfig(TerrainType::kBlock);
  EXPECT_DOUBLE_EQ(block.start, 0.7);
  EXPECT_DOUBLE_EQ(block.length, 3.5);
  EXPECT_DOUBLE_EQ(block.height, 0.5);
  EXPECT_DOUBLE_EQ(block.ramp, 0.03);
  const TerrainConfig stairs = DefaultTerrainConfig(TerrainType::kStairs);
  EXPECT_DOUBLE_EQ(stairs.start, 1.0);
  EXPECT_DOUBLE_EQ(stairs.step_width, 0.4);
  EXPECT_EQ(stairs.step_heights, (std::vector<double>{0.2, 0.4}));
  EXPECT_DOUBLE_EQ(stairs.top_width, 1.0);
  const TerrainConfig gap = DefaultTerrainConfig(TerrainType::kGap);
  EXPECT_DOUBLE_EQ(gap.start, 1.0);
  EXPECT_DOUBLE_EQ(gap.width, 0.5);
  EXPECT_DOUBLE_EQ(gap.depth, 1.5);
  const TerrainConfig slope = DefaultTerrainConfig(TerrainType::kSlope);
  EXPECT_DOUBLE_EQ(slope.start, 1.0);
  EXPECT_DOUBLE_EQ(slope.up_length, 1.0);
  EXPECT_DOUBLE_EQ(slope.down_length, 1.0);
  EXPECT_DOUBLE_EQ(slope.height, 0.7);
  const TerrainConfig chimney = DefaultTerrainConfig(TerrainType::kChimney);
  EXPECT_DOUBLE_EQ(chimney.start, 1.0);
  EXPECT_DOUBLE_EQ(chimney.length, 1.5);
  EXPECT_DOUBLE_EQ(chimney.y_start, 0.5);
  EXPECT_DOUBLE_EQ(chimney.slope, 3.0);
  const TerrainConfig lr = DefaultTerrainConfig(TerrainType::kChimneyLR);
  EXPECT_DOUBLE_EQ(lr.start, 0.5);
  EXPECT_DOUBLE_EQ(lr.length, 1.0);
  EXPECT_DOUBLE_EQ(lr.y_start, 0.5);
  EXPECT_DOUBLE_EQ(lr.slope, 2.0);
}

// ---------------------------------------------------------------------------------------------
// Heights at characteristic points (towr-facts.md).

TEST(TerrainHeights, Flat) {
  auto t = MakeDefault(TerrainType::kFlat);
  EXPECT_DOUBLE_EQ(t->Height(-3.0, 2.0), 0.0);
  EXPECT_DOUBLE_EQ(t->Height(10.0, -1.0), 0.0);
  TerrainConfig c = DefaultTerrainConfig(TerrainType::kFlat);
  c.height = -0.25;
  EXPECT_DOUBLE_EQ(MakeTerrain(c)->Height(1.0, 1.0), -0.25);
  EXPECT_DOUBLE_EQ(t->friction(), 0.5);
}

TEST(TerrainHeights, Block) {
  auto t = MakeDefault(TerrainType::kBlock);
  EXPECT_DOUBLE_EQ(t->Height(0.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(t->Height(0.69, 0.3), 0.0);
  EXPECT_DOUBLE_EQ(t->Height(0.7, 0.0), 0.0);
  EXPECT_NEAR(t->Height(0.715, 0.0), 0.25, 1e-12);  // mid ramp: (0.5/0.03)(x-0.7)
  EXPECT_NEAR(t->Gradient(0.715, 0.0).x(), 0.5 / 0.03, 1e-9);
  EXPECT_DOUBLE_EQ(t->Height(0.73, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(t->Height(2.0, -1.0), 0.5);
  EXPECT_DOUBLE_EQ(t->Height(4.19, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(t->Height(4.21, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(t->Height(6.0, 0.0), 0.0);
}

TEST(TerrainHeights, Stairs) {
  auto t = MakeDefault(TerrainType::kStairs);
  EXPECT_DOUBLE_EQ(t->Height(0.99, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(t->Height(1.0, 0.0), 0.2);
  EXPECT_DOUBLE_EQ(t->Height(1.2, 0.5), 0.2);
  EXPECT_DOUBLE_EQ(t->Height(1.4, 0.0), 0.4);
  EXPECT_DOUBLE_EQ(t->Height(2.0, 0.0), 0.4);
  EXPECT_DOUBLE_EQ(t->Height(2.39, 0.0), 0.4);
  EXPECT_DOUBLE_EQ(t->Height(2.4, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(t->Height(3.0, 0.0), 0.0);

  TerrainConfig c = DefaultTerrainConfig(TerrainType::kStairs);
  c.step_heights = {0.1, 0.2, 0.3};
  c.step_width = 0.3;
  c.top_width = 0.5;
  auto t3 = MakeTerrain(c);
  EXPECT_DOUBLE_EQ(t3->Height(1.1, 0.0), 0.1);
  EXPECT_DOUBLE_EQ(t3->Height(1.4, 0.0), 0.2);
  EXPECT_DOUBLE_EQ(t3->Height(1.7, 0.0), 0.3);
  EXPECT_DOUBLE_EQ(t3->Height(2.05, 0.0), 0.3);
  EXPECT_DOUBLE_EQ(t3->Height(2.2, 0.0), 0.0);
}

TEST(TerrainHeights, Gap) {
  auto t = MakeDefault(TerrainType::kGap);
  EXPECT_DOUBLE_EQ(t->Height(0.5, 0.0), 0.0);
  EXPECT_NEAR(t->Height(1.0, 0.0), 0.0, 1e-12);
  EXPECT_NEAR(t->Height(1.25, 0.0), -1.5, 1e-12);   // bottom at the centre
  EXPECT_NEAR(t->Height(1.125, 0.3), -1.125, 1e-12);  // 4*1.5/0.25*0.125^2 - 1.5
  EXPECT_NEAR(t->Height(1.5 - 1e-9, 0.0), 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(t->Height(1.6, 0.0), 0.0);
  EXPECT_NEAR(t->Gradient(1.25, 0.0).x(), 0.0, 1e-12);
  EXPECT_NEAR(t->Hessian(1.25, 0.0)(0, 0), 8.0 * 1.5 / 0.25, 1e-9);
}

TEST(TerrainHeights, Slope) {
  auto t = MakeDefault(TerrainType::kSlope);
  EXPECT_DOUBLE_EQ(t->Height(0.5, 0.0), 0.0);
  EXPECT_NEAR(t->Height(1.5, 0.0), 0.35, 1e-12);
  EXPECT_NEAR(t->Height(2.0, 0.0), 0.7, 1e-12);
  EXPECT_NEAR(t->Height(2.5, 1.0), 0.35, 1e-12);
  EXPECT_DOUBLE_EQ(t->Height(3.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(t->Height(3.5, 0.0), 0.0);
  EXPECT_NEAR(t->Gradient(1.5, 0.0).x(), 0.7, 1e-12);
  EXPECT_NEAR(t->Gradient(2.5, 0.0).x(), -0.7, 1e-12);
}

TEST(TerrainHeights, Chimney) {
  auto t = MakeDefault(TerrainType::kChimney);
  EXPECT_DOUBLE_EQ(t->Height(0.9, 1.0), 0.0);       // before the chimney
  EXPECT_NEAR(t->Height(1.5, 1.0), 1.5, 1e-12);     // 3 (1.0 - 0.5)
  EXPECT_NEAR(t->Height(2.4, 0.7), 0.6, 1e-12);
  EXPECT_DOUBLE_EQ(t->Height(1.5, 0.5), 0.0);       // the plane crosses 0 at y_start
  EXPECT_NEAR(t->Height(1.5, 0.0), -1.5, 1e-12);    // a pit below the robot's path (TOWR)
  EXPECT_NEAR(t->Height(1.5, -1.0), -4.5, 1e-12);
  EXPECT_DOUBLE_EQ(t->Height(2.6, 1.0), 0.0);       // after the chimney
  EXPECT_NEAR(t->Gradient(1.5, 1.0).y(), 3.0, 1e-12);
}

TEST(TerrainHeights, ChimneyLR) {
  auto t = MakeDefault(TerrainType::kChimneyLR);
  EXPECT_DOUBLE_EQ(t->Height(0.4, 1.0), 0.0);
  EXPECT_NEAR(t->Height(1.0, 1.0), 1.0, 1e-12);     // left wall 2 (y - 0.5)
  EXPECT_NEAR(t->Height(1.0, 0.0), -1.0, 1e-12);    // the left plane continues below 0
  EXPECT_NEAR(t->Height(2.0, -1.0), 1.0, 1e-12);    // right wall -2 (y + 0.5)
  EXPECT_NEAR(t->Height(2.0, 1.0), -3.0, 1e-12);
  EXPECT_NEAR(t->Height(2.0, 0.0), -1.0, 1e-12);
  EXPECT_DOUBLE_EQ(t->Height(2.6, -1.0), 0.0);
  EXPECT_NEAR(t->Gradient(2.0, -1.0).y(), -2.0, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Parameter validation.

TEST(TerrainValidation, BadParametersThrow) {
  auto expect_throw = [](TerrainConfig c, const std::string& fragment) {
    try {
      MakeTerrain(c);
      ADD_FAILURE() << "no exception, expected one mentioning '" << fragment << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  TerrainConfig gap = DefaultTerrainConfig(TerrainType::kGap);
  gap.width = 0.0;
  expect_throw(gap, "width");
  gap = DefaultTerrainConfig(TerrainType::kGap);
  gap.depth = -0.1;
  expect_throw(gap, "depth");
  TerrainConfig stairs = DefaultTerrainConfig(TerrainType::kStairs);
  stairs.step_heights.clear();
  expect_throw(stairs, "step_heights");
  stairs = DefaultTerrainConfig(TerrainType::kStairs);
  stairs.top_width = -1.0;
  expect_throw(stairs, "top_width");
  TerrainConfig block = DefaultTerrainConfig(TerrainType::kBlock);
  block.ramp = 4.0;
  expect_throw(block, "ramp");
  block = DefaultTerrainConfig(TerrainType::kBlock);
  block.length = 0.0;
  expect_throw(block, "length");
  TerrainConfig slope = DefaultTerrainConfig(TerrainType::kSlope);
  slope.up_length = 0.0;
  expect_throw(slope, "up_length");
  TerrainConfig chimney = DefaultTerrainConfig(TerrainType::kChimney);
  chimney.slope = std::nan("");
  expect_throw(chimney, "slope");
  TerrainConfig flat = DefaultTerrainConfig(TerrainType::kFlat);
  flat.friction = -0.5;
  expect_throw(flat, "friction");
  expect_throw(DefaultTerrainConfig(TerrainType::kHeightmap), "file must be given");
}

TEST(TerrainValidation, ZeroRampBlockIsAStep) {
  TerrainConfig c = DefaultTerrainConfig(TerrainType::kBlock);
  c.ramp = 0.0;
  auto t = MakeTerrain(c);
  EXPECT_DOUBLE_EQ(t->Height(0.7, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(t->Height(0.69, 0.0), 0.0);
  EXPECT_TRUE(t->Gradient(0.7, 0.0).allFinite());
}

// ---------------------------------------------------------------------------------------------
// Derivative checks against central finite differences.

/// Breakpoints of a terrain (lines x = const and y = const); random points keep away from them.
struct Kinks {
  std::vector<double> x, y;
};

Kinks KinksOf(const TerrainConfig& c) {
  Kinks k;
  switch (c.type) {
    case TerrainType::kFlat:
    case TerrainType::kHeightmap:
      break;
    case TerrainType::kBlock:
      k.x = {c.start, c.start + c.ramp, c.start + c.length};
      break;
    case TerrainType::kStairs:
      for (size_t i = 0; i < c.step_heights.size(); ++i) k.x.push_back(c.start + i * c.step_width);
      k.x.push_back(k.x.back() + c.top_width);
      break;
    case TerrainType::kGap:
      k.x = {c.start, c.start + c.width};
      break;
    case TerrainType::kSlope:
      k.x = {c.start, c.start + c.up_length, c.start + c.up_length + c.down_length};
      break;
    case TerrainType::kChimney:
      k.x = {c.start, c.start + c.length};
      break;
    case TerrainType::kChimneyLR:
      k.x = {c.start, c.start + c.length, c.start + 2 * c.length};
      break;
  }
  return k;
}

bool NearKink(const Kinks& k, double x, double y, double margin) {
  for (double kx : k.x)
    if (std::abs(x - kx) < margin) return true;
  for (double ky : k.y)
    if (std::abs(y - ky) < margin) return true;
  return false;
}

/// Seeded random points in [x_lo, x_hi] x [-1.5, 1.5] at least `margin` away from every kink.
std::vector<Eigen::Vector2d> RandomPoints(const Kinks& k, double x_lo, double x_hi, int n,
                                          double margin = 1e-3) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> ux(x_lo, x_hi), uy(-1.5, 1.5);
  std::vector<Eigen::Vector2d> pts;
  while (static_cast<int>(pts.size()) < n) {
    const double x = ux(rng), y = uy(rng);
    if (!NearKink(k, x, y, margin)) pts.emplace_back(x, y);
  }
  return pts;
}

/// Error measure: |analytic - fd| / max(1, |analytic|) (relative for large, absolute for small).
double ScaledError(double analytic, double fd) {
  return std::abs(analytic - fd) / std::max(1.0, std::abs(analytic));
}

/// Generic checker: the function f(x, y) (R^m) against its claimed Jacobian J(x, y) (m x 2) by
/// central differences with step h. Returns "" if every entry is within tol, else a description
/// of the worst entry (point, row, column, analytic, numeric, error).
std::string CheckJacobian(const std::string& what,
                          const std::function<Eigen::VectorXd(double, double)>& f,
                          const std::function<Eigen::MatrixXd(double, double)>& jac,
                          const std::vector<Eigen::Vector2d>& points, double tol,
                          double h = 1e-6) {
  double worst = 0.0;
  std::ostringstream report;
  for (const auto& p : points) {
    const Eigen::MatrixXd analytic = jac(p.x(), p.y());
    for (int col = 0; col < 2; ++col) {
      const Eigen::Vector2d e = (col == 0 ? Eigen::Vector2d(h, 0) : Eigen::Vector2d(0, h));
      const Eigen::VectorXd fd =
          (f(p.x() + e.x(), p.y() + e.y()) - f(p.x() - e.x(), p.y() - e.y())) / (2 * h);
      for (int row = 0; row < fd.size(); ++row) {
        const double err = ScaledError(analytic(row, col), fd(row));
        if (err > worst) {
          worst = err;
          report.str("");
          report << what << " at (" << p.x() << ", " << p.y() << ") row " << row << " col "
                 << (col == 0 ? "x" : "y") << ": analytic " << analytic(row, col) << ", numeric "
                 << fd(row) << ", error " << err;
        }
      }
    }
  }
  return worst > tol ? report.str() : "";
}

/// Runs all derivative checks of one terrain; returns the failures ("" if none).
std::string CheckAllDerivatives(const Terrain& t, const std::vector<Eigen::Vector2d>& pts,
                                double tol) {
  using V = Eigen::VectorXd;
  using M = Eigen::MatrixXd;
  std::vector<std::string> failures = {
      CheckJacobian(
          "gradient", [&](double x, double y) { return V::Constant(1, t.Height(x, y)); },
          [&](double x, double y) { return M(t.Gradient(x, y).transpose()); }, pts, tol),
      CheckJacobian(
          "hessian", [&](double x, double y) { return V(t.Gradient(x, y)); },
          [&](double x, double y) { return M(t.Hessian(x, y)); }, pts, tol),
      CheckJacobian(
          "normal_unnormalized", [&](double x, double y) { return V(t.NormalUnnormalized(x, y)); },
          [&](double x, double y) { return M(t.NormalUnnormalizedJacobian(x, y)); }, pts, tol),
      CheckJacobian(
          "normal", [&](double x, double y) { return V(t.Normal(x, y)); },
          [&](double x, double y) { return M(t.NormalJacobian(x, y)); }, pts, tol),
      CheckJacobian(
          "tangent_x", [&](double x, double y) { return V(t.TangentX(x, y)); },
          [&](double x, double y) { return M(t.TangentXJacobian(x, y)); }, pts, tol),
      CheckJacobian(
          "tangent_y", [&](double x, double y) { return V(t.TangentY(x, y)); },
          [&](double x, double y) { return M(t.TangentYJacobian(x, y)); }, pts, tol),
  };
  std::string all;
  for (const auto& f : failures)
    if (!f.empty()) all += f + "\n";
  return all;
}

/// Configurations checked: every default, plus variants whose curved/sloped parts are wider
/// (so that many random points fall on them).
std::vector<TerrainConfig> ConfigsToCheck() {
  std::vector<TerrainConfig> configs;
  for (TerrainType t : kAnalyticTypes) configs.push_back(DefaultTerrainConfig(t));
  TerrainConfig block = DefaultTerrainConfig(TerrainType::kBlock);
  block.ramp = 1.0;
  configs.push_back(block);
  TerrainConfig gap = DefaultTerrainConfig(TerrainType::kGap);
  gap.width = 2.0;
  gap.depth = 0.3;
  configs.push_back(gap);
  TerrainConfig stairs = DefaultTerrainConfig(TerrainType::kStairs);
  stairs.step_heights = {0.1, -0.2, 0.3};
  configs.push_back(stairs);
  TerrainConfig slope = DefaultTerrainConfig(TerrainType::kSlope);
  slope.up_length = 0.5;
  slope.down_length = 2.0;
  slope.height = -0.4;
  configs.push_back(slope);
  TerrainConfig flat = DefaultTerrainConfig(TerrainType::kFlat);
  flat.height = 0.3;
  configs.push_back(flat);
  return configs;
}

TEST(TerrainDerivatives, MatchFiniteDifferences) {
  const double kTol = 1e-6;
  for (const TerrainConfig& c : ConfigsToCheck()) {
    auto t = MakeTerrain(c);
    const Kinks kinks = KinksOf(c);
    const auto pts = RandomPoints(kinks, -0.5, 5.0, 400);
    EXPECT_EQ(CheckAllDerivatives(*t, pts, kTol), "") << TerrainTypeName(c.type);
  }
}

TEST(TerrainDerivatives, DenseOnCurvedParts) {
  // Points only inside the gap parabola and the wide ramp (where Hessian / gradient are nonzero).
  TerrainConfig gap = DefaultTerrainConfig(TerrainType::kGap);
  auto g = MakeTerrain(gap);
  EXPECT_EQ(CheckAllDerivatives(*g, RandomPoints(KinksOf(gap), 1.0, 1.5, 200), 1e-6), "");
  TerrainConfig chimney = DefaultTerrainConfig(TerrainType::kChimney);
  auto ch = MakeTerrain(chimney);
  EXPECT_EQ(CheckAllDerivatives(*ch, RandomPoints(KinksOf(chimney), 1.0, 2.5, 200), 1e-6), "");
  TerrainConfig lr = DefaultTerrainConfig(TerrainType::kChimneyLR);
  auto clr = MakeTerrain(lr);
  EXPECT_EQ(CheckAllDerivatives(*clr, RandomPoints(KinksOf(lr), 0.5, 2.5, 200), 1e-6), "");
}

/// A gap whose Hessian is deliberately wrong by 1%: the checker must catch it.
class WrongHessianGap : public Terrain {
 public:
  explicit WrongHessianGap(std::unique_ptr<Terrain> gap) : Terrain(0.5), gap_(std::move(gap)) {}
  double Height(double x, double y) const override { return gap_->Height(x, y); }
  Eigen::Vector2d Gradient(double x, double y) const override { return gap_->Gradient(x, y); }
  Eigen::Matrix2d Hessian(double x, double y) const override {
    return 1.01 * gap_->Hessian(x, y);
  }

 private:
  std::unique_ptr<Terrain> gap_;
};

TEST(TerrainDerivatives, CheckerCatchesAWrongHessian) {
  TerrainConfig gap = DefaultTerrainConfig(TerrainType::kGap);
  WrongHessianGap wrong(MakeTerrain(gap));
  const std::string failures =
      CheckAllDerivatives(wrong, RandomPoints(KinksOf(gap), 1.0, 1.5, 50), 1e-6);
  EXPECT_NE(failures.find("hessian"), std::string::npos) << failures;
  EXPECT_NE(failures.find("normal"), std::string::npos) << failures;
}

TEST(TerrainBasis, OrthonormalRightHanded) {
  for (const TerrainConfig& c : ConfigsToCheck()) {
    auto t = MakeTerrain(c);
    for (const auto& p : RandomPoints(KinksOf(c), -0.5, 5.0, 200)) {
      const Eigen::Vector3d n = t->Normal(p.x(), p.y());
      const Eigen::Vector3d t1 = t->TangentX(p.x(), p.y());
      const Eigen::Vector3d t2 = t->TangentY(p.x(), p.y());
      const std::string where = TerrainTypeName(c.type);
      EXPECT_NEAR(n.norm(), 1.0, 1e-12) << where;
      EXPECT_NEAR(t1.norm(), 1.0, 1e-12) << where;
      EXPECT_NEAR(t2.norm(), 1.0, 1e-12) << where;
      EXPECT_NEAR(n.dot(t1), 0.0, 1e-12) << where;
      EXPECT_NEAR(n.dot(t2), 0.0, 1e-12) << where;
      EXPECT_NEAR(t1.dot(t2), 0.0, 1e-12) << where;
      EXPECT_NEAR((t1.cross(t2) - n).norm(), 0.0, 1e-12) << where;
      EXPECT_GT(n.z(), 0.0) << where;  // points out of the ground
      // The normal is perpendicular to the surface: n ~ (-h_x, -h_y, 1).
      const Eigen::Vector2d g = t->Gradient(p.x(), p.y());
      EXPECT_NEAR((n * std::sqrt(1 + g.squaredNorm()) - Eigen::Vector3d(-g.x(), -g.y(), 1)).norm(),
                  0.0, 1e-12)
          << where;
    }
  }
}

TEST(TerrainBasis, FlatGroundIsWorldAxes) {
  auto t = MakeDefault(TerrainType::kFlat);
  EXPECT_TRUE(t->Normal(0.3, 0.1).isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(t->TangentX(0.3, 0.1).isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(t->TangentY(0.3, 0.1).isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(t->NormalJacobian(0.3, 0.1).isZero());
}

}  // namespace
}  // namespace towr
