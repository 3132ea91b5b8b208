// towr-cli compare DIR GOLDEN_DIR [--atol A] [--rtol R] [--tol PATTERN=ATOL[,RTOL] ...]
// Golden-file comparison (lib/compare): prints the first differing values, the columns that
// differ and a one-line verdict. Exit 0 same, 1 different, 2 bad input.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.h"
#include "compare/compare.h"

namespace towr::app {

namespace {

struct CompareCliOptions {
  std::string dir;
  std::string golden;
  std::optional<double> atol;
  std::optional<double> rtol;
  std::vector<std::string> tols;
  std::optional<int> iterations_margin;
  int max_reported = 10;
  bool quiet = false;
};

std::string G(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.4g", v);
  return buf;
}

void PrintReport(std::ostream& out, const CompareReport& r) {
  for (const std::string& m : r.mismatches) out << "  " << m << "\n";
  if (!r.first_cells.empty()) {
    out << "first differing values (" << r.first_cells.size() << " of " << r.n_cell_differences
        << "):\n";
    for (const CellDifference& c : r.first_cells) {
      out << "  " << c.file << " line " << c.line << " (" << c.row << "), " << c.column << ": "
          << c.value << ", golden " << c.golden << ", |diff| " << G(c.abs_diff) << " > allowed "
          << G(c.allowed) << "\n";
    }
  }
  if (!r.columns.empty()) {
    out << "columns outside tolerance:\n";
    for (const ColumnDifference& c : r.columns) {
      out << "  " << c.file << " " << c.column << ": " << c.count << " value"
          << (c.count == 1 ? "" : "s") << ", max |diff| " << G(c.max_abs_diff) << " at line "
          << c.max_line << " (allowed " << G(c.allowed_at_max) << ")\n";
    }
  }
}

}  // namespace

Command AddCompareCommand(CLI::App& parent) {
  auto opt = std::make_shared<CompareCliOptions>();
  CLI::App* sub = parent.add_subcommand(
      "compare", "Compare a result directory with a golden directory (tolerances per column)");
  sub->add_option("DIR", opt->dir, "Result directory")->required();
  sub->add_option("GOLDEN_DIR", opt->golden, "Golden result directory")->required();
  sub->add_option("--atol", opt->atol,
                  "Absolute tolerance for every non-exact column (replaces the defaults)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--rtol", opt->rtol,
                  "Relative tolerance for every non-exact column (replaces the defaults)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--tol", opt->tols,
                  "Tolerance of the columns matching PATTERN ('*', '?'), e.g. 'base_z=1e-3' or "
                  "'*_f?=2,0.01'; wins over --atol/--rtol and the defaults (repeatable)")
      ->type_name("PATTERN=ATOL[,RTOL]")
      ->allow_extra_args(false);
  sub->add_option("--iterations-margin", opt->iterations_margin,
                  "Allowed difference in solver iterations (default max(3, 10% of the golden))")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--max-diffs", opt->max_reported, "Differing values to list (default 10)")
      ->check(CLI::NonNegativeNumber);
  sub->add_flag("-q,--quiet", opt->quiet, "Print only the verdict line");
  sub->footer(
      "Compares trajectory.csv and phases.csv value by value (|v - golden| <= atol + rtol *\n"
      "|golden|) and summary.json's status, converged, sizes, verify verdict, iterations and\n"
      "objective; timings and versions are ignored. Default tolerances: docs/batch-and-golden.md.\n"
      "Exit 0: same within tolerance; 1: different; 2: missing or malformed files.");

  return {sub, [opt] {
            CompareOptions options;
            for (ColumnTolerance& c : options.columns) {
              const bool exact = c.tol.atol == 0 && c.tol.rtol == 0;
              if (exact || c.pattern == "t") continue;
              if (opt->atol) c.tol.atol = *opt->atol;
              if (opt->rtol) c.tol.rtol = *opt->rtol;
            }
            std::vector<ColumnTolerance> user;
            for (const std::string& t : opt->tols) {
              try {
                user.push_back(ParseColumnTolerance(t));
              } catch (const std::invalid_argument& e) {
                return BadInput(std::string("--tol: ") + e.what());
              }
            }
            options.columns.insert(options.columns.begin(), user.begin(), user.end());
            if (opt->iterations_margin) {
              options.iterations_abs = *opt->iterations_margin;
              options.iterations_rel = 0;
            }
            options.max_reported = opt->max_reported;
            const CompareReport report = CompareResultDirs(opt->dir, opt->golden, options);
            if (!opt->quiet) PrintReport(std::cout, report);
            std::cout << CompareVerdict(report, opt->dir, opt->golden) << "\n";
            std::cout.flush();
            return report.Same() ? kExitOk : kExitFailed;
          }};
}

}  // namespace towr::app
