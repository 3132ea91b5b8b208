// Where a plan leaves its range-of-motion box, cuts into the terrain or violates the dynamics
// between the rows (RangeOfMotionExcess, ClearanceExcess, DynamicsExcess): the locations the
// planner's check rounds add rows at.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "formulations/srbd_phase/srbd_constraints.h"
#include "formulations/srbd_phase/srbd_phase.h"
#include "test_problems.h"

namespace towr {
namespace {

/// A biped standing still for 1.6 s (goal = start), walking on the spot: the initial guess
/// keeps every foot at its nominal position and the base at rest.
struct StandingTask {
  StandingTask()
      : problem(testing::TestProblem("biped", TerrainType::kFlat, 1.6, 0.0, "walk", 2, false)),
        terrain(MakeTerrain(problem.terrain)),
        formulation(problem, *terrain, problem.gait.phases, SrbdPhaseFormulation::Options{}) {}
  Problem problem;
  std::unique_ptr<Terrain> terrain;
  SrbdPhaseFormulation formulation;
};

/// The first swing piece of `foot`'s motion spline, or -1.
int FirstSwingPiece(const SrbdModel& m, int foot) {
  const auto& segs = m.motion[foot].segments();
  for (int s = 0; s < static_cast<int>(segs.size()); ++s)
    if (!segs[s].constant) return s;
  return -1;
}

TEST(RangeOfMotionExcess, NoneAtTheNominalStance) {
  StandingTask task;
  const Eigen::VectorXd x = task.formulation.nlp().InitialGuess();
  double excess = -1;
  const auto cuts = RangeOfMotionExcess(task.formulation.model(), x, 0.005, 0.001, &excess);
  EXPECT_TRUE(cuts.empty());
  EXPECT_LE(excess, 0.001);
}

TEST(RangeOfMotionExcess, FindsAFootholdMovedOutOfTheBox) {
  StandingTask task;
  const SrbdModel& m = task.formulation.model();
  Eigen::VectorXd x = task.formulation.nlp().InitialGuess();
  // Foot L's second stance, 0.4 m forward: 0.15 m beyond the 0.25 m box.
  const int k = m.IsStance(0, 2) ? 2 : 3;
  const int var = m.motion[0].nodes()[m.StanceNode(0, k)].pos_var;
  x[var] += 0.4;
  double excess = 0;
  const auto cuts = RangeOfMotionExcess(m, x, 0.005, 0.01, &excess);
  EXPECT_NEAR(excess, 0.15, 0.01);
  ASSERT_FALSE(cuts.empty());
  // Every cut is foot L's, inside the swings next to that stance or the stance itself.
  double t0 = 0;
  for (int j = 0; j < k - 1; ++j) t0 += m.schedule[0].durations[j];
  const double t1 = t0 + m.schedule[0].durations[k - 1] + m.schedule[0].durations[k] +
                    m.schedule[0].durations[k + 1];
  for (const auto& [t, foot] : cuts) {
    EXPECT_EQ(foot, 0);
    EXPECT_GE(t, t0);
    EXPECT_LE(t, t1);
  }
  // One run of excess above 1 cm: one cut, at its largest excess.
  EXPECT_EQ(cuts.size(), 1u);
}

TEST(RangeOfMotionExcess, OneCutPerExcursion) {
  StandingTask task;
  const SrbdModel& m = task.formulation.model();
  Eigen::VectorXd x = task.formulation.nlp().InitialGuess();
  // Foot L's second stance 0.4 m forward, its third 0.4 m back: the swing between them
  // passes through the box, so there are two separate excursions.
  const int k = m.IsStance(0, 2) ? 2 : 3;
  ASSERT_TRUE(m.IsStance(0, k + 2));
  x[m.motion[0].nodes()[m.StanceNode(0, k)].pos_var] += 0.4;
  x[m.motion[0].nodes()[m.StanceNode(0, k + 2)].pos_var] -= 0.4;
  double excess = 0;
  const auto cuts = RangeOfMotionExcess(m, x, 0.005, 0.01, &excess);
  ASSERT_EQ(cuts.size(), 2u);
  EXPECT_LT(cuts[0].first, cuts[1].first);
  EXPECT_EQ(cuts[0].second, 0);
  EXPECT_EQ(cuts[1].second, 0);
}

TEST(ClearanceExcess, NoneForLiftedSwings) {
  StandingTask task;
  double deepest = 1;
  const auto cuts =
      ClearanceExcess(task.formulation.model(), task.formulation.nlp().InitialGuess(), 0.005,
                      100, &deepest);
  EXPECT_TRUE(cuts.empty());
  // `deepest` is the largest depth found, 0 if no point is below the terrain: the guess
  // lifts every swing 10 cm at its middle.
  EXPECT_EQ(deepest, 0.0);
}

TEST(ClearanceExcess, FindsASwingThroughTheGround) {
  StandingTask task;
  const SrbdModel& m = task.formulation.model();
  Eigen::VectorXd x = task.formulation.nlp().InitialGuess();
  // Foot L's first swing: its inner node 0.2 m down, i.e. 0.1 m below the ground.
  const auto& segs = m.motion[0].segments();
  const int s0 = FirstSwingPiece(m, 0);
  ASSERT_GE(s0, 0);
  ASSERT_EQ(segs[s0].count, 2);
  const int node = segs[s0].node1;
  x[m.motion[0].nodes()[node].pos_var + 2] -= 0.2;
  double deepest = 0;
  const auto cuts = ClearanceExcess(m, x, 0.005, 100, &deepest);
  EXPECT_NEAR(deepest, 0.1, 1e-9);  // at the node itself (end of piece s0, start of s0 + 1)
  // One run in each of the two pieces, each with its first, deepest and last point; the
  // deepest point is the node, which ends the run in piece s0 and starts it in s0 + 1.
  ASSERT_EQ(cuts.size(), 4u);
  for (const PiecePoint& c : cuts) {
    EXPECT_EQ(c.foot, 0);
    EXPECT_TRUE(c.segment == s0 || c.segment == s0 + 1);
    PhaseSpline::PieceEval e;
    m.motion[0].EvaluatePiece(x, c.segment, c.fraction, e);
    EXPECT_GT(-e.value[0].z(), 0.005);  // every cut is deeper than the tolerance
  }
  // The node itself has a terrain row: the cuts next to it are one scan step inside.
  EXPECT_EQ(cuts[1].segment, s0);
  EXPECT_DOUBLE_EQ(cuts[1].fraction, 0.99);  // deepest (and last) point of piece s0
  EXPECT_EQ(cuts[2].segment, s0 + 1);
  EXPECT_DOUBLE_EQ(cuts[2].fraction, 0.01);  // deepest (and first) point of piece s0 + 1
  // The swing_clearance set gains one row per cut, valued at the foot's height there.
  SrbdPhaseFormulation::Options o;
  o.extra_clearance = cuts;
  SrbdPhaseFormulation with_rows(task.problem, *task.terrain, task.problem.gait.phases, o);
  const ConstraintSet* set = nullptr;
  for (const auto& c : with_rows.nlp().constraints())
    if (c->name() == "swing_clearance") set = c.get();
  ASSERT_NE(set, nullptr);
  Eigen::VectorXd g(set->rows());
  set->Evaluate(x, g);
  const int n = set->rows() - static_cast<int>(cuts.size());
  for (size_t r = 0; r < cuts.size(); ++r) {
    PhaseSpline::PieceEval e;
    m.motion[0].EvaluatePiece(x, cuts[r].segment, cuts[r].fraction, e);
    EXPECT_NEAR(g[n + r], e.value[0].z(), 1e-12);
  }
  EXPECT_NEAR(g.minCoeff(), -0.1, 1e-4);  // one scan step from the node, 0.1 m deep
}

/// The swing rows of flat ground (swing_clearance_hull): the inner Bezier control points of
/// each swing piece. They are the piece's control points (b1 = x0 + v0 T/3 of the piece
/// after an inner node), and their least value bounds every swing from below everywhere:
/// a swing whose inner node stands 10 cm up but plunges at 10 m/s dips through the ground
/// after it, and the rows see it.
TEST(SwingClearanceHull, ControlPointsBoundEverySwingFromBelow) {
  StandingTask task;
  SrbdPhaseFormulation::Options o;
  o.swing_clearance_hull = true;
  SrbdPhaseFormulation f(task.problem, *task.terrain, task.problem.gait.phases, o);
  const SrbdModel& m = f.model();
  const ConstraintSet* set = nullptr;
  for (const auto& c : f.nlp().constraints()) {
    EXPECT_NE(c->name(), "swing_clearance");  // no samples without extra points
    if (c->name() == "swing_clearance_hull") set = c.get();
  }
  ASSERT_NE(set, nullptr);
  // The lowest point of any swing on a fine grid, and the lowest row.
  auto lowest_swing = [&](const Eigen::VectorXd& x) {
    double low = INFINITY;
    for (int i = 0; i < m.num_feet(); ++i)
      for (int s = 0; s < static_cast<int>(m.motion[i].segments().size()); ++s) {
        if (m.motion[i].segments()[s].constant) continue;
        for (int j = 0; j <= 400; ++j) {
          PhaseSpline::PieceEval e;
          m.motion[i].EvaluatePiece(x, s, j / 400.0, e);
          low = std::min(low, e.value[0].z());
        }
      }
    return low;
  };
  // Two rows per inner swing node (b2 of the piece before it, b1 of the piece after it);
  // none at the footholds: every swing of this task lies between two stances.
  int inner_nodes = 0;
  for (int i = 0; i < m.num_feet(); ++i)
    for (const auto& phase : m.motion[i].phases())
      if (!phase.constant) inner_nodes += phase.polys - 1;
  ASSERT_GT(inner_nodes, 0);
  EXPECT_EQ(set->rows(), 2 * inner_nodes);
  Eigen::VectorXd x = f.nlp().InitialGuess();
  Eigen::VectorXd g(set->rows());
  set->Evaluate(x, g);
  EXPECT_GE(g.minCoeff(), 0.0);  // the guess lifts every swing
  EXPECT_GE(lowest_swing(x), -1e-12);

  const auto& segs = m.motion[0].segments();
  const int s0 = FirstSwingPiece(m, 0);
  ASSERT_GE(s0, 0);
  ASSERT_EQ(segs[s0].count, 2);
  const auto& node = m.motion[0].nodes()[segs[s0].node1];
  x[node.pos_var + 2] = 0.1;
  x[node.vel_var + 2] = -10.0;
  std::vector<double> durations;
  m.motion[0].Durations(x, durations);
  double t0 = 0, T = 0;
  m.motion[0].SegmentTiming(durations, s0 + 1, t0, T, nullptr, nullptr);
  set->Evaluate(x, g);
  EXPECT_NEAR(g.minCoeff(), 0.1 - 10.0 * T / 3, 1e-12);  // b1 of piece s0 + 1
  const double low = lowest_swing(x);
  EXPECT_LT(low, -0.01);              // the swing goes through the ground ...
  EXPECT_LE(g.minCoeff(), low);       // ... and no lower than its lowest control point
  EXPECT_EQ(set->RowLabel(static_cast<int>(std::min_element(g.data(), g.data() + g.size()) -
                                           g.data())),
            "foot L, swing piece " + std::to_string(s0 + 1) + " Bezier point 1 [m]");
}

/// The standing task's initial guess with no force at all: the base at rest falls, the
/// linear residual is g in every piece.
Eigen::VectorXd WithoutForces(const StandingTask& task) {
  Eigen::VectorXd x = task.formulation.nlp().InitialGuess();
  for (const auto& v : task.formulation.nlp().variables())
    if (v.name.rfind("force_", 0) == 0) x.segment(v.offset, v.size()).setZero();
  return x;
}

TEST(DynamicsExcess, CutsEveryPieceWhereTheResidualIsAboveTheLimit) {
  StandingTask task;
  const SrbdModel& m = task.formulation.model();
  const Eigen::VectorXd x = WithoutForces(task);
  const std::vector<double> grid = TimeGrid(m.horizon, 0.1);
  const std::vector<double> all = DynamicsExcess(m, x, grid, 9.7, 1.0);
  ASSERT_EQ(all.size(), grid.size() - 1);
  for (size_t k = 0; k < all.size(); ++k) EXPECT_NEAR(all[k], 0.5 * (grid[k] + grid[k + 1]), 1e-12);
  EXPECT_TRUE(DynamicsExcess(m, x, grid, 9.9, 1.0).empty());
}

TEST(DynamicsExcess, RefinesAtAnInnerPointNotTakenYet) {
  StandingTask task;
  const SrbdModel& m = task.formulation.model();
  const Eigen::VectorXd x = WithoutForces(task);
  const std::vector<double> grid = TimeGrid(m.horizon, 0.1);
  // Every mid-point taken: one inner point per interval, inside it and not its mid-point.
  std::vector<double> taken = DynamicsExcess(m, x, grid, 9.7, 1.0);
  ASSERT_EQ(taken.size(), grid.size() - 1);
  const std::vector<double> refined = DynamicsExcess(m, x, grid, 9.7, 1.0, taken);
  ASSERT_EQ(refined.size(), grid.size() - 1);
  for (size_t k = 0; k < refined.size(); ++k) {
    EXPECT_GT(refined[k], grid[k]);
    EXPECT_LT(refined[k], grid[k + 1]);
    EXPECT_GT(std::abs(refined[k] - taken[k]), 1e-3) << k;
  }
  // With the first interval's five inner points all taken, it gets no more.
  for (int j = 1; j <= 5; ++j) taken.push_back(grid[0] + (grid[1] - grid[0]) * j / 6);
  const std::vector<double> rest = DynamicsExcess(m, x, grid, 9.7, 1.0, taken);
  ASSERT_EQ(rest.size(), grid.size() - 2);
  EXPECT_GT(rest.front(), grid[1]);
  // Below the limits nothing is returned, taken or not.
  EXPECT_TRUE(DynamicsExcess(m, x, grid, 9.9, 1.0, taken).empty());
}

}  // namespace
}  // namespace towr
