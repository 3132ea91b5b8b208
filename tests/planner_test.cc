// The srbd_phase planner's staging (lib/planner/planner.cc), end to end on a public problem.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "output/trajectory.h"
#include "planner/planner.h"
#include "problem/problem.h"
#include "problem/problem_loader.h"

namespace towr {
namespace {

const std::string kProblems = std::string(TOWR_SOURCE_DIR) + "/problems/";

/// The largest distance of a phase switch of the plan from its time in the initial gait.
double LargestSwitchMove(const PlanResult& r) {
  const ContactSchedule initial = ResolveSchedule(r.problem);
  double most = 0;
  for (const PhaseRecord& phase : r.trajectory.phases) {
    if (phase.index == 0) continue;
    const std::vector<double>& d = initial.at(phase.foot).durations;
    double t0 = 0;
    for (int k = 0; k < phase.index; ++k) t0 += d.at(k);
    most = std::max(most, std::abs(phase.t_start - t0));
  }
  return most;
}

// Stage 2 and the check rounds centre each switch time's window on where stage 1 put it
// (docs/formulation-srbd-phase.md, "Staged solve"): a switch may end up to twice
// gait.switch_time_window from the initial gait. On the gait's own windows none could be
// more than one window away. anymal_gap with a 0.05 s window (session 13: 47 iterations; its
// largest move is 0.062 s; with 0.1 s it now moves 0.069 s at most) shows the difference;
// with the later stages built on the initial schedule this fails.
TEST(PlanSrbdPhase, LaterStagesCentreTheSwitchWindowsOnStageOnesTiming) {
  const double window = 0.05;
  const Problem p = LoadProblem(kProblems + "anymal_gap.yaml",
                                {"gait.switch_time_window=" + std::to_string(window)});
  const PlanResult r = Plan(p);
  ASSERT_TRUE(r.summary.converged) << r.summary.message;
  EXPECT_TRUE(r.verify.passed) << r.summary.message;
  const double most = LargestSwitchMove(r);
  EXPECT_GT(most, window + 1e-3);
  EXPECT_LE(most, 2 * window + 1e-6);
}

}  // namespace
}  // namespace towr
