// Formulation zmp_footholds: not implemented yet.
#include "planner/formulation_plans.h"
#include "problem/input_error.h"

namespace towr {

void CheckZmpFootholds(const Problem& problem) {
  throw InputError(problem.source_file, 0, 0, "formulation",
                   "'zmp_footholds' is not implemented yet in this version (only srbd_phase)");
}

PlanResult PlanZmpFootholds(const Problem& problem, const ProgressCallback&) {
  CheckZmpFootholds(problem);
  return {};
}

}  // namespace towr
