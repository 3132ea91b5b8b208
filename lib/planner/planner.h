#pragma once
#include <string>

#include "nlp/solver.h"
#include "output/summary.h"
#include "output/trajectory.h"
#include "problem/problem.h"
#include "terrain/terrain.h"
#include "verify/verify.h"

namespace towr {

/// Everything a solve produces.
struct PlanResult {
  Problem problem;          ///< the resolved problem (nominal values replaced)
  SolverResult solver;
  SolveSummary summary;
  Trajectory trajectory;    ///< sampled at output.sample_dt
  VerifyReport verify;      ///< independent check on a 1 ms grid
  int n_jacobian_nonzeros = 0;
  /// What the planner chose that the problem did not say (e.g. the gait.fallback_pattern it
  /// planned from); appended to summary.message.
  std::string planner_note;
};

/// [s] With optimize_timing, stage 2 and the check rounds that start from a converged
/// stage-1 plan keep each switch time within this of where stage 1 put it: half of
/// gait.switch_time_window, but no less than 0.25 s (nor more than the window itself), so
/// the default 0.5 s gives 0.25 s and a window of 0.25 s or less is kept whole. A final
/// switch is then at most window + LaterSwitchTimeWindow(window) from the initial gait.
double LaterSwitchTimeWindow(double window);

/// Whether `terrain` has no edge over the task's box (the xy box of start, goal and feet that
/// stage 0 smooths): sampled on that box's grid (1 cm, coarser for large tasks), no two
/// neighbouring samples along x or y differ by more than `max_slope` times the spacing
/// (FootholdRegions' edges), the rule by which the slope-limited swing envelope finds its
/// edges. True for planes, slopes,
/// hills and smooth height maps; false at the public terrains' steps, risers, rims and walls.
/// A step lower than `max_slope` cells, or a feature narrower than one, is not seen.
bool EdgeFree(const Problem& problem, const Terrain& terrain, double max_slope);

/// Checks what Plan() would reject before solving: the formulation must be implemented and
/// the terrain buildable; the gait must resolve. Throws InputError otherwise.
void CheckPlannable(const Problem& problem);

/// Resolves, transcribes and solves a problem, then samples and verifies the plan.
/// Throws InputError for a task that cannot be set up (e.g. unsupported formulation or
/// solver option) and std::runtime_error for internal failures. A solve that does not
/// converge is a normal result (summary.converged = false).
PlanResult Plan(const Problem& problem, const ProgressCallback& progress = nullptr);

/// Verification of a stored plan: thresholds from VerifyLimits, problem already resolved.
VerifyReport VerifyPlan(const Problem& problem, const Trajectory& trajectory);

}  // namespace towr
