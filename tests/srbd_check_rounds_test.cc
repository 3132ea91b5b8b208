// Where a plan leaves its range-of-motion box or violates the dynamics between the rows
// (RangeOfMotionExcess, DynamicsExcess): the locations the planner's check rounds add rows at.
#include <gtest/gtest.h>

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

TEST(DynamicsExcess, CutsEveryPieceWhereTheResidualIsAboveTheLimit) {
  StandingTask task;
  const SrbdModel& m = task.formulation.model();
  Eigen::VectorXd x = task.formulation.nlp().InitialGuess();
  // No force at all: the base at rest falls, the linear residual is g in every piece.
  for (const auto& v : task.formulation.nlp().variables())
    if (v.name.rfind("force_", 0) == 0) x.segment(v.offset, v.size()).setZero();
  const std::vector<double> grid = TimeGrid(m.horizon, 0.1);
  const std::vector<double> all = DynamicsExcess(m, x, grid, 9.7, 1.0);
  ASSERT_EQ(all.size(), grid.size() - 1);
  for (size_t k = 0; k < all.size(); ++k) EXPECT_NEAR(all[k], 0.5 * (grid[k] + grid[k + 1]), 1e-12);
  EXPECT_TRUE(DynamicsExcess(m, x, grid, 9.9, 1.0).empty());
}

}  // namespace
}  // namespace towr
