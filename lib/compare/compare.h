#pragma once
// Golden-file comparison of two result directories (SPEC §11): trajectory.csv and phases.csv
// cell by cell with per-column tolerances, and the fields of summary.json that describe the
// outcome (status, converged, sizes, verify verdict, iterations within a margin, objective).
// Timings and version strings are never compared.
#include <string>
#include <vector>

namespace towr {

/// A value v matches its golden g when |v - g| <= atol + rtol * |g| (NaN matches only NaN).
struct Tolerance {
  double atol = 0;  ///< [unit of the column]
  double rtol = 0;  ///< [-]
};

/// The tolerance of every column whose name matches `pattern` ('*' any run of characters,
/// '?' one character, e.g. "*_f?" for the foot forces).
struct ColumnTolerance {
  std::string pattern;
  Tolerance tol;
};

struct CompareOptions {
  /// trajectory.csv and phases.csv columns; the first matching pattern wins. A column that
  /// matches none must be equal. Default: DefaultColumnTolerances().
  std::vector<ColumnTolerance> columns;
  /// summary.json: iterations match when |it - golden| <= max(iterations_abs,
  /// iterations_rel * golden).
  int iterations_abs = 3;
  double iterations_rel = 0.10;
  Tolerance objective{1e-6, 1e-2};
  int max_reported = 10;  ///< cell differences listed in the report (all are counted)

  CompareOptions();
};

/// The default tolerances, documented in docs/batch-and-golden.md: 2 mm / 2 mrad on positions
/// and angles, 1 cm/s and 0.01 rad/s on velocities, accelerations 0.05 + 2 %, forces 1 N + 1 %,
/// contact flags and phase structure exact, phase times 1 ms.
std::vector<ColumnTolerance> DefaultColumnTolerances();

/// '*' and '?' glob match of a whole name.
bool GlobMatch(const std::string& pattern, const std::string& name);

/// The tolerance of `column` (first match in `columns`), or {0, 0}.
Tolerance ToleranceFor(const std::vector<ColumnTolerance>& columns, const std::string& column);

/// Parses "PATTERN=ATOL" or "PATTERN=ATOL,RTOL" (the --tol option). Throws
/// std::invalid_argument with what is expected.
ColumnTolerance ParseColumnTolerance(const std::string& text);

/// One value outside its tolerance.
struct CellDifference {
  std::string file;    ///< "trajectory.csv" or "phases.csv"
  int line = 0;        ///< 1-based line in the result file (header is line 1)
  std::string row;     ///< "t = 0.55" or "LF phase 2"
  std::string column;
  std::string value;   ///< as written in the result
  std::string golden;  ///< as written in the golden
  double abs_diff = 0;
  double allowed = 0;
};

/// Per column: how many values differ and the largest difference.
struct ColumnDifference {
  std::string file;
  std::string column;
  int count = 0;
  double max_abs_diff = 0;
  int max_line = 0;
  double allowed_at_max = 0;
};

struct CompareReport {
  std::vector<std::string> mismatches;       ///< structure and summary.json differences
  std::vector<CellDifference> first_cells;   ///< the first CompareOptions::max_reported
  std::vector<ColumnDifference> columns;     ///< every column with a difference, file order
  int n_cell_differences = 0;
  int trajectory_rows = 0, trajectory_columns = 0, phase_rows = 0;

  bool Same() const { return mismatches.empty() && n_cell_differences == 0; }
};

/// Compares result directory `dir` with `golden_dir`. Both need trajectory.csv, phases.csv
/// and summary.json. Throws towr::InputError (exit 2) for a missing directory or file and for
/// a file that cannot be parsed; every difference, including a different header or row count,
/// goes into the report instead.
CompareReport CompareResultDirs(const std::string& dir, const std::string& golden_dir,
                                const CompareOptions& options = CompareOptions());

/// The one-line verdict: "SAME: ..." or "DIFFERENT: ..." with the counts.
std::string CompareVerdict(const CompareReport& report, const std::string& dir,
                           const std::string& golden_dir);

}  // namespace towr
