#pragma once
// One Plan function per formulation; Plan() (planner.cc) dispatches on problem.formulation.
#include <functional>
#include <string>

#include "planner/planner.h"
#include "verify/verify.h"

namespace towr {

/// Throws InputError when the zmp_* task cannot be planned (called by CheckPlannable).
void CheckZmpVertex(const Problem& problem);
void CheckZmpFootholds(const Problem& problem);

/// Solve the resolved task with the formulation (thesis ch. 4 / ch. 3).
PlanResult PlanZmpVertex(const Problem& problem, const ProgressCallback& progress);
PlanResult PlanZmpFootholds(const Problem& problem, const ProgressCallback& progress);

/// Fills result.summary from result.solver, result.verify and result.problem.
void FillSummary(PlanResult& result, int n_variables, int n_constraints);

/// The solver options of the problem's `solver:` block.
SolverOptions SolverOptionsFor(const Problem& problem);

/// SolveNlp, with an unsupported option reported as bad input of the problem's `solver:` block.
/// Appends the run to `solves` (summary.json's `solves`) as `stage`, the label its iterations
/// get in `progress` (IterationInfo::stage); an empty `stage` leaves them unlabelled and is
/// recorded as "solve".
SolverResult SolveTask(Nlp& nlp, const SolverOptions& options, const ProgressCallback& progress,
                       const Problem& problem, const std::string& stage,
                       std::vector<SolveStageSummary>& solves);

/// Completes a plan from result.solver.x: the trajectory at output.sample_dt, the independent
/// check on a 1 ms grid (SPEC §10; `check` if the caller already ran it on this x), sizes and
/// the summary. `sample(x, dt)` samples the formulation's solution.
void FinishPlan(PlanResult& result, const Nlp& nlp, const Terrain& terrain,
                const std::function<Trajectory(const Eigen::VectorXd&, double)>& sample,
                const VerifyReport* check = nullptr);

/// The progress label of check round `round` (0-based; IterationInfo::stage): which checks
/// of `check` failed and what the round adds for each: swing-clearance points (one row
/// each), range-of-motion instants (a foot's box at a time: three rows) and banded dynamics
/// instants (six rows), e.g. "check round 1: penetration 10.8 cm -> 9 clearance points"; a
/// kind that adds nothing is left out.
std::string CheckRoundLabel(int round, const VerifyReport& check, size_t range_of_motion_instants,
                            size_t dynamics_instants, size_t clearance_points);

}  // namespace towr
