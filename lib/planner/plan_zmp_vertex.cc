// Formulation zmp_vertex: not implemented yet.
#include "planner/formulation_plans.h"
#include "problem/input_error.h"

namespace towr {

void CheckZmpVertex(const Problem& problem) {
  throw InputError(problem.source_file, 0, 0, "formulation",
                   "'zmp_vertex' is not implemented yet in this version (only srbd_phase)");
}

PlanResult PlanZmpVertex(const Problem& problem, const ProgressCallback&) {
  CheckZmpVertex(problem);
  return {};
}

}  // namespace towr
