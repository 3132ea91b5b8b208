// The srbd_phase initial guess: the base moves with the feet (BaseProgress in srbd_phase.cc).
#include <gtest/gtest.h>

#include "formulations/srbd_phase/srbd_constraints.h"
#include "formulations/srbd_phase/srbd_phase.h"
#include "test_problems.h"

namespace towr {
namespace {

/// HyQ walks 1.2 m in 3 s, standing on all feet for the first and the last 0.5 s and more.
TEST(SrbdPhaseGuess, TheBaseStandsWhileAllFeetStandAndMovesWithThem) {
  Problem p = testing::TestProblem("hyq", TerrainType::kFlat, 2.0, 1.2, "walk", 3, false);
  for (auto& fp : p.gait.phases) {
    fp.durations.front() += 0.5;
    fp.durations.back() += 0.5;
  }
  p.duration += 1.0;
  auto terrain = MakeTerrain(p.terrain);
  SrbdPhaseFormulation f(p, *terrain, p.gait.phases, SrbdPhaseFormulation::Options{});
  const SrbdModel& m = f.model();
  const Eigen::VectorXd x = f.nlp().InitialGuess();
  // The first lift-off and the last touchdown of any foot.
  double first_lift = p.duration, last_touch = 0;
  for (const FootPhases& fp : m.schedule) {
    first_lift = std::min(first_lift, fp.durations.front());
    last_touch = std::max(last_touch, p.duration - fp.durations.back());
  }
  ASSERT_GE(first_lift, 0.6);
  ASSERT_LE(last_touch, p.duration - 0.6);
  const int nn = m.base_lin.num_nodes();
  const double dt = p.duration / (nn - 1);
  double prev = 0;
  for (int n = 0; n < nn; ++n) {
    const double t = n * dt, bx = x[m.base_lin.nodes()[n].pos_var];
    // 0.1 s: the progress' smoothing window.
    if (t <= first_lift - 0.1) {
      EXPECT_NEAR(bx, 0.0, 1e-3) << "t = " << t;
    }
    if (t >= last_touch + 0.1) {
      EXPECT_NEAR(bx, 1.2, 1e-3) << "t = " << t;
    }
    EXPECT_GE(bx, prev - 1e-12) << "t = " << t;
    prev = bx;
  }
  // With the base at the mean speed from t = 0 the feet that stand first are left 15 cm
  // outside their boxes.
  double excess = 0;
  RangeOfMotionExcess(m, x, 0.005, 0.01, &excess);
  EXPECT_LT(excess, 0.05);
}

/// A horizon far shorter than the progress' smoothing window (0.1 s) still gives a finite
/// guess from the start to the goal (the window's sample count must not overflow).
TEST(SrbdPhaseGuess, AVeryShortHorizonGivesAFiniteGuess) {
  Problem p = testing::TestProblem("biped", TerrainType::kFlat, 1.0, 0.5, "walk", 2, false);
  const double scale = 1e-12;
  for (auto& fp : p.gait.phases)
    for (double& d : fp.durations) d *= scale;
  p.duration *= scale;
  auto terrain = MakeTerrain(p.terrain);
  SrbdPhaseFormulation f(p, *terrain, p.gait.phases, SrbdPhaseFormulation::Options{});
  const SrbdModel& m = f.model();
  const Eigen::VectorXd x = f.nlp().InitialGuess();
  ASSERT_TRUE(x.allFinite());
  for (const auto& node : m.base_lin.nodes()) {
    EXPECT_GE(x[node.pos_var], -1e-9);
    EXPECT_LE(x[node.pos_var], 0.5 + 1e-9);
  }
}

}  // namespace
}  // namespace towr
