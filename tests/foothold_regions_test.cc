// FootholdRegions (even ground next to edges) and EvenGroundBounds, the bounds that keep the
// stance footholds of the planner's stage-0 and stage-1 plans on their treads in the later
// stages.
#include "terrain/foothold_regions.h"

#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include "formulations/srbd_phase/srbd_phase.h"
#include "test_problems.h"

namespace towr {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::unique_ptr<Terrain> Shape(TerrainType type) { return MakeTerrain(DefaultTerrainConfig(type)); }

// The stairs: 0.2 m on [1.0, 1.4), 0.4 m on [1.4, 2.4), 0 beyond. 1 cm grid, 4 cm margin.
FootholdRegions StairRegions(const Terrain& stairs) {
  return FootholdRegions(stairs, {0, -1}, {3, 1}, 0.01, 10.0, 0.04);
}

TEST(FootholdRegions, ATreadMinusItsMargins) {
  const auto stairs = Shape(TerrainType::kStairs);
  const FootholdRegions r = StairRegions(*stairs);
  ASSERT_TRUE(r.has_edges());
  // The middle of the first tread: the region spans it, 5-6 cm short of both risers (the
  // edge samples are the two next to each jump, the margin is 4 samples beyond them), and
  // along y (no edge there) it is open once it gets `reach` far.
  const auto box = r.Around({1.2, 0.0}, 0.2, 0.5, 0.1, 0.05);
  ASSERT_TRUE(box);
  EXPECT_NEAR(box->lo.x(), 1.05, 1e-9);
  EXPECT_NEAR(box->hi.x(), 1.34, 1e-9);
  EXPECT_EQ(box->lo.y(), -kInf);
  EXPECT_EQ(box->hi.y(), kInf);
  EXPECT_FALSE(r.Blocked({1.2, 0.0}));
  EXPECT_TRUE(r.Blocked({1.37, 0.0}));
  EXPECT_TRUE(r.Blocked({1.42, 0.0}));
  // No sample inside the region is blocked (y: the grid's width).
  for (double x = box->lo.x(); x <= box->hi.x() + 1e-9; x += 0.01)
    for (double y = -1.0; y <= 1.0 + 1e-9; y += 0.05)
      EXPECT_FALSE(r.Blocked({x, y})) << x << ", " << y;
  // A point on even ground keeps its own region whatever level is asked for (the level
  // only picks where to start from a blocked point).
  const auto same = r.Around({1.2, 0.0}, 0.14, 0.5, 0.1, 0.05);
  ASSERT_TRUE(same);
  EXPECT_EQ(same->lo, box->lo);
  EXPECT_EQ(same->hi, box->hi);
}

TEST(FootholdRegions, AFootAtAnEdgeMovesBackOnItsOwnLevel) {
  const auto stairs = Shape(TerrainType::kStairs);
  const FootholdRegions r = StairRegions(*stairs);
  // 5 mm before the drop at x = 2.4, on the top tread (0.4 m): the nearest even ground is
  // 5.5 cm beyond the drop (at 0 m) or 5.5 cm back on the tread; the region is the tread's.
  const auto top = r.Around({2.395, 0.0}, 0.4, 1.0, 0.1, 0.05);
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->hi.x(), 2.34, 1e-9);
  EXPECT_NEAR(top->lo.x(), 1.45, 1e-9);
  // The same point seen from the ground after the drop (a foot that stands at 0 m there):
  // the region is the ground beyond it.
  const auto below = r.Around({2.395, 0.0}, 0.0, 1.0, 0.1, 0.05);
  ASSERT_TRUE(below);
  EXPECT_NEAR(below->lo.x(), 2.45, 1e-9);
  EXPECT_EQ(below->hi.x(), kInf);  // the grid's border is not an edge
  // No ground at 0.3 m within 10 cm: no region.
  EXPECT_FALSE(r.Around({2.395, 0.0}, 0.3, 1.0, 0.1, 0.05));
}

TEST(FootholdRegions, NoEdgesOnFlatGroundOrSlopes) {
  // The slope (35 deg, kinks at 1, 2 and 3 m) and the chimney wall (slope 3 = 72 deg) are
  // not edges; the block's riser (0.5 m over 3 cm, 86 deg) and the chimney's ends (the
  // tilted plane starts with a jump at x = 1) are.
  for (TerrainType t : {TerrainType::kFlat, TerrainType::kSlope}) {
    const auto terrain = Shape(t);
    EXPECT_FALSE(FootholdRegions(*terrain, {0, -1}, {4, 1}, 0.01, 10.0, 0.04).has_edges());
  }
  const auto block = Shape(TerrainType::kBlock);
  const FootholdRegions r(*block, {0, -1}, {4, 1}, 0.01, 10.0, 0.04);
  EXPECT_TRUE(r.has_edges());
  EXPECT_TRUE(r.Blocked({0.72, 0}));
  EXPECT_FALSE(r.Blocked({0.85, 0}));
  EXPECT_FALSE(r.Blocked({0.6, 0}));
  const auto chimney = Shape(TerrainType::kChimney);
  const FootholdRegions c(*chimney, {0, -1}, {4, 1}, 0.01, 10.0, 0.04);
  EXPECT_FALSE(c.Blocked({1.75, 0.7}));  // on the wall, 0.6 m up
  EXPECT_TRUE(c.Blocked({1.0, 0.0}));    // 1.5 m jump at the chimney's start
}

TEST(EvenGroundBounds, KeepStanceFootholdsOnTheirTreads) {
  // HyQ walking up the stairs: every stance foothold but the initial ones gets xy bounds; a
  // foothold moved to 5 mm before a riser on the lower ground is bounded back on that ground
  // and a foothold on even ground lies inside its bounds.
  Problem p = testing::TestProblem("hyq", TerrainType::kStairs, 2.0, 1.2, "walk", 2, false);
  const auto terrain = MakeTerrain(p.terrain);
  SrbdPhaseFormulation f(p, *terrain, p.gait.phases, SrbdPhaseFormulation::Options{});
  const SrbdModel& m = f.model();
  Eigen::VectorXd x = f.nlp().InitialGuess();
  int stances = 0;
  for (int i = 0; i < m.num_feet(); ++i)
    for (int k = 1; k < m.motion[i].num_phases(); ++k) stances += m.IsStance(i, k);
  // Foot LF's first stance after its first swing: at x = 0.995, z = 0 (just before the riser).
  const int k = m.IsStance(0, 1) ? 1 : 2;
  const int moved = m.motion[0].nodes()[m.StanceNode(0, k)].pos_var;
  x[moved] = 0.995;
  x[moved + 2] = 0.0;
  const FootholdRegions regions = EvenGround(p, *terrain);
  const std::vector<VariableBound> bounds = EvenGroundBounds(m, x, regions, false);
  EXPECT_EQ(static_cast<int>(bounds.size()), 2 * stances);
  bool found = false;
  for (const VariableBound& b : bounds) {
    EXPECT_LE(b.lo, b.hi);
    if (b.var == moved) {
      found = true;
      // 4-6 cm before the riser (the task's grid is not aligned with it), on the lower ground.
      EXPECT_NEAR(b.hi, 0.95, 0.011);
      EXPECT_LT(b.lo, 0.5);
    }
  }
  // Bounds come in (x, y) pairs; a foothold on even ground lies inside its own.
  for (size_t j = 0; j + 1 < bounds.size(); j += 2) {
    const int v = bounds[j].var;
    ASSERT_EQ(bounds[j + 1].var, v + 1);
    const Eigen::Vector2d q = x.segment<2>(v);
    if (regions.Blocked(q)) continue;
    EXPECT_LE(bounds[j].lo, q.x());
    EXPECT_GE(bounds[j].hi, q.x());
    EXPECT_LE(bounds[j + 1].lo, q.y());
    EXPECT_GE(bounds[j + 1].hi, q.y());
  }
  EXPECT_TRUE(found);
  // A flat copy of the task has no edges: no bounds.
  Problem flat = testing::TestProblem("hyq", TerrainType::kFlat, 2.0, 1.2, "walk", 2, false);
  const auto plane = MakeTerrain(flat.terrain);
  SrbdPhaseFormulation g(flat, *plane, flat.gait.phases, SrbdPhaseFormulation::Options{});
  EXPECT_TRUE(
      EvenGroundBounds(g.model(), g.nlp().InitialGuess(), EvenGround(flat, *plane), true).empty());
}

TEST(FootholdRegions, BestEvenIsTheUnblockedSampleOfLeastCost) {
  const auto stairs = Shape(TerrainType::kStairs);
  const FootholdRegions r = StairRegions(*stairs);
  // At the drop at x = 2.4 (0.4 m to 0): the samples within 4 cm are blocked, so the best
  // sample towards +x is the first one on the ground below, towards -x the last on the top.
  // (Samples every 1 cm; the edge samples are 2.39 and 2.40, the blocked ones 2.35-2.44.)
  const auto down = r.BestEven({2.396, 0.0}, 0.1, [](const Eigen::Vector3d& s) { return -s.x(); });
  ASSERT_TRUE(down);
  EXPECT_NEAR(down->x(), 2.5, 1e-9);  // the window's far side
  EXPECT_DOUBLE_EQ(down->z(), 0.0);
  const auto near = r.BestEven({2.396, 0.0}, 0.1, [](const Eigen::Vector3d& s) {
    return std::abs(s.x() - 2.396) + std::abs(s.y()) + (s.z() > 0.2 ? 0.0 : 1.0);
  });
  ASSERT_TRUE(near);
  EXPECT_NEAR(near->x(), 2.34, 1e-9);  // the top's last unblocked sample
  EXPECT_DOUBLE_EQ(near->z(), 0.4);
  // Nothing unblocked within 2 cm of the drop; outside the grid nothing either.
  EXPECT_FALSE(r.BestEven({2.40, 0.0}, 0.02, [](const Eigen::Vector3d&) { return 0.0; }));
  EXPECT_FALSE(r.BestEven({5.0, 0.0}, 0.1, [](const Eigen::Vector3d&) { return 0.0; }));
}

TEST(EvenGroundBounds, AFootholdBetweenTwoLevelsGoesToTheLevelItsBoxReaches) {
  // A foothold of a stage-0 plan on the smoothed copy of the stairs' drop at x = 2.4, halfway
  // down (z = 0.25): no even ground of its height lies within 10 cm. It is bounded to the
  // level whose even ground lies in (or nearest to) its range-of-motion box, whichever side is
  // nearer in xy: with the base holding the box's centre on the ground below during the
  // stance, below; with it on the top, the top.
  // (Goal x = 2.0: the task's grid reaches past the drop.)
  Problem p = testing::TestProblem("hyq", TerrainType::kStairs, 2.0, 2.0, "walk", 2, false);
  const auto terrain = MakeTerrain(p.terrain);
  SrbdPhaseFormulation f(p, *terrain, p.gait.phases, SrbdPhaseFormulation::Options{});
  const SrbdModel& m = f.model();
  const FootholdRegions regions = EvenGround(p, *terrain);
  const int foot = 0;  // LF
  const int k = m.IsStance(foot, 1) ? 1 : 2;
  const int var = m.motion[foot].nodes()[m.StanceNode(foot, k)].pos_var;
  const Eigen::Vector3d nominal = m.robot.feet[foot].nominal_B;
  // The stance's time window in the guess's (fixed) schedule.
  std::vector<double> d;
  m.motion[foot].Durations(f.nlp().InitialGuess(), d);
  double t0 = 0;
  for (int j = 0; j < k; ++j) t0 += d[j];
  const double t1 = t0 + d[k];
  // The base is yawed (so that R and its transpose differ) and holds the box's centre at
  // `centre` during the stance, at `elsewhere` outside it (so that the stance's times count).
  constexpr double kYaw = 0.6;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(kYaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  bool choose_level = true;
  auto bound_x = [&](const Eigen::Vector3d& centre, const Eigen::Vector3d& elsewhere) {
    Eigen::VectorXd x = f.nlp().InitialGuess();
    const int nn = m.base_lin.num_nodes();
    for (int n = 0; n < nn; ++n) {
      const double t = m.horizon * n / (nn - 1);
      const bool during = t >= t0 - 1e-9 && t <= t1 + 1e-9;
      x.segment<3>(m.base_lin.nodes()[n].pos_var) = (during ? centre : elsewhere) - R * nominal;
      x.segment<3>(m.base_lin.nodes()[n].vel_var).setZero();
    }
    for (const auto& node : m.base_ang.nodes()) {
      x.segment<3>(node.pos_var) = Eigen::Vector3d(0, 0, kYaw);
      x.segment<3>(node.vel_var).setZero();
    }
    x.segment<3>(var) = Eigen::Vector3d(2.395, centre.y(), 0.25);
    for (const VariableBound& b : EvenGroundBounds(m, x, regions, choose_level))
      if (b.var == var) return std::make_pair(b.lo, b.hi);
    return std::make_pair(kInf, -kInf);
  };
  const Eigen::Vector3d low(2.5, 0.1, 0.0), high(2.3, 0.1, 0.4);
  ASSERT_GT(t1 - t0, 0.1);
  ASSERT_TRUE(t0 > 0.05 || t1 < m.horizon - 0.05);  // the stance is not the whole horizon
  const auto below = bound_x(low, high);
  EXPECT_NEAR(below.first, 2.45, 0.006);  // the ground below, from 5 cm after the drop
  EXPECT_GT(below.second, 2.6);
  const auto top = bound_x(high, low);
  EXPECT_NEAR(top.second, 2.34, 0.006);   // the top, up to 6 cm before the drop
  EXPECT_LT(top.first, 2.0);
  // Without choose_level (a plan on the real terrain) the foothold is left free.
  choose_level = false;
  EXPECT_EQ(bound_x(low, high).first, kInf);
}

TEST(PlaceMovedFootholdsOnTerrain, SetsTheHeightOfMovedFootholdsOnly) {
  Problem p = testing::TestProblem("hyq", TerrainType::kStairs, 2.0, 1.2, "walk", 2, false);
  const auto terrain = MakeTerrain(p.terrain);
  SrbdPhaseFormulation f(p, *terrain, p.gait.phases, SrbdPhaseFormulation::Options{});
  const SrbdModel& m = f.model();
  const Eigen::VectorXd before = f.nlp().InitialGuess();
  Eigen::VectorXd x = before;
  const int k = m.IsStance(0, 1) ? 1 : 2;
  const int moved = m.motion[0].nodes()[m.StanceNode(0, k)].pos_var;
  const int kept = m.motion[1].nodes()[m.StanceNode(1, m.IsStance(1, 1) ? 1 : 2)].pos_var;
  x[moved] = 1.2;  // onto the first tread (0.2 m)
  x[moved + 2] = 0.13;
  x[kept + 2] = 0.07;  // xy unchanged: its height is left as it is
  PlaceMovedFootholdsOnTerrain(m, before, x);
  EXPECT_DOUBLE_EQ(x[moved + 2], 0.2);
  EXPECT_DOUBLE_EQ(x[kept + 2], 0.07);
}

}  // namespace
}  // namespace towr
