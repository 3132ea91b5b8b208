#pragma once
#include <functional>
#include <string>
#include <string_view>

#include <Eigen/Dense>

#include "nlp/nlp.h"

namespace towr {

/// Options passed to the NLP solver (mirrors the problem's `solver:` block).
struct SolverOptions {
  int max_iter = 3000;
  double max_cpu_time = 60.0;   ///< [s]
  double tol = 1e-4;
  double constr_viol_tol = 1e-4;
  std::string hessian = "limited-memory";
  std::string linear_solver = "mumps";
  int print_level = 0;          ///< Ipopt's own console output (0 = none)
  /// An NLP without cost terms is a feasibility problem: every point that satisfies its
  /// constraints and bounds is optimal (the KKT conditions hold with zero multipliers), but
  /// Ipopt goes on until its multipliers meet `tol` too, which at some feasible points it
  /// never does. If > 0, such a solve also ends, as Solved_To_Acceptable_Level (Ipopt's
  /// "acceptable" termination), after this many consecutive iterates whose constraint
  /// violation (unscaled) is at most constr_viol_tol, whatever their multipliers; and, as
  /// Ipopt does with acceptable points, at the last such iterate when its line search would
  /// have to enter the restoration phase or that phase fails. Ignored for an NLP with costs.
  int feasible_iterations = 0;
  /// Ipopt's adaptive barrier strategy without its fall-back to the monotone (Fiacco-McCormick)
  /// mode (`adaptive_mu_globalization never-monotone-mode`). In the monotone mode the barrier
  /// parameter only falls once the barrier problem's KKT error, dual infeasibility included,
  /// is below a multiple of it; a feasibility problem whose multipliers have grown can stay
  /// there for hundreds of iterations (docs/formulation-srbd-phase.md, "Barrier strategy").
  /// Only the adaptive strategy has this option; Ipopt runs it by default with the
  /// limited-memory Hessian, the only one available (an options file that sets
  /// `mu_strategy monotone` makes this a no-op).
  bool never_monotone_mu = false;
  /// If > 0: a solve whose constraint violation (IterationInfo::constraint_violation, Ipopt's
  /// internally scaled inf_pr, not the unscaled violation above) has not once come down to
  /// give_up_violation by this iteration ends there, with status kStatusGivenUp (not
  /// converged). For a try that has a second way to go when it fails.
  int give_up_iteration = 0;
  double give_up_violation = 0;
  /// If > 0: the same rule also ends the solve once it has used this much CPU time [s]
  /// (whichever of the two comes first; user + system time of the process, as
  /// SolverResult::cpu_time_s), so that the second way still has time left when the
  /// iterations of the first are slow.
  double give_up_cpu_time = 0;
};

/// One line of progress, reported after every solver iteration.
struct IterationInfo {
  int iteration = 0;
  double objective = 0;
  double constraint_violation = 0;  ///< [-] Ipopt's inf_pr
  double elapsed_s = 0;             ///< [s] wall time since the start of the solve
  /// Which solve of a staged plan this iteration belongs to, e.g. "stage 1: real terrain,
  /// without swing clearance" (set by the planner, empty for a single solve). The part
  /// before the first ':' is a short name ("stage 1", "check round 2"). A view of the
  /// planner's label, valid during the callback only (copy it to keep it).
  std::string_view stage;
};

struct SolverResult {
  std::string status;       ///< solver's status name, e.g. "Solve_Succeeded"
  bool converged = false;   ///< an optimal (or acceptable) point was found
  int iterations = 0;
  double objective = 0;
  double solve_time_s = 0;  ///< [s] wall time inside the solver
  double cpu_time_s = 0;    ///< [s] CPU time of this process inside the solver (the budget
                            ///< that solver.max_cpu_time limits, as Ipopt's max_cpu_time)
  double max_violation = 0; ///< largest constraint/bound violation at x
  double eval_time_s = 0;   ///< [s] time spent in our function/Jacobian callbacks
  Eigen::VectorXd x;
};

using ProgressCallback = std::function<void(const IterationInfo&)>;

/// Solves the NLP with Ipopt (the only file that includes Ipopt is solver_ipopt.cc).
/// Throws std::invalid_argument for unsupported options. The first call sets glibc's allocator,
/// for the whole process, to serve every block from the heap and never to return freed memory
/// to the system, so that MUMPS' per-factorization workspace is reused instead of mapped and
/// zeroed anew each iteration (docs/formulation-srbd-phase.md, "Linear solver").
SolverResult SolveNlp(Nlp& nlp, const SolverOptions& options, const ProgressCallback& progress);

/// Asks the running SolveNlp (and any later one, until ClearSolverStop) to stop at its next
/// iteration; it then returns the current iterate with status kStatusInterrupted. Only sets a
/// flag, so it may be called from a signal handler (async-signal-safe).
void RequestSolverStop();
bool SolverStopRequested();
void ClearSolverStop();

/// SolverResult::status of a solve stopped by RequestSolverStop (SIGINT/SIGTERM in the CLI).
constexpr const char* kStatusInterrupted = "interrupted";
/// Status of a solve ended by SolverOptions::give_up_iteration.
constexpr const char* kStatusGivenUp = "Given_Up_Infeasible";

/// "3.11.9" or similar.
std::string SolverVersion();

}  // namespace towr
