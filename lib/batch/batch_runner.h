#pragma once
// Batch solving (SPEC §11): many problems, N worker processes, one result directory each.
//
// Every problem is solved by its own process, `<executable> solve PROBLEM -o DIR/<name>
// --no-render [--set ...]` (posix_spawn; the workers share nothing, in particular no Ipopt
// state), with stdout and stderr in DIR/<name>/solve.log. A worker that fails, crashes or
// is killed only marks its own row; the others go on. The rows come from each result's
// summary.json (written last by `solve`), or say what happened when there is none.
#include <functional>
#include <string>
#include <vector>

#include "batch/summary_table.h"

namespace towr {

struct BatchOptions {
  std::string executable;              ///< the towr-cli binary the workers run
  std::string output_dir = "results/batch";
  int jobs = 1;                        ///< [-] worker processes at a time, >= 1
  double timeout_s = 0;                ///< [s] wall time per problem, 0 = none (SIGTERM, then SIGKILL after 5 s)
  bool resume = false;                 ///< keep complete results (IsCompleteResult) instead of re-solving
  std::vector<std::string> overrides;  ///< --set key=value, passed to every solve
};

/// What the runner reports while it works (for a progress line).
struct BatchEvent {
  enum class Kind {
    kStarted,   ///< a worker was started for `row`
    kFinished,  ///< `row` is final (solved, failed, or kept by --resume)
    kTick,      ///< about once a second while workers run
  };
  Kind kind = Kind::kTick;
  const BatchRow* row = nullptr;       ///< kStarted, kFinished
  bool resumed = false;                ///< kFinished: kept from an earlier run
  int done = 0;                        ///< rows final so far
  int total = 0;
  std::vector<std::string> running;    ///< names being solved now
  double elapsed_s = 0;                ///< [s] since the batch started
};

using BatchCallback = std::function<void(const BatchEvent&)>;

/// Names of the result directories: each problem's `name` (or the file stem if the file cannot
/// be loaded), made unique by appending "_2", "_3", ... in command-line order.
std::vector<std::string> BatchNames(const std::vector<std::string>& problem_paths,
                                    const std::vector<std::string>& overrides);

/// Solves every problem and writes output_dir/summary.csv and summary.md (atomically), also
/// after every finished problem (rows not finished yet say "pending"), so that a long batch
/// can be watched and an interrupted one leaves its table.
/// Rows are in the order of `problem_paths`. A problem that cannot be loaded gets a bad_input
/// row without a worker. Throws std::invalid_argument for bad options (jobs < 1, no executable)
/// and std::runtime_error if the output directory cannot be created or written.
std::vector<BatchRow> RunBatch(const std::vector<std::string>& problem_paths,
                               const BatchOptions& options, const BatchCallback& on_event = nullptr);

/// Rows for `batch --merge`: for each input, in order,
///  - a directory with summary.csv: its rows (result_dir made relative to `output_dir`);
///  - a solve result directory (summary.json or problem.yaml or solve.log): one row;
///  - else a directory whose subdirectories are solve result directories: one row per
///    subdirectory in name order (a subdirectory without summary.json gives a no_result row).
/// Throws std::runtime_error naming the input that is none of these or cannot be read.
std::vector<BatchRow> MergeBatchInputs(const std::vector<std::string>& inputs,
                                       const std::string& output_dir);

/// Writes summary.csv and summary.md into `dir` (created if missing), atomically.
void WriteBatchSummary(const std::string& dir, const std::vector<BatchRow>& rows);

}  // namespace towr
