// towr-cli solve PROBLEM.yaml [-o DIR] [--set key.path=value ...] [--render|--no-render] [-q|-v]
// Loads the task, plans, writes the result directory (SPEC §8) and reports. Exit 0 only if the
// solver converged and the plan passed the independent physics check.
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "commands.h"
#include "output/writers.h"
#include "planner/planner.h"
#include "problem/problem_loader.h"
#include "progress.h"
#include "render_output.h"
#include "report.h"

namespace towr::app {

namespace fs = std::filesystem;

namespace {

struct SolveOptions {
  std::string problem_path;
  std::string out_dir;  ///< empty: results/<problem name>
  std::vector<std::string> overrides;
  bool render = false;
  bool no_render = false;
  bool quiet = false;
  bool verbose = false;
};

/// Creates `dir` (and parents). Returns an empty string or what went wrong.
std::string MakeOutputDir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return "cannot create output directory '" + dir.string() + "': " + ec.message();
  if (!fs::is_directory(dir, ec)) return "output path '" + dir.string() + "' is not a directory";
  return "";
}

void WriteResults(const fs::path& dir, const PlanResult& result) {
  WriteFileAtomic((dir / "trajectory.csv").string(), TrajectoryToCsv(result.trajectory));
  WriteFileAtomic((dir / "phases.csv").string(), PhasesToCsv(result.trajectory));
  WriteFileAtomic((dir / "problem.yaml").string(), ProblemToYaml(result.problem));
  // Last: a summary.json means the other files of this run are complete.
  WriteFileAtomic((dir / "summary.json").string(), SummaryToJson(result.summary, &result.verify));
}

void PrintReport(std::ostream& out, const PlanResult& r, const fs::path& dir, bool verbose) {
  const SolveSummary& s = r.summary;
  char line[256];
  out << "status:      " << s.status << (s.converged ? " (converged)" : " (NOT converged)")
      << "\n";
  out << "iterations:  " << s.iterations << "\n";
  std::snprintf(line, sizeof(line), "%.2f s", s.solve_time_s);
  out << "solve time:  " << line << "\n";
  // A staged plan (srbd_phase): how the two numbers above split over its solves, each named
  // by its label up to the colon, as in the progress line ("stage 0", "check round 1").
  if (s.solves.size() > 1) {
    out << "solves:      ";
    for (size_t k = 0; k < s.solves.size(); ++k) {
      const SolveStageSummary& run = s.solves[k];
      const std::string_view name = StageName(run.stage);
      std::snprintf(line, sizeof(line), "%s%.*s %d it %.2f s", k ? ", " : "",
                    static_cast<int>(name.size()), name.data(), run.iterations,
                    run.solve_time_s);
      out << line;
    }
    out << "\n";
  }
  out << "size:        " << s.n_variables << " variables, " << s.n_constraints
      << " constraints, " << r.n_jacobian_nonzeros << " Jacobian nonzeros\n";
  std::snprintf(line, sizeof(line), "%.3g (max constraint violation), objective %.6g",
                s.max_constraint_violation, s.objective);
  out << "violation:   " << line << "\n";
  if (verbose) {
    PrintVerifyReport(out, r.problem, r.verify);
  } else {
    PrintVerifyVerdict(out, "verify:     ", r.verify);
  }
  out << "output:      " << dir.string()
      << " (trajectory.csv, phases.csv, problem.yaml, summary.json)\n";
}

extern "C" void OnStopSignal(int) { RequestSolverStop(); }

/// While alive, SIGINT and SIGTERM ask the solver to stop at its next iteration (the run then
/// writes its last iterate as status "interrupted"); a second signal acts as usual (SA_RESETHAND).
class StopOnSignal {
 public:
  StopOnSignal() {
    ClearSolverStop();
    struct sigaction action = {};
    action.sa_handler = OnStopSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
  }
  ~StopOnSignal() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

 private:
  struct sigaction old_int_ = {};
  struct sigaction old_term_ = {};
};

}  // namespace

Command AddSolveCommand(CLI::App& parent) {
  auto opt = std::make_shared<SolveOptions>();
  CLI::App* sub = parent.add_subcommand("solve", "Solve a problem and write a result directory");
  sub->add_option("PROBLEM", opt->problem_path, "Problem YAML file")->required();
  sub->add_option("-o,--output", opt->out_dir, "Result directory (default: results/<name>)")
      ->type_name("DIR");
  sub->add_option("--set", opt->overrides,
                  "Override a YAML key, e.g. --set goal.base.pos=[2,0,0] (repeatable)")
      ->type_name("KEY.PATH=VALUE")
      ->allow_extra_args(false);
  CLI::Option* render = sub->add_flag("--render", opt->render, "Render frames, video and plots even if output.render.frames/video are false");
  CLI::Option* no_render =
      sub->add_flag("--no-render", opt->no_render, "Write no frames, video or plots");
  render->excludes(no_render);
  CLI::Option* quiet = sub->add_flag("-q,--quiet", opt->quiet, "No progress and no report (a failure is still reported on stderr)");
  CLI::Option* verbose =
      sub->add_flag("-v,--verbose", opt->verbose,
                    "One line per solver iteration and the full verification report");
  quiet->excludes(verbose);
  sub->footer(
      "Writes trajectory.csv, phases.csv, summary.json and problem.yaml into DIR, then (unless\n"
      "--no-render) frames/, motion.mp4, motion.gif as output.render says, and plots/.\n"
      "Exit 0: converged and passed the independent physics check; 1: did not converge or\n"
      "failed the check (results are still written, summary.json says which); 2: bad input.");

  return {sub, [opt] {
            const Problem problem = LoadProblem(opt->problem_path, opt->overrides);
            const fs::path dir =
                opt->out_dir.empty() ? fs::path("results") / problem.name : fs::path(opt->out_dir);
            if (const std::string why = MakeOutputDir(dir); !why.empty()) return BadInput(why);
            if (!opt->quiet) std::cout << "solving " << DescribeProblem(problem) << "\n";
            std::cout.flush();

            const auto mode = opt->quiet     ? ProgressPrinter::Mode::kQuiet
                              : opt->verbose ? ProgressPrinter::Mode::kVerbose
                                             : ProgressPrinter::Mode::kCompact;
            ProgressPrinter progress(mode, stderr);
            const PlanResult result = [&] {
              const StopOnSignal stop_on_signal;
              return Plan(problem, [&progress](const IterationInfo& info) { progress(info); });
            }();
            progress.Finish();

            try {
              WriteResults(dir, result);
            } catch (const std::exception& e) {
              std::cerr << "error: writing the results failed: " << e.what() << "\n";
              return kExitInternal;
            }
            if (!opt->quiet) PrintReport(std::cout, result, dir, opt->verbose);
            std::cout.flush();
            if (!opt->no_render) {
              RenderRequest req;
              const RenderConfig& rc = result.problem.output.render;
              req.frames = opt->render || rc.frames;
              req.video = opt->render || rc.video;
              req.width = rc.width;
              req.height = rc.height;
              req.fps = rc.fps;
              req.progress = true;
              req.status_note = StatusNote(result.summary.converged, result.summary.status,
                                           result.verify.passed);
              if (RenderOutputs(dir.string(), result.problem, result.trajectory, req, std::cout,
                                opt->quiet) != kExitOk) {
                return kExitInternal;
              }
              std::cout.flush();
            }
            const bool ok = result.summary.converged && result.verify.passed;
            if (ok) {
              if (!opt->quiet) std::cout << "ok: " << result.summary.message << "\n";
              return kExitOk;
            }
            std::cerr << "FAILED: " << result.summary.message << "\n";
            if (opt->quiet && !result.verify.passed) {
              for (const auto& f : result.verify.failures) std::cerr << "  - " << f << "\n";
            }
            return kExitFailed;
          }};
}

}  // namespace towr::app
