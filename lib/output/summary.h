#pragma once
#include <string>
#include <vector>

namespace towr {

/// One solver run of a plan (srbd_phase plans in stages: docs/formulation-srbd-phase.md,
/// "Staged solve"); the runs' iterations add up to SolveSummary::iterations and their times
/// to its solve_time_s.
struct SolveStageSummary {
  std::string stage;                     ///< the label `solve -v` prints, e.g. "stage 1: ..."
  std::string status;                    ///< this run's status (as SolveSummary::status)
  int iterations = 0;                    ///< [-] its iterations
  double solve_time_s = 0;               ///< [s] its wall time inside the solver
  int n_constraints = 0;                 ///< [-] its NLP's constraint rows
  int n_jacobian_nonzeros = 0;           ///< [-] its NLP's Jacobian structure entries
};

/// What a solve reports about itself (the top level of summary.json, SPEC §8).
/// Filled by the caller (the solve pipeline); written by SummaryToJson (output/writers.h).
struct SolveSummary {
  std::string status;                    ///< Ipopt's status name, e.g. "Solve_Succeeded", or
                                         ///< towr-cli's "interrupted" / "Given_Up_Infeasible"
  bool converged = false;                ///< the solver reached its tolerance
  int iterations = 0;                    ///< [-] solver iterations
  double objective = 0;                  ///< [-] final cost value
  double solve_time_s = 0;               ///< [s] wall time of the solve
  int n_variables = 0;                   ///< [-] NLP decision variables
  int n_constraints = 0;                 ///< [-] NLP constraint rows
  double max_constraint_violation = 0;   ///< [-] max |g - bounds| at the solution
  int n_jacobian_nonzeros = 0;           ///< [-] constraint Jacobian structure entries
  double eval_time_s = 0;                ///< [s] of solve_time_s spent in our function/Jacobian evaluations
  std::string formulation;               ///< e.g. "srbd_phase"
  std::string robot;                     ///< robot name
  std::string terrain;                   ///< terrain type name
  std::string towr_cli_version;          ///< project(VERSION)
  std::string ipopt_version;             ///< e.g. "3.11.9"
  std::string message;                   ///< human-readable one-line outcome
  std::vector<SolveStageSummary> solves; ///< every solver run, in order
};

}  // namespace towr
