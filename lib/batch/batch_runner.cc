#include "batch/batch_runner.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "output/writers.h"
#include "problem/problem_loader.h"
#include "terrain/terrain.h"
#include "verify/verify.h"

extern char** environ;

namespace towr {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr double kKillGraceS = 5.0;  // [s] SIGTERM -> SIGKILL
constexpr auto kPollInterval = std::chrono::milliseconds(20);

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

/// Characters allowed in a result directory name; others become '_'.
std::string SafeName(const std::string& name, const std::string& fallback) {
  std::string out;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    out += ok ? c : '_';
  }
  if (out.find_first_not_of('.') == std::string::npos) return fallback;
  return out;
}

/// The last line of a solve log that says what went wrong ("error: ...", "FAILED: ...").
std::string LastErrorLine(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.rfind("error:", 0) == 0 || line.rfind("internal error:", 0) == 0 ||
        line.rfind("FAILED:", 0) == 0) {
      last = line;
    }
  }
  return last;
}

std::string SignalName(int sig) {
  const char* s = strsignal(sig);
  return "signal " + std::to_string(sig) + (s ? std::string(" (") + s + ")" : "");
}

/// One problem to solve.
struct Task {
  BatchRow row;        ///< pre-filled: name, problem, result_dir, formulation, robot, terrain
  bool loadable = true;
  fs::path dir;        ///< absolute or as given: output_dir / name
};

struct Worker {
  size_t task = 0;
  pid_t pid = -1;
  Clock::time_point start;
  bool term_sent = false;
  Clock::time_point term_time;
  bool timed_out = false;
};

/// Fills the outcome part of `row` from the result directory and the worker's wait status.
void FinishRow(BatchRow& row, const fs::path& dir, int wait_status, bool timed_out,
               double timeout_s) {
  if (WIFSIGNALED(wait_status)) {
    const int sig = WTERMSIG(wait_status);
    row.status = timed_out ? batch_status::kTimeout : batch_status::kKilled;
    char limit[32];
    std::snprintf(limit, sizeof(limit), "%g", timeout_s);
    row.note = timed_out ? std::string("killed after the per-problem timeout of ") + limit +
                               " s (" + SignalName(sig) + ")"
                         : "worker killed by " + SignalName(sig) + "; no result";
    return;
  }
  const int code = WEXITSTATUS(wait_status);
  row.exit_code = code;
  const fs::path summary = dir / "summary.json";
  std::error_code ec;
  if ((code == 0 || code == 1) && fs::is_regular_file(summary, ec)) {
    try {
      VerifyReport verify;
      const SolveSummary s = ReadSummaryJson(summary.string(), &verify);
      BatchRow solved = RowFromSummary(s, &verify);
      solved.name = row.name;
      solved.problem = row.problem;
      solved.result_dir = row.result_dir;
      solved.exit_code = code;
      solved.wall_time_s = row.wall_time_s;
      row = solved;
      return;
    } catch (const std::exception& e) {
      row.status = batch_status::kNoResult;
      row.note = std::string("unreadable summary.json: ") + e.what();
      return;
    }
  }
  const std::string why = LastErrorLine(dir / "solve.log");
  if (code == 2) {
    row.status = batch_status::kBadInput;
  } else if (code == 3) {
    row.status = batch_status::kInternalError;
  } else {
    row.status = batch_status::kNoResult;
  }
  row.note = (why.empty() ? "exited " + std::to_string(code) + " without summary.json" : why) +
             " (see solve.log)";
}

/// The row of one solve result directory (merge of `solve` outputs).
BatchRow RowFromResultDir(const fs::path& dir, const std::string& result_dir) {
  BatchRow row;
  row.name = dir.filename().string();
  row.result_dir = result_dir;
  const fs::path summary = dir / "summary.json";
  std::error_code ec;
  if (!fs::is_regular_file(summary, ec)) {
    row.status = batch_status::kNoResult;
    const std::string why = LastErrorLine(dir / "solve.log");
    row.note = "no summary.json (the solve did not finish)" + (why.empty() ? "" : ": " + why);
    return row;
  }
  VerifyReport verify;
  const SolveSummary s = ReadSummaryJson(summary.string(), &verify);  // throws naming the file
  BatchRow solved = RowFromSummary(s, &verify);
  solved.name = row.name;
  solved.result_dir = result_dir;
  return solved;
}

bool LooksLikeResultDir(const fs::path& dir) {
  std::error_code ec;
  for (const char* f : {"summary.json", "problem.yaml", "solve.log", "trajectory.csv"}) {
    if (fs::exists(dir / f, ec)) return true;
  }
  return false;
}

/// `p` relative to `base` when both can be made absolute, else `p` unchanged.
std::string RelativeTo(const fs::path& p, const fs::path& base) {
  std::error_code ec;
  const fs::path abs_p = fs::weakly_canonical(fs::absolute(p), ec);
  if (ec) return p.string();
  const fs::path abs_base = fs::weakly_canonical(fs::absolute(base), ec);
  if (ec) return p.string();
  const fs::path rel = abs_p.lexically_relative(abs_base);
  return rel.empty() ? abs_p.string() : rel.string();
}

}  // namespace

std::vector<std::string> BatchNames(const std::vector<std::string>& problem_paths,
                                    const std::vector<std::string>& overrides) {
  std::vector<std::string> names;
  std::set<std::string> taken;
  for (const std::string& path : problem_paths) {
    const std::string stem = SafeName(fs::path(path).stem().string(), "problem");
    std::string name = stem;
    try {
      name = SafeName(LoadProblem(path, overrides).name, stem);
    } catch (const std::exception&) {
    }
    std::string unique = name;
    for (int k = 2; taken.count(unique); ++k) unique = name + "_" + std::to_string(k);
    taken.insert(unique);
    names.push_back(unique);
  }
  return names;
}

void WriteBatchSummary(const std::string& dir, const std::vector<BatchRow>& rows) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create '" + dir + "': " + ec.message());
  WriteFileAtomic((fs::path(dir) / "summary.csv").string(), BatchRowsToCsv(rows));
  WriteFileAtomic((fs::path(dir) / "summary.md").string(),
                  BatchRowsToMarkdown(rows, "Batch summary"));
}

std::vector<BatchRow> RunBatch(const std::vector<std::string>& problem_paths,
                               const BatchOptions& options, const BatchCallback& on_event) {
  if (options.jobs < 1) throw std::invalid_argument("RunBatch: jobs must be >= 1");
  if (options.executable.empty()) throw std::invalid_argument("RunBatch: no executable");
  const Clock::time_point batch_start = Clock::now();
  std::error_code ec;
  fs::create_directories(options.output_dir, ec);
  if (ec || !fs::is_directory(options.output_dir, ec)) {
    throw std::runtime_error("cannot create output directory '" + options.output_dir + "'" +
                             (ec ? ": " + ec.message() : ""));
  }

  // Tasks, with what the problem file says about itself.
  const std::vector<std::string> names = BatchNames(problem_paths, options.overrides);
  std::vector<Task> tasks(problem_paths.size());
  for (size_t i = 0; i < tasks.size(); ++i) {
    Task& t = tasks[i];
    t.row.name = names[i];
    t.row.problem = problem_paths[i];
    t.row.result_dir = names[i];
    t.dir = fs::path(options.output_dir) / names[i];
    try {
      const Problem p = LoadProblem(problem_paths[i], options.overrides);
      t.row.formulation = FormulationName(p.formulation);
      t.row.robot = p.robot.name;
      t.row.terrain = TerrainTypeName(p.terrain.type);
    } catch (const std::exception& e) {
      t.loadable = false;
      t.row.status = batch_status::kBadInput;
      t.row.exit_code = 2;
      t.row.note = e.what();
    }
  }

  int done = 0;
  std::vector<Worker> running;
  std::vector<bool> final(tasks.size(), false);
  auto rows_now = [&]() {
    std::vector<BatchRow> rows;
    for (size_t i = 0; i < tasks.size(); ++i) {
      rows.push_back(tasks[i].row);
      if (!final[i]) {
        rows.back().status = batch_status::kPending;
        rows.back().note = "not finished";
      }
    }
    return rows;
  };
  auto event = [&](BatchEvent::Kind kind, const BatchRow* row, bool resumed = false) {
    if (!on_event) return;
    BatchEvent e;
    e.kind = kind;
    e.row = row;
    e.resumed = resumed;
    e.done = done;
    e.total = static_cast<int>(tasks.size());
    for (const Worker& w : running) e.running.push_back(tasks[w.task].row.name);
    e.elapsed_s = Seconds(Clock::now() - batch_start);
    on_event(e);
  };

  // A row is final: count it, report it, and rewrite the summary with it.
  auto finish = [&](size_t index, bool resumed = false) {
    final[index] = true;
    ++done;
    event(BatchEvent::Kind::kFinished, &tasks[index].row, resumed);
    WriteBatchSummary(options.output_dir, rows_now());
  };

  size_t next = 0;
  Clock::time_point last_tick = Clock::now();
  while (next < tasks.size() || !running.empty()) {
    // Start workers.
    while (next < tasks.size() && static_cast<int>(running.size()) < options.jobs) {
      Task& t = tasks[next];
      const size_t index = next++;
      if (!t.loadable) {
        finish(index);
        continue;
      }
      if (options.resume && IsCompleteResult(t.dir.string())) {
        VerifyReport verify;
        BatchRow kept = RowFromSummary(ReadSummaryJson((t.dir / "summary.json").string(), &verify),
                                       &verify);
        kept.name = t.row.name;
        kept.problem = t.row.problem;
        kept.result_dir = t.row.result_dir;
        kept.note = "kept from an earlier run (--resume); " + kept.note;
        t.row = kept;
        finish(index, true);
        continue;
      }
      fs::remove_all(t.dir, ec);  // stale files of an earlier run must not be read as ours
      fs::create_directories(t.dir, ec);
      const std::string log = (t.dir / "solve.log").string();
      std::vector<std::string> args = {options.executable, "solve",        t.row.problem,
                                       "-o",               t.dir.string(), "--no-render"};
      for (const std::string& o : options.overrides) {
        args.push_back("--set");
        args.push_back(o);
      }
      std::vector<char*> argv;
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      posix_spawn_file_actions_t actions;
      posix_spawn_file_actions_init(&actions);
      posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
      posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                       0644);
      posix_spawn_file_actions_adddup2(&actions, 1, 2);
      Worker w;
      w.task = index;
      w.start = Clock::now();
      const int err = posix_spawn(&w.pid, options.executable.c_str(), &actions, nullptr,
                                  argv.data(), environ);
      posix_spawn_file_actions_destroy(&actions);
      if (err != 0) {
        t.row.status = batch_status::kInternalError;
        t.row.note = "cannot start '" + options.executable + "': " + std::strerror(err);
        finish(index);
        continue;
      }
      running.push_back(w);
      event(BatchEvent::Kind::kStarted, &t.row);
    }
    if (running.empty()) continue;

    std::this_thread::sleep_for(kPollInterval);
    const Clock::time_point now = Clock::now();
    for (size_t k = 0; k < running.size();) {
      Worker& w = running[k];
      int status = 0;
      const pid_t r = waitpid(w.pid, &status, WNOHANG);
      if (r == 0) {
        const double age = Seconds(now - w.start);
        if (options.timeout_s > 0 && age > options.timeout_s && !w.term_sent) {
          kill(w.pid, SIGTERM);
          w.term_sent = w.timed_out = true;
          w.term_time = now;
        } else if (w.term_sent && Seconds(now - w.term_time) > kKillGraceS) {
          kill(w.pid, SIGKILL);
        }
        ++k;
        continue;
      }
      Task& t = tasks[w.task];
      t.row.wall_time_s = Seconds(now - w.start);
      if (r < 0) {  // not our child any more (should not happen)
        t.row.status = batch_status::kInternalError;
        t.row.note = std::string("waitpid failed: ") + std::strerror(errno);
      } else {
        FinishRow(t.row, t.dir, status, w.timed_out, options.timeout_s);
      }
      const size_t index = w.task;
      running.erase(running.begin() + static_cast<long>(k));
      finish(index);
    }
    if (Seconds(now - last_tick) >= 1.0) {
      last_tick = now;
      event(BatchEvent::Kind::kTick, nullptr);
    }
  }

  const std::vector<BatchRow> rows = rows_now();
  WriteBatchSummary(options.output_dir, rows);  // also when there were no problems
  return rows;
}

std::vector<BatchRow> MergeBatchInputs(const std::vector<std::string>& inputs,
                                       const std::string& output_dir) {
  std::vector<BatchRow> rows;
  std::error_code ec;
  for (const std::string& input : inputs) {
    const fs::path in(input);
    if (!fs::is_directory(in, ec)) {
      throw std::runtime_error(input + ": no such directory");
    }
    if (fs::is_regular_file(in / "summary.csv", ec)) {
      for (BatchRow row : ReadBatchCsv((in / "summary.csv").string())) {
        if (!row.result_dir.empty() && fs::path(row.result_dir).is_relative()) {
          row.result_dir = RelativeTo(in / row.result_dir, output_dir);
        }
        rows.push_back(std::move(row));
      }
      continue;
    }
    if (LooksLikeResultDir(in)) {
      rows.push_back(RowFromResultDir(in, RelativeTo(in, output_dir)));
      continue;
    }
    std::vector<fs::path> subdirs;
    for (const auto& entry : fs::directory_iterator(in, ec)) {
      if (entry.is_directory() && LooksLikeResultDir(entry.path())) subdirs.push_back(entry.path());
    }
    if (subdirs.empty()) {
      throw std::runtime_error(input +
                               ": neither a batch directory (summary.csv) nor a result directory "
                               "(summary.json) nor a directory of result directories");
    }
    std::sort(subdirs.begin(), subdirs.end());
    for (const fs::path& d : subdirs) rows.push_back(RowFromResultDir(d, RelativeTo(d, output_dir)));
  }
  return rows;
}

}  // namespace towr
