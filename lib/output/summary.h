#pragma once
#include <string>

namespace towr {

/// What a solve reports about itself (the top level of summary.json, SPEC §8).
/// Filled by the caller (the solve pipeline); written by SummaryToJson (output/writers.h).
struct SolveSummary {
  std::string status;                    ///< Ipopt's status name, e.g. "Solve_Succeeded"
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
};

}  // namespace towr
