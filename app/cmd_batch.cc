// towr-cli batch PROBLEM.yaml... [-j N] [-o DIR] [--timeout S] [--resume] [--set k=v ...] [-q]
// towr-cli batch --merge DIR... [-o DIR]
// Solves many problems with N worker processes (lib/batch) and prints the summary table;
// --merge joins summaries and result directories made elsewhere. Exit 0 only when every
// problem converged and passed the independent check.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "batch/batch_runner.h"
#include "commands.h"

namespace towr::app {

namespace fs = std::filesystem;

namespace {

struct BatchCliOptions {
  std::vector<std::string> inputs;
  std::string out_dir = "results/batch";
  int jobs = 1;
  double timeout_s = 0;
  bool resume = false;
  bool merge = false;
  bool quiet = false;
  std::vector<std::string> overrides;
};

std::string RowLine(const BatchRow& r) {
  char buf[128];
  std::string out = r.name + ": " + r.status;
  if (r.iterations) out += ", " + std::to_string(*r.iterations) + " it";
  if (r.solve_time_s) {
    std::snprintf(buf, sizeof(buf), ", %.2f s", *r.solve_time_s);
    out += buf;
  }
  if (!r.verify.empty()) out += ", verify " + r.verify;
  if (!r.Ok() && !r.note.empty() && !r.converged) out += " - " + r.note;
  return out;
}

/// Progress on stderr: one line per finished problem; on a terminal also a status line
/// (rewritten in place) naming the problems being solved.
class BatchProgress {
 public:
  explicit BatchProgress(bool quiet) : quiet_(quiet), tty_(isatty(fileno(stderr)) != 0) {}
  ~BatchProgress() { ClearStatus(); }

  void operator()(const BatchEvent& e) {
    if (quiet_) return;
    if (e.kind == BatchEvent::Kind::kFinished) {
      ClearStatus();
      std::fprintf(stderr, "[%d/%d] %s%s\n", e.done, e.total, RowLine(*e.row).c_str(),
                   e.resumed ? " (kept, --resume)" : "");
    }
    if (tty_ && !e.running.empty()) {
      std::string names;
      for (const auto& n : e.running) names += (names.empty() ? "" : ", ") + n;
      std::string line = "[" + std::to_string(e.done) + "/" + std::to_string(e.total) +
                         "] solving " + names + " (" + std::to_string(static_cast<int>(e.elapsed_s)) +
                         " s)";
      if (line.size() > 110) line = line.substr(0, 107) + "...";
      std::fprintf(stderr, "\r\033[K%s", line.c_str());
      status_shown_ = true;
    }
    std::fflush(stderr);
  }

  void ClearStatus() {
    if (status_shown_) std::fprintf(stderr, "\r\033[K");
    status_shown_ = false;
  }

 private:
  bool quiet_;
  bool tty_;
  bool status_shown_ = false;
};

int Finish(const std::vector<BatchRow>& rows, const std::string& out_dir, bool quiet) {
  bool all_ok = !rows.empty();
  for (const BatchRow& r : rows) all_ok = all_ok && r.Ok();
  if (!quiet) {
    std::cout << BatchRowsToMarkdown(rows, "Batch summary") << "\n"
              << "summary: " << (fs::path(out_dir) / "summary.csv").string() << ", "
              << (fs::path(out_dir) / "summary.md").string() << "\n";
  }
  std::cout.flush();
  if (!all_ok) std::cerr << "FAILED: " << BatchCounts(rows) << "\n";
  return all_ok ? kExitOk : kExitFailed;
}

}  // namespace

Command AddBatchCommand(CLI::App& parent) {
  auto opt = std::make_shared<BatchCliOptions>();
  CLI::App* sub = parent.add_subcommand(
      "batch", "Solve many problems with N worker processes, one summary table");
  sub->add_option("INPUT", opt->inputs,
                  "Problem YAML files (or, with --merge, batch or result directories)")
      ->required();
  CLI::Option* jobs = sub->add_option("-j,--jobs", opt->jobs, "Worker processes at a time (default 1)")
      ->check(CLI::Range(1, 1024));
  sub->add_option("-o,--output", opt->out_dir,
                  "Output directory: DIR/<name>/ per problem, DIR/summary.csv, DIR/summary.md "
                  "(default results/batch)")
      ->type_name("DIR");
  CLI::Option* timeout = sub->add_option("--timeout", opt->timeout_s,
                  "Wall-time limit per problem in seconds; the worker is killed after it "
                  "(default: none; solver.max_cpu_time still applies)")
      ->check(CLI::PositiveNumber)
      ->type_name("SECONDS");
  CLI::Option* resume = sub->add_flag("--resume", opt->resume,
                "Keep problems whose result directory is complete (summary.json written) "
                "instead of solving them again");
  CLI::Option* set = sub->add_option("--set", opt->overrides,
                                     "Override a YAML key in every problem (repeatable)")
                         ->type_name("KEY.PATH=VALUE")
                         ->allow_extra_args(false);
  CLI::Option* merge = sub->add_flag(
      "--merge", opt->merge,
      "Join summaries made elsewhere: INPUT are batch directories (summary.csv), solve result "
      "directories, or directories of result directories; writes DIR/summary.csv and .md");
  for (CLI::Option* o : {set, jobs, timeout, resume}) merge->excludes(o);
  sub->add_flag("-q,--quiet", opt->quiet, "No progress and no table (failures still on stderr)");
  sub->footer(
      "Each problem is solved by its own process ('towr-cli solve PROBLEM -o DIR/<name>\n"
      "--no-render', output in DIR/<name>/solve.log); a failing, crashing or timed-out problem\n"
      "is reported in its row and never stops the others.\n"
      "Exit 0: every problem converged and passed the independent check; 1: at least one did\n"
      "not (or could not be solved); 2: bad arguments.");

  return {sub, [opt] {
            if (opt->merge) {
              std::vector<BatchRow> rows;
              try {
                rows = MergeBatchInputs(opt->inputs, opt->out_dir);
                WriteBatchSummary(opt->out_dir, rows);
              } catch (const std::runtime_error& e) {
                return BadInput(e.what());
              }
              return Finish(rows, opt->out_dir, opt->quiet);
            }
            BatchOptions options;
            std::error_code ec;
            const fs::path self = fs::read_symlink("/proc/self/exe", ec);
            if (ec) {
              std::cerr << "internal error: cannot find the towr-cli binary (/proc/self/exe): "
                        << ec.message() << "\n";
              return kExitInternal;
            }
            options.executable = self.string();
            options.output_dir = opt->out_dir;
            options.jobs = opt->jobs;
            options.timeout_s = opt->timeout_s;
            options.resume = opt->resume;
            options.overrides = opt->overrides;
            BatchProgress progress(opt->quiet);
            std::vector<BatchRow> rows;
            try {
              rows = RunBatch(opt->inputs, options,
                              [&progress](const BatchEvent& e) { progress(e); });
            } catch (const std::runtime_error& e) {
              progress.ClearStatus();
              return BadInput(e.what());
            }
            progress.ClearStatus();
            return Finish(rows, opt->out_dir, opt->quiet);
          }};
}

}  // namespace towr::app
