#pragma once
// The batch summary: one row per problem, written as summary.csv and summary.md (SPEC §11)
// and read back by `batch --merge` and `--resume`.
#include <optional>
#include <string>
#include <vector>

#include "output/summary.h"

namespace towr {

struct VerifyReport;  // verify/verify.h

/// Batch outcome of a problem that has no summary.json of its own (the `status` column).
/// Problems with a summary.json carry the solver's status name instead.
namespace batch_status {
constexpr const char* kBadInput = "bad_input";            ///< the solve exited 2
constexpr const char* kInternalError = "internal_error";  ///< the solve exited 3
constexpr const char* kTimeout = "timeout";               ///< killed after --timeout
constexpr const char* kKilled = "killed";                 ///< the worker died from a signal
constexpr const char* kNoResult = "no_result";            ///< exited, but no summary.json
constexpr const char* kPending = "pending";               ///< not finished (yet): summary.csv of a running or interrupted batch
}  // namespace batch_status

/// One problem of a batch (one row of summary.csv).
struct BatchRow {
  std::string name;        ///< result directory name, unique within a batch
  std::string problem;     ///< the problem file as given on the command line
  std::string result_dir;  ///< relative to the directory of summary.csv (or absolute)
  std::string formulation;
  std::string robot;
  std::string terrain;
  std::string status;      ///< Ipopt status name, or one of batch_status::*
  std::optional<bool> converged;
  std::optional<int> iterations;
  std::optional<double> solve_time_s;              ///< [s] solver wall time (summary.json)
  std::optional<int> n_variables;
  std::optional<int> n_constraints;
  std::optional<double> max_constraint_violation;  ///< [-]
  std::string verify;      ///< "pass", "FAIL" or "" (no verify block)
  std::optional<int> exit_code;                    ///< of `towr-cli solve`; empty if killed
  std::optional<double> wall_time_s;               ///< [s] worker wall time (batch only)
  std::string note;        ///< the one-line outcome or what went wrong

  /// Converged and passed the independent check (what `solve` exits 0 for).
  bool Ok() const { return converged.value_or(false) && verify == "pass"; }
};

/// summary.csv columns, in order. Reading accepts any order and ignores unknown columns;
/// `name` and `status` are required.
const std::vector<std::string>& BatchColumns();

/// summary.csv text (RFC 4180 quoting where a field holds a comma, quote or line break;
/// booleans as true/false; unknown values as empty fields). Deterministic.
std::string BatchRowsToCsv(const std::vector<BatchRow>& rows);

/// Parses summary.csv text; throws std::runtime_error naming `display_name`, line and column.
std::vector<BatchRow> ParseBatchCsv(const std::string& text, const std::string& display_name);
std::vector<BatchRow> ReadBatchCsv(const std::string& path);

/// summary.md text: a count line and a Markdown table of every row.
std::string BatchRowsToMarkdown(const std::vector<BatchRow>& rows, const std::string& title);

/// "12 problems: 6 ok (converged and verified), 1 converged but failed verify, 3 not
/// converged, 1 timeout, 1 bad input".
std::string BatchCounts(const std::vector<BatchRow>& rows);

/// The row of a solve result directory from its summary.json (converged, status, sizes and the
/// verify verdict). `exit_code` is what `solve` exits for it (0 if ok, else 1).
BatchRow RowFromSummary(const SolveSummary& summary, const VerifyReport* verify);

/// True if `dir` holds a complete result: summary.json (written last by solve) can be read and
/// trajectory.csv, phases.csv and problem.yaml exist.
bool IsCompleteResult(const std::string& dir);

}  // namespace towr
