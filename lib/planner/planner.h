#pragma once
#include <string>

#include "nlp/solver.h"
#include "output/summary.h"
#include "output/trajectory.h"
#include "problem/problem.h"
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
