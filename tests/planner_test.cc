// The srbd_phase planner's staging (lib/planner/planner.cc), end to end on a public problem.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "formulations/srbd_phase/srbd_phase.h"
#include "output/trajectory.h"
#include "planner/formulation_plans.h"
#include "planner/planner.h"
#include "problem/problem.h"
#include "problem/problem_loader.h"
#include "terrain/terrain.h"
#include "test_problems.h"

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
// (docs/formulation-srbd-phase.md, "Staged solve"): a switch may end up to window +
// LaterSwitchTimeWindow(window) from the initial gait (twice a window of 0.25 s or less).
// On the gait's own windows none could be more than one window away. anymal_gap with a
// 0.05 s window shows the difference (session 18: 48 iterations, largest move 0.056 s);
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
  EXPECT_LE(most, window + LaterSwitchTimeWindow(window) + 1e-6);
}

// The planner builds stage 2 with the narrower window: anymal_gap (default 0.5 s window,
// ends in stage 2) reports the Jacobian of a formulation with the later window on its
// timing, not that of the whole window (session 18: 144.0k against 171.1k entries). Both
// are built here on the final plan's timing, which is near stage 1's.
TEST(PlanSrbdPhase, StageTwoIsBuiltWithTheLaterWindow) {
  const Problem p = LoadProblem(kProblems + "anymal_gap.yaml");
  const PlanResult r = Plan(p);
  ASSERT_TRUE(r.summary.converged) << r.summary.message;
  const auto terrain = MakeTerrain(r.problem.terrain);
  SrbdPhaseFormulation::Options whole, later;
  // The plan's timing (every solve of the plan has the same variables).
  const ContactSchedule timing =
      SrbdPhaseFormulation(r.problem, *terrain, ResolveSchedule(r.problem), whole)
          .Schedule(r.solver.x);
  later.switch_time_window = LaterSwitchTimeWindow(p.gait.switch_time_window);
  ASSERT_LT(*later.switch_time_window, p.gait.switch_time_window);
  const int n_whole = SrbdPhaseFormulation(r.problem, *terrain, timing, whole)
                          .nlp().n_jacobian_nonzeros();
  const int n_later = SrbdPhaseFormulation(r.problem, *terrain, timing, later)
                          .nlp().n_jacobian_nonzeros();
  EXPECT_LT(n_later, 0.95 * n_whole);
  EXPECT_NEAR(r.n_jacobian_nonzeros, n_later, 0.02 * n_later);
}

// The later stages' window: half of a wide one, at least 0.25 s, never more than the
// problem's own.
TEST(PlanSrbdPhase, LaterSwitchTimeWindowIsHalfOfAWideWindow) {
  EXPECT_DOUBLE_EQ(LaterSwitchTimeWindow(0.5), 0.25);
  EXPECT_DOUBLE_EQ(LaterSwitchTimeWindow(1.0), 0.5);
  EXPECT_DOUBLE_EQ(LaterSwitchTimeWindow(0.4), 0.25);
  EXPECT_DOUBLE_EQ(LaterSwitchTimeWindow(0.25), 0.25);
  EXPECT_DOUBLE_EQ(LaterSwitchTimeWindow(0.05), 0.05);
}

// Every iteration reported to the progress callback names the solve of the staged plan it
// belongs to (IterationInfo::stage; `solve -v` prints a line at each change), each from
// iteration 0, and their last iterations add up to the summary's count. The monoped across
// the chimney (edges: the wall starts with a step): stage 0 (smoothed terrain), stage 1
// without and stage 2 with the clearance rows, once each, in this order. The ledge height
// map (no face steeper than the swing envelope's slope): stage 0, then stage 1 with the
// clearance rows, and no stage 2 (its fixed-timing plan solves the full problem).
std::vector<std::pair<std::string, int>> Solves(const std::string& problem) {
  const Problem p = LoadProblem(kProblems + problem);
  std::vector<std::pair<std::string, int>> solves;  // label, last iteration
  const PlanResult r = Plan(p, [&](const IterationInfo& info) {
    if (solves.empty() || solves.back().first != info.stage) {
      EXPECT_EQ(info.iteration, 0) << info.stage;
      solves.emplace_back(info.stage, info.iteration);
    }
    solves.back().second = info.iteration;
  });
  EXPECT_TRUE(r.summary.converged) << r.summary.message;
  int sum = 0;
  for (const auto& s : solves) sum += s.second;
  EXPECT_EQ(sum, r.summary.iterations);
  // summary.json's `solves` lists the same runs, with their own counts, times and sizes.
  EXPECT_EQ(r.summary.solves.size(), solves.size());
  double time = 0;
  for (size_t k = 0; k < std::min(solves.size(), r.summary.solves.size()); ++k) {
    const SolveStageSummary& run = r.summary.solves[k];
    EXPECT_EQ(run.stage, solves[k].first);
    EXPECT_EQ(run.iterations, solves[k].second) << run.stage;
    EXPECT_GT(run.solve_time_s, 0.0) << run.stage;
    EXPECT_GT(run.n_constraints, 0) << run.stage;
    EXPECT_GT(run.n_jacobian_nonzeros, run.n_constraints) << run.stage;
    time += run.solve_time_s;
  }
  EXPECT_NEAR(time, r.summary.solve_time_s, 1e-9 * (1.0 + time));
  return solves;
}

TEST(PlanSrbdPhase, ProgressNamesTheStageOfEveryIteration) {
  const auto edges = Solves("hopper_chimney.yaml");
  ASSERT_EQ(edges.size(), 3u);
  EXPECT_EQ(edges[0].first, "stage 0: smoothed terrain, gait 'hop'");
  EXPECT_EQ(edges[1].first, "stage 1: real terrain, without swing clearance");
  EXPECT_EQ(edges[2].first, "stage 2: with swing clearance");
  const auto smooth = Solves("heightmap_ledge.yaml");
  ASSERT_EQ(smooth.size(), 2u);
  EXPECT_EQ(smooth[0].first, "stage 0: smoothed terrain, gait 'walk'");
  EXPECT_EQ(smooth[1].first, "stage 1: real terrain, with swing clearance (no edges)");
}

// What counts as a terrain without edges (stage 1 with the clearance rows): planes, the
// slope (0.7) and a height map of hills; not the block's riser, the stairs, the gap's rims
// or the chimney's walls, which start with a step.
TEST(PlanSrbdPhase, EdgeFreeTerrains) {
  auto edge_free = [](TerrainType t) {
    const Problem p = testing::TestProblem("hyq", t, 2.0, 1.5, "walk", 3, false);
    return EdgeFree(p, *MakeTerrain(p.terrain), 5.0);
  };
  EXPECT_TRUE(edge_free(TerrainType::kFlat));
  EXPECT_TRUE(edge_free(TerrainType::kSlope));
  for (TerrainType t : {TerrainType::kBlock, TerrainType::kStairs, TerrainType::kGap,
                        TerrainType::kChimney, TerrainType::kChimneyLR})
    EXPECT_FALSE(edge_free(t)) << TerrainTypeName(t);
  const Problem hills = LoadProblem(kProblems + "heightmap_hills.yaml");
  EXPECT_TRUE(EdgeFree(hills, *MakeTerrain(hills.terrain), 5.0));
  // The slope is steeper than a limit of 0.5.
  const Problem slope = testing::TestProblem("hyq", TerrainType::kSlope, 2.0, 1.5, "walk", 3, false);
  EXPECT_FALSE(EdgeFree(slope, *MakeTerrain(slope.terrain), 0.5));
}

// On flat ground every stage keeps the swings above it through the Bezier control points of
// their pieces (SrbdPhaseFormulation::Options::swing_clearance_hull), so a stage-1 plan
// cannot dip between clearance samples and need a stage 2 for it: anymal_flat to TOWR's
// x = 2.0 with its fixed timing took 12 + 5 iterations in two solves with the samples
// (the stage-1 plan 0.2 mm below the ground), now one (12); no foot is below the ground on
// the check's 1 ms grid (beyond the solver's tolerance).
TEST(PlanSrbdPhase, FlatGroundIsPlannedInOneSolveWithSwingsAboveItEverywhere) {
  const Problem p = LoadProblem(kProblems + "anymal_flat.yaml", {"goal.base.pos=[2.0,0,nominal]"});
  std::vector<std::string> solves;
  const PlanResult r = Plan(p, [&](const IterationInfo& info) {
    if (solves.empty() || solves.back() != info.stage) solves.emplace_back(info.stage);
  });
  ASSERT_TRUE(r.summary.converged) << r.summary.message;
  EXPECT_TRUE(r.verify.passed) << r.summary.message;
  ASSERT_EQ(solves.size(), 1u);
  EXPECT_EQ(solves[0], "stage 1: flat terrain, swings above it everywhere");
  EXPECT_LE(r.verify.max_penetration, 1e-6);
}

TEST(PlanSrbdPhase, CheckRoundLabelSaysWhatFailedAndWhatIsAdded) {
  VerifyReport check;
  check.max_penetration = 0.108;
  check.max_range_of_motion_violation = 0.0504;
  check.lin_residual_rms = 0.48;
  check.ang_residual_rms = 3.004;
  // Arguments: range-of-motion instants, dynamics instants, clearance points.
  EXPECT_EQ(CheckRoundLabel(0, check, 0, 0, 9),
            "check round 1: penetration 10.8 cm -> 9 clearance points");
  EXPECT_EQ(CheckRoundLabel(1, check, 11, 0, 4),
            "check round 2: penetration 10.8 cm -> 4 clearance points; range of motion 5.0 cm "
            "out -> 11 box instants");
  EXPECT_EQ(CheckRoundLabel(3, check, 0, 17, 0),
            "check round 4: dynamics residual RMS 0.480 m/s^2, 3.004 rad/s^2 -> 17 band "
            "instants");
}

}  // namespace
}  // namespace towr
