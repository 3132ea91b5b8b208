#pragma once
// One Plan function per formulation; Plan() (planner.cc) dispatches on problem.formulation.
#include "planner/planner.h"

namespace towr {

/// Throws InputError when the zmp_* task cannot be planned (called by CheckPlannable).
void CheckZmpVertex(const Problem& problem);
void CheckZmpFootholds(const Problem& problem);

/// Solve the resolved task with the formulation (thesis ch. 4 / ch. 3).
PlanResult PlanZmpVertex(const Problem& problem, const ProgressCallback& progress);
PlanResult PlanZmpFootholds(const Problem& problem, const ProgressCallback& progress);

/// Fills result.summary from result.solver, result.verify and result.problem.
void FillSummary(PlanResult& result, int n_variables, int n_constraints);

}  // namespace towr
