// Hardening (issue 9, docs/hardening.md): the bad-input catalogue of tests/bad_inputs/ run
// through the CLI, solver faults (NaN in an evaluation, a stop request) and SIGINT/SIGTERM
// during a solve.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "nlp/nlp.h"
#include "nlp/solver.h"
#include "planner/formulation_plans.h"
#include "planner/planner.h"
#include "test_files.h"

#ifndef TOWR_CLI_PATH
#error "TOWR_CLI_PATH must point at the towr-cli binary (set by tests/CMakeLists.txt)"
#endif
#ifndef TOWR_SOURCE_DIR
#error "TOWR_SOURCE_DIR must point at the source tree (set by tests/CMakeLists.txt)"
#endif

namespace towr {
namespace {

namespace fs = std::filesystem;
using testing::ReadAll;
using Clock = std::chrono::steady_clock;


void ReplaceAll(std::string* s, const std::string& from, const std::string& to) {
  for (size_t at = s->find(from); at != std::string::npos; at = s->find(from, at + to.size())) {
    s->replace(at, from.size(), to);
  }
}

/// A fresh scratch directory per test, removed afterwards.
fs::path ScratchDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::temp_directory_path() / ("towr_hardening_" + std::to_string(getpid()) +
                                                    "_" + info->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// ---------------------------------------------------------------------------------------------
// Bad-input catalogue.

struct BadInputCase {
  std::string name;
  int exit_code = 0;
  std::string fragment;
  std::string command;
  int line = 0;  ///< in manifest.tsv
};

std::vector<BadInputCase> ReadManifest(const fs::path& path) {
  std::ifstream in(path);
  std::vector<BadInputCase> cases;
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    if (text.empty() || text[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream ss(text);
    std::string field;
    while (std::getline(ss, field, '\t')) fields.push_back(field);
    if (fields.size() != 4) {
      ADD_FAILURE() << path << ":" << line << ": expected 4 tab-separated fields, got "
                    << fields.size();
      continue;
    }
    BadInputCase c;
    c.name = fields[0];
    c.exit_code = std::atoi(fields[1].c_str());
    c.fragment = fields[2];
    c.command = fields[3];
    c.line = line;
    cases.push_back(c);
  }
  return cases;
}

// Every case of tests/bad_inputs/manifest.tsv: the CLI exits with the expected code, prints the
// expected fragment on stderr (paths relative to tests/bad_inputs), never an internal error or
// a crash, and rejects the input quickly. The time is reported; the check is only "well under
// a few seconds" (each case takes milliseconds), with `timeout` as the hang guard.
TEST(BadInputCatalogue, EveryCaseIsRejectedWithItsMessage) {
  const fs::path dir = fs::path(TOWR_SOURCE_DIR) / "tests" / "bad_inputs";
  const std::vector<BadInputCase> cases = ReadManifest(dir / "manifest.tsv");
  ASSERT_GE(cases.size(), 40u);
  const fs::path scratch = ScratchDir();
  {
    // {huge}: a syntactically valid 5 MiB task (comments), generated rather than committed.
    std::ofstream huge(scratch / "huge.yaml", std::ios::binary);
    huge << "name: huge\nrobot: monoped\n";
    const std::string comment = "# " + std::string(1022, 'x') + "\n";
    for (int i = 0; i < 5 * 1024; ++i) huge << comment;
  }
  // Every case file is in the manifest, every manifest case with {case} has its file.
  std::vector<std::string> listed;
  for (const auto& c : cases) listed.push_back(c.name);
  for (const auto& entry : fs::directory_iterator(dir)) {
    const fs::path p = entry.path();
    if (p.extension() != ".yaml" || p.stem() == "valid_hopper") continue;
    EXPECT_NE(std::find(listed.begin(), listed.end(), p.stem().string()), listed.end())
        << p << " is not in manifest.tsv";
  }

  double slowest_s = 0;
  std::string slowest;
  for (const auto& c : cases) {
    SCOPED_TRACE("manifest.tsv:" + std::to_string(c.line) + ": case " + c.name);
    std::string command = c.command;
    if (command.find("{case}") != std::string::npos) {
      const fs::path file = dir / (c.name + ".yaml");
      EXPECT_TRUE(fs::exists(file)) << file;
      ReplaceAll(&command, "{case}", file.string());
    }
    ReplaceAll(&command, "{dir}", dir.string());
    ReplaceAll(&command, "{tmp}", scratch.string());
    ReplaceAll(&command, "{huge}", (scratch / "huge.yaml").string());
    const fs::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
    const std::string shell = "timeout -s KILL 60 '" + std::string(TOWR_CLI_PATH) + "' " +
                              command + " >'" + out.string() + "' 2>'" + err.string() +
                              "' </dev/null";
    const auto t0 = Clock::now();
    const int status = std::system(shell.c_str());
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    ASSERT_TRUE(WIFEXITED(status)) << "no normal exit (status " << status << ")";
    std::string stderr_text = ReadAll(err);
    ReplaceAll(&stderr_text, dir.string() + "/", "");
    ReplaceAll(&stderr_text, scratch.string() + "/", "");
    EXPECT_NE(WEXITSTATUS(status), 137) << "killed by the hang guard (60 s)";
    EXPECT_EQ(WEXITSTATUS(status), c.exit_code) << stderr_text;
    EXPECT_NE(stderr_text.find(c.fragment), std::string::npos)
        << "expected fragment: " << c.fragment << "\nstderr: " << stderr_text;
    EXPECT_EQ(stderr_text.find("internal error"), std::string::npos) << stderr_text;
    EXPECT_EQ(stderr_text.rfind("error: ", 0), 0u) << stderr_text;
    EXPECT_LT(seconds, 5.0) << "took " << seconds << " s to reject";
    if (seconds > slowest_s) {
      slowest_s = seconds;
      slowest = c.name;
    }
  }
  std::cout << "bad-input catalogue: " << cases.size() << " cases, slowest " << slowest << " ("
            << slowest_s << " s, including process start)\n";
  fs::remove_all(scratch);
}

// ---------------------------------------------------------------------------------------------
// Solver faults at the library level.

/// min (x0 - 1)^2 + (x1 - 2)^2 s.t. x0 + x1 = 1; `nan` poisons the objective everywhere.
struct TinyNlp {
  struct Cost : CostTerm {
    explicit Cost(bool nan) : CostTerm("tiny"), nan_(nan) {}
    double Value(const Eigen::VectorXd& x) const override {
      if (nan_) return std::numeric_limits<double>::quiet_NaN();
      return (x[0] - 1) * (x[0] - 1) + (x[1] - 2) * (x[1] - 2);
    }
    void AddGradient(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const override {
      g[0] += 2 * (x[0] - 1);
      g[1] += 2 * (x[1] - 2);
    }
    bool nan_;
  };
  struct Sum : ConstraintSet {
    Sum() : ConstraintSet("sum", 1) {}
    void Bounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override {
      lo[0] = hi[0] = 1;
    }
    void Evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const override {
      g[0] = x[0] + x[1];
    }
    void Jacobian(const Eigen::VectorXd&, JacobianWriter& jac) const override {
      jac.Add(0, 0, 1);
      jac.Add(0, 1, 1);
    }
  };
  explicit TinyNlp(bool nan) {
    VariableSet v;
    v.name = "x";
    v.initial = Eigen::VectorXd::Zero(2);
    v.lower = Eigen::VectorXd::Constant(2, -10);
    v.upper = Eigen::VectorXd::Constant(2, 10);
    nlp.AddVariables(v);
    nlp.AddConstraint(std::make_unique<Sum>());
    nlp.AddCost(std::make_unique<Cost>(nan));
    nlp.Finalize();
  }
  Nlp nlp;
};

TEST(SolverFaults, TinyProblemConverges) {
  TinyNlp tiny(false);
  const SolverResult r = SolveNlp(tiny.nlp, SolverOptions{}, nullptr);
  EXPECT_TRUE(r.converged) << r.status;
  EXPECT_NEAR(r.x[0], 0.0, 1e-4);
  EXPECT_NEAR(r.x[1], 1.0, 1e-4);
}

TEST(SolverFaults, NanInTheObjectiveIsAClearFailure) {
  TinyNlp tiny(true);
  const SolverResult r = SolveNlp(tiny.nlp, SolverOptions{}, nullptr);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.status, "Invalid_Number_Detected");
  PlanResult plan;
  plan.solver = r;
  FillSummary(plan, 2, 1);
  EXPECT_FALSE(plan.summary.converged);
  EXPECT_NE(plan.summary.message.find("NaN or Inf"), std::string::npos) << plan.summary.message;
}

TEST(SolverFaults, StopRequestEndsTheSolveAsInterrupted) {
  TinyNlp tiny(false);
  RequestSolverStop();
  const SolverResult r = SolveNlp(tiny.nlp, SolverOptions{}, nullptr);
  ClearSolverStop();
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.status, kStatusInterrupted);
  EXPECT_EQ(r.x.size(), 2);
  PlanResult plan;
  plan.solver = r;
  FillSummary(plan, 2, 1);
  EXPECT_NE(plan.summary.message.find("interrupted"), std::string::npos);
  // Cleared: the next solve runs normally.
  EXPECT_TRUE(SolveNlp(tiny.nlp, SolverOptions{}, nullptr).converged);
}

TEST(SolverFaults, IterationLimitIsExplained) {
  PlanResult plan;
  plan.solver.status = "Maximum_Iterations_Exceeded";
  FillSummary(plan, 1, 1);
  EXPECT_NE(plan.summary.message.find("solver.max_iter"), std::string::npos);
  plan.solver.status = "Restoration_Failed";
  FillSummary(plan, 1, 1);
  EXPECT_NE(plan.summary.message.find("restoration"), std::string::npos);
  plan.solver.status = "Infeasible_Problem_Detected";
  FillSummary(plan, 1, 1);
  EXPECT_NE(plan.summary.message.find("infeasible"), std::string::npos);
}

// An Ipopt failure status through the CLI: exit 1, results written and marked not converged,
// the status named and explained.
TEST(SolverFaults, IterationLimitThroughTheCli) {
  const fs::path scratch = ScratchDir();
  const std::string command = "'" + std::string(TOWR_CLI_PATH) + "' solve '" + TOWR_SOURCE_DIR +
                              "/problems/hopper_flat.yaml' -q --set solver.max_iter=2 -o '" +
                              (scratch / "out").string() + "' 2>'" +
                              (scratch / "err.txt").string() + "' </dev/null";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string summary = ReadAll(scratch / "out" / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"Maximum_Iterations_Exceeded\""), std::string::npos)
      << summary;
  EXPECT_NE(summary.find("\"converged\": false"), std::string::npos) << summary;
  EXPECT_NE(ReadAll(scratch / "err.txt").find("solver.max_iter reached"), std::string::npos)
      << ReadAll(scratch / "err.txt");
  EXPECT_GT(fs::file_size(scratch / "out" / "trajectory.csv"), 0u);
  // The message names the constraint row violated most, with its set and what it stands for.
  const std::string key = "largest constraint violation: ";
  const size_t at = summary.find(key);
  ASSERT_NE(at, std::string::npos) << summary;
  const std::string rest = summary.substr(at + key.size());
  bool named = false;
  for (const char* set : {"dynamics by", "base_acceleration_continuity by", "range_of_motion by",
                          "swing_range_of_motion by", "terrain by", "force by"})
    named = named || rest.rfind(set, 0) == 0;
  EXPECT_TRUE(named) << rest;
  EXPECT_NE(rest.find(" ("), std::string::npos) << rest;
  fs::remove_all(scratch);
}

// ---------------------------------------------------------------------------------------------
// SIGINT / SIGTERM during a solve.

/// Starts an impossible solve (ANYmal against the chimney, 60 s budget), waits until the
/// solver has done a few iterations (-v prints one line each), sends `signal_number`, and
/// checks that the run stops, exits 1 and writes a complete result marked interrupted.
void InterruptSolve(int signal_number) {
  const fs::path scratch = ScratchDir();
  const fs::path out_dir = scratch / "result";
  const fs::path err = scratch / "stderr.txt";
  const std::string problem = std::string(TOWR_SOURCE_DIR) + "/problems/anymal_flat.yaml";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::freopen("/dev/null", "w", stdout);
    std::freopen(err.c_str(), "w", stderr);
    execl(TOWR_CLI_PATH, TOWR_CLI_PATH, "solve", problem.c_str(), "-v", "-o", out_dir.c_str(),
          "--set", "terrain=chimney", "--set", "goal.base.pos=[3.0,0,nominal]", "--set",
          "solver.max_cpu_time=60", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Wait (at most 60 s) for the third iteration line, then signal.
  const auto start = Clock::now();
  bool iterating = false;
  while (!iterating && Clock::now() - start < std::chrono::seconds(60)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    iterating = ReadAll(err).find("\n     3 ") != std::string::npos;
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) FAIL() << "the solve ended before the signal";
  }
  ASSERT_TRUE(iterating) << ReadAll(err);
  kill(pid, signal_number);
  // It must end soon after (one iteration); the guard kills it after 60 s.
  int status = 0;
  const auto signalled = Clock::now();
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (Clock::now() - signalled > std::chrono::seconds(60)) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      FAIL() << "the solve did not stop within 60 s of the signal";
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(WIFEXITED(status)) << "died of the signal instead of stopping";
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string summary = ReadAll(out_dir / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"interrupted\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"converged\": false"), std::string::npos) << summary;
  for (const char* file : {"trajectory.csv", "phases.csv", "problem.yaml"}) {
    EXPECT_GT(fs::file_size(out_dir / file), 0u) << file;
  }
  for (const auto& entry : fs::directory_iterator(out_dir)) {
    EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << entry.path();
  }
  EXPECT_NE(ReadAll(err).find("FAILED: interrupted"), std::string::npos) << ReadAll(err);
  fs::remove_all(scratch);
}

TEST(Interrupt, SigintStopsTheSolveAndWritesTheIterate) { InterruptSolve(SIGINT); }
TEST(Interrupt, SigtermStopsTheSolveAndWritesTheIterate) { InterruptSolve(SIGTERM); }

}  // namespace
}  // namespace towr
