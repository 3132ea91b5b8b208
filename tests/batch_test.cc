// Batch solving (lib/batch): the summary table, the worker pool with failing, crashing and
// timed-out workers (a fake worker script stands in for towr-cli, so no solve is needed),
// --resume, --merge, and `towr-cli batch` on two small real problems.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "batch/batch_runner.h"
#include "batch/summary_table.h"
#include "output/writers.h"
#include "verify/verify.h"
#include "test_files.h"

#ifndef TOWR_SOURCE_DIR
#error "TOWR_SOURCE_DIR must be set by tests/CMakeLists.txt"
#endif

namespace towr {
namespace {

namespace fs = std::filesystem;
using testing::ReadAll;
using testing::WriteAll;

const fs::path kSource(TOWR_SOURCE_DIR);



BatchRow SampleRow() {
  BatchRow r;
  r.name = "anymal_flat";
  r.problem = "problems/anymal_flat.yaml";
  r.result_dir = "anymal_flat";
  r.formulation = "srbd_phase";
  r.robot = "anymal";
  r.terrain = "flat";
  r.status = "Solve_Succeeded";
  r.converged = true;
  r.iterations = 19;
  r.solve_time_s = 0.862;
  r.n_variables = 1608;
  r.n_constraints = 2712;
  r.max_constraint_violation = 6.38e-12;
  r.verify = "pass";
  r.exit_code = 0;
  r.wall_time_s = 1.25;
  r.note = "converged; plan passed the independent physics check";
  return r;
}

TEST(BatchSummary, CsvRoundTripWithQuotingAndEmptyFields) {
  BatchRow a = SampleRow();
  BatchRow b;
  b.name = "broken";
  b.problem = "x,y.yaml";
  b.status = batch_status::kKilled;
  b.note = "worker killed by signal 9 (\"Killed\"), see\nsolve.log";
  const std::string csv = BatchRowsToCsv({a, b});
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "name,formulation,robot,terrain,status,converged,iterations,solve_time_s,n_variables,"
            "n_constraints,max_constraint_violation,verify,exit_code,wall_time_s,problem,"
            "result_dir,note");
  EXPECT_NE(csv.find("\"x,y.yaml\""), std::string::npos) << csv;
  const std::vector<BatchRow> back = ParseBatchCsv(csv, "summary.csv");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].name, a.name);
  EXPECT_EQ(back[0].converged, std::optional<bool>(true));
  EXPECT_EQ(back[0].iterations, std::optional<int>(19));
  EXPECT_NEAR(*back[0].solve_time_s, 0.862, 1e-12);
  EXPECT_NEAR(*back[0].max_constraint_violation, 6.38e-12, 1e-20);
  EXPECT_EQ(back[0].verify, "pass");
  EXPECT_TRUE(back[0].Ok());
  EXPECT_EQ(back[1].problem, b.problem);
  EXPECT_EQ(back[1].note, b.note);
  EXPECT_FALSE(back[1].converged.has_value());
  EXPECT_FALSE(back[1].iterations.has_value());
  EXPECT_FALSE(back[1].exit_code.has_value());
  EXPECT_FALSE(back[1].Ok());
  // Writing what was read gives the same text.
  EXPECT_EQ(BatchRowsToCsv(back), csv);
}

TEST(BatchSummary, ParseErrorsNameFileAndColumn) {
  auto message = [](const std::string& text) {
    try {
      ParseBatchCsv(text, "s.csv");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("name,formulation\nx,y\n").find("missing required column 'status'"),
            std::string::npos);
  EXPECT_NE(message("name,status\n\"x,ok\n").find("unterminated"), std::string::npos);
  EXPECT_NE(message("name,status,iterations\nx,ok,many\n").find("column 'iterations'"),
            std::string::npos);
  EXPECT_NE(message("name,status\nx,ok,extra\n").find("expected 2 fields"), std::string::npos);
  EXPECT_NE(message("name,status,converged\nx,ok,maybe\n").find("converged"), std::string::npos);
  EXPECT_NE(message("").find("s.csv"), std::string::npos);
}

TEST(BatchSummary, MarkdownTableAndCounts) {
  BatchRow ok = SampleRow();
  BatchRow no = SampleRow();
  no.name = "anymal_gap";
  no.status = "Maximum_CpuTime_Exceeded";
  no.converged = false;
  no.verify = "FAIL";
  no.note = "did not converge | CPU limit";
  BatchRow timeout;
  timeout.name = "slow";
  timeout.status = batch_status::kTimeout;
  timeout.note = "killed after 5 s";
  const std::string md = BatchRowsToMarkdown({ok, no, timeout}, "Batch summary");
  EXPECT_EQ(md.rfind("# Batch summary\n\n3 problems: 1 ok (converged and verified), 1 not "
                     "converged, 1 timeout\n",
                     0),
            0u)
      << md;
  EXPECT_NE(md.find("| anymal_flat | srbd_phase | anymal | flat | Solve_Succeeded | yes | 19 | "
                    "0.86 | 1608 | 2712 | 6.38e-12 | pass |  |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("did not converge \\| CPU limit"), std::string::npos) << md;
  EXPECT_NE(md.find("| slow |"), std::string::npos);
}

/// A fake towr-cli: `fake solve PROBLEM -o DIR --no-render [--set ...]`. It acts on the
/// problem's file name: ok_* write a converged result, fail_* a non-converged one, crash_*
/// kill themselves with SIGSEGV, hang_* sleep, bad_* report bad input, silent_* exit 0
/// without a result; every call is appended to calls.txt.
class BatchRunnerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("towr_batch_test_" + std::to_string(getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "problems");

    SolveSummary s;
    s.status = "Solve_Succeeded";
    s.converged = true;
    s.iterations = 6;
    s.solve_time_s = 0.1;
    s.n_variables = 10;
    s.n_constraints = 20;
    s.formulation = "srbd_phase";
    s.robot = "monoped";
    s.terrain = "flat";
    s.message = "converged";
    VerifyReport pass;
    pass.passed = true;
    WriteAll(dir_ / "ok.json", SummaryToJson(s, &pass));
    s.status = "Maximum_Iterations_Exceeded";
    s.converged = false;
    s.message = "did not converge";
    VerifyReport fail;
    fail.passed = false;
    fail.failures = {"goal error 0.3 m > 0.02 m"};
    WriteAll(dir_ / "fail.json", SummaryToJson(s, &fail));

    fake_ = dir_ / "fake-towr-cli";
    WriteAll(fake_, "#!/bin/sh\n"
                    "echo \"$*\" >> '" + (dir_ / "calls.txt").string() + "'\n"
                    "out=\"$4\"\n"
                    "case \"$(basename \"$2\")\" in\n"
                    "  ok_*) for f in trajectory.csv phases.csv problem.yaml; do echo x > \"$out/$f\"; done\n"
                    "        cp '" + (dir_ / "ok.json").string() + "' \"$out/summary.json\"; echo done; exit 0;;\n"
                    "  fail_*) for f in trajectory.csv phases.csv problem.yaml; do echo x > \"$out/$f\"; done\n"
                    "        cp '" + (dir_ / "fail.json").string() + "' \"$out/summary.json\"\n"
                    "        echo 'FAILED: did not converge' >&2; exit 1;;\n"
                    "  crash_*) kill -SEGV $$;;\n"
                    "  hang_*) exec sleep 120;;\n"
                    "  bad_*) echo 'error: x.yaml:3:7: goal.base.pos: expected 3 numbers' >&2; exit 2;;\n"
                    "  silent_*) exit 0;;\n"
                    "esac\n"
                    "exit 3\n");
    chmod(fake_.c_str(), 0755);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// A loadable problem file named `file` (problem name = file stem).
  std::string Problem(const std::string& file) const {
    const fs::path p = dir_ / "problems" / (file + ".yaml");
    std::string text = ReadAll(kSource / "problems" / "hopper_flat.yaml");
    const size_t at = text.find("name: hopper_flat");
    text.replace(at, 17, "name: " + file);
    WriteAll(p, text);
    return p.string();
  }

  BatchOptions Options(int jobs) const {
    BatchOptions o;
    o.executable = fake_.string();
    o.output_dir = (dir_ / "out").string();
    o.jobs = jobs;
    return o;
  }

  int Calls() const {
    const std::string c = ReadAll(dir_ / "calls.txt");
    return static_cast<int>(std::count(c.begin(), c.end(), '\n'));
  }

  fs::path dir_, fake_;
};

TEST_F(BatchRunnerTest, EveryOutcomeStaysInItsOwnRow) {
  const std::vector<std::string> problems = {
      Problem("ok_a"),     Problem("crash_b"), Problem("hang_c"),
      Problem("fail_d"),   Problem("bad_e"),   (dir_ / "missing.yaml").string(),
      Problem("silent_f"), Problem("ok_g")};
  BatchOptions o = Options(3);
  o.timeout_s = 2;
  o.overrides = {"solver.max_iter=50"};
  int finished = 0, started = 0;
  std::set<std::string> seen_running;
  const std::vector<BatchRow> rows = RunBatch(problems, o, [&](const BatchEvent& e) {
    if (e.kind == BatchEvent::Kind::kFinished) ++finished;
    if (e.kind == BatchEvent::Kind::kStarted) ++started;
    EXPECT_LE(static_cast<int>(e.running.size()), 3);
    EXPECT_EQ(e.total, 8);
    for (const auto& n : e.running) seen_running.insert(n);
  });
  EXPECT_EQ(finished, 8);
  EXPECT_EQ(started, 7);  // not for the missing file
  ASSERT_EQ(rows.size(), 8u);
  // Rows in command-line order, whatever the order of completion.
  EXPECT_EQ(rows[0].name, "ok_a");
  EXPECT_EQ(rows[0].status, "Solve_Succeeded");
  EXPECT_TRUE(rows[0].Ok());
  EXPECT_EQ(rows[0].exit_code, std::optional<int>(0));
  EXPECT_EQ(rows[0].robot, "monoped");
  EXPECT_TRUE(rows[0].wall_time_s.has_value());

  EXPECT_EQ(rows[1].status, batch_status::kKilled);
  EXPECT_NE(rows[1].note.find("signal 11"), std::string::npos) << rows[1].note;
  EXPECT_FALSE(rows[1].exit_code.has_value());
  EXPECT_EQ(rows[1].formulation, "srbd_phase");  // from the problem file

  EXPECT_EQ(rows[2].status, batch_status::kTimeout);
  EXPECT_NE(rows[2].note.find("timeout"), std::string::npos) << rows[2].note;

  EXPECT_EQ(rows[3].status, "Maximum_Iterations_Exceeded");
  EXPECT_EQ(rows[3].converged, std::optional<bool>(false));
  EXPECT_EQ(rows[3].verify, "FAIL");
  EXPECT_EQ(rows[3].exit_code, std::optional<int>(1));
  EXPECT_NE(rows[3].note.find("goal error"), std::string::npos) << rows[3].note;

  EXPECT_EQ(rows[4].status, batch_status::kBadInput);
  EXPECT_NE(rows[4].note.find("goal.base.pos: expected 3 numbers"), std::string::npos)
      << rows[4].note;

  EXPECT_EQ(rows[5].name, "missing");
  EXPECT_EQ(rows[5].status, batch_status::kBadInput);
  EXPECT_NE(rows[5].note.find("missing.yaml"), std::string::npos) << rows[5].note;

  EXPECT_EQ(rows[6].status, batch_status::kNoResult);
  EXPECT_EQ(rows[7].status, "Solve_Succeeded");

  // Workers got the documented command line, --set included, and wrote their logs.
  const std::string calls = ReadAll(dir_ / "calls.txt");
  EXPECT_NE(calls.find("solve " + problems[0] + " -o " + (dir_ / "out" / "ok_a").string() +
                       " --no-render --set solver.max_iter=50"),
            std::string::npos)
      << calls;
  EXPECT_EQ(ReadAll(dir_ / "out" / "ok_a" / "solve.log"), "done\n");
  EXPECT_GE(seen_running.size(), 2u);

  // The summary files exist and hold every row.
  const std::vector<BatchRow> csv = ReadBatchCsv((dir_ / "out" / "summary.csv").string());
  ASSERT_EQ(csv.size(), 8u);
  EXPECT_EQ(csv[2].status, batch_status::kTimeout);
  const std::string md = ReadAll(dir_ / "out" / "summary.md");
  EXPECT_NE(md.find("8 problems: 2 ok"), std::string::npos) << md;
}

TEST_F(BatchRunnerTest, SummaryIsRewrittenAfterEveryProblem) {
  BatchOptions o = Options(1);
  o.timeout_s = 1;
  std::vector<std::string> seen;
  RunBatch({Problem("ok_a"), Problem("hang_b")}, o, [&](const BatchEvent& e) {
    if (e.kind == BatchEvent::Kind::kStarted && e.done == 1) {
      for (const BatchRow& r : ReadBatchCsv((dir_ / "out" / "summary.csv").string())) {
        seen.push_back(r.status);
      }
    }
  });
  EXPECT_EQ(seen, (std::vector<std::string>{"Solve_Succeeded", batch_status::kPending}));
  const auto rows = ReadBatchCsv((dir_ / "out" / "summary.csv").string());
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].status, batch_status::kTimeout);
}

TEST_F(BatchRunnerTest, StaleResultsAreNotReadAsNew) {
  const std::string p = Problem("crash_x");
  fs::create_directories(dir_ / "out" / "crash_x");
  fs::copy_file(dir_ / "ok.json", dir_ / "out" / "crash_x" / "summary.json");
  const auto rows = RunBatch({p}, Options(1));
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].status, batch_status::kKilled);
  EXPECT_FALSE(fs::exists(dir_ / "out" / "crash_x" / "summary.json"));
}

TEST_F(BatchRunnerTest, ResumeKeepsCompleteResultsOnly) {
  const std::vector<std::string> problems = {Problem("ok_a"), Problem("crash_b"),
                                             Problem("fail_c")};
  RunBatch(problems, Options(2));
  EXPECT_EQ(Calls(), 3);
  BatchOptions o = Options(2);
  o.resume = true;
  int resumed = 0;
  const auto rows = RunBatch(problems, o, [&](const BatchEvent& e) {
    if (e.kind == BatchEvent::Kind::kFinished && e.resumed) ++resumed;
  });
  EXPECT_EQ(Calls(), 4);  // only the crashed one again
  EXPECT_EQ(resumed, 2);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].status, "Solve_Succeeded");
  EXPECT_NE(rows[0].note.find("--resume"), std::string::npos);
  EXPECT_EQ(rows[1].status, batch_status::kKilled);
  EXPECT_EQ(rows[2].status, "Maximum_Iterations_Exceeded");  // complete, so kept
  // Without --resume everything runs again.
  RunBatch(problems, Options(2));
  EXPECT_EQ(Calls(), 7);
}

TEST_F(BatchRunnerTest, NamesAreUniqueAndSafe) {
  const std::string a = Problem("ok_a");
  const fs::path copy = dir_ / "ok_a_copy.yaml";
  fs::copy_file(a, copy);  // same problem name "ok_a"
  const auto names = BatchNames({a, copy.string(), a, (dir_ / "no such.yaml").string()}, {});
  EXPECT_EQ(names, (std::vector<std::string>{"ok_a", "ok_a_2", "ok_a_3", "no_such"}));
}

TEST_F(BatchRunnerTest, MergeJoinsBatchesAndSolveDirectories) {
  BatchOptions first = Options(2);
  first.output_dir = (dir_ / "host1").string();
  RunBatch({Problem("ok_a"), Problem("fail_b")}, first);
  BatchOptions second = Options(1);
  second.output_dir = (dir_ / "host2").string();
  RunBatch({Problem("ok_c")}, second);
  // A directory of plain `solve` results, one of which never finished.
  fs::create_directories(dir_ / "solves" / "ok_d");
  fs::create_directories(dir_ / "solves" / "crashed_e");
  fs::copy_file(dir_ / "ok.json", dir_ / "solves" / "ok_d" / "summary.json");
  WriteAll(dir_ / "solves" / "crashed_e" / "solve.log", "internal error: out of memory\n");
  fs::create_directories(dir_ / "solves" / "not_a_result");  // ignored: no result files

  const std::string out = (dir_ / "merged").string();
  const auto rows = MergeBatchInputs(
      {(dir_ / "host1").string(), (dir_ / "host2").string(), (dir_ / "solves").string(),
       (dir_ / "solves" / "ok_d").string()},
      out);
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(rows[0].name, "ok_a");
  EXPECT_EQ(rows[0].result_dir, "../host1/ok_a");
  EXPECT_EQ(rows[1].status, "Maximum_Iterations_Exceeded");
  EXPECT_EQ(rows[2].name, "ok_c");
  EXPECT_EQ(rows[3].name, "crashed_e");
  EXPECT_EQ(rows[3].status, batch_status::kNoResult);
  EXPECT_NE(rows[3].note.find("out of memory"), std::string::npos) << rows[3].note;
  EXPECT_EQ(rows[4].name, "ok_d");
  EXPECT_TRUE(rows[4].Ok());
  EXPECT_EQ(rows[4].result_dir, "../solves/ok_d");
  EXPECT_EQ(rows[5].name, "ok_d");

  EXPECT_THROW(MergeBatchInputs({(dir_ / "nope").string()}, out), std::runtime_error);
  EXPECT_THROW(MergeBatchInputs({(dir_ / "problems").string()}, out), std::runtime_error);
}

TEST_F(BatchRunnerTest, BadOptionsThrow) {
  BatchOptions o = Options(0);
  EXPECT_THROW(RunBatch({}, o), std::invalid_argument);
  o = Options(1);
  o.executable.clear();
  EXPECT_THROW(RunBatch({}, o), std::invalid_argument);
  o = Options(1);
  WriteAll(dir_ / "file", "x");
  o.output_dir = (dir_ / "file" / "sub").string();
  EXPECT_THROW(RunBatch({Problem("ok_a")}, o), std::runtime_error);
  o = Options(1);
  o.executable = (dir_ / "no-such-binary").string();
  const auto rows = RunBatch({Problem("ok_a")}, o);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_FALSE(rows[0].Ok());
}

// --- the real binary ---------------------------------------------------------------------

struct CliRun {
  int exit_code = -1;
  std::string out, err;
};

CliRun RunCli(const fs::path& dir, const std::string& args) {
  const std::string cmd = "cd '" + kSource.string() + "' && '" + std::string(TOWR_CLI_PATH) +
                          "' " + args + " >'" + (dir / "o.txt").string() + "' 2>'" +
                          (dir / "e.txt").string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ReadAll(dir / "o.txt"),
          ReadAll(dir / "e.txt")};
}

TEST_F(BatchRunnerTest, CliSolvesTwoProblemsWithTwoWorkers) {
  const fs::path out = dir_ / "cli";
  const CliRun r = RunCli(dir_, "batch problems/hopper_flat.yaml problems/hyq_walk_flat.yaml -j 2 -o '" +
                                    out.string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("2 problems: 2 ok (converged and verified)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| hopper_flat | srbd_phase | monoped | flat | Solve_Succeeded | yes |"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.err.find("[2/2] "), std::string::npos) << r.err;  // progress lines
  const auto rows = ReadBatchCsv((out / "summary.csv").string());
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].name, "hyq_walk_flat");
  EXPECT_EQ(rows[1].n_variables, std::optional<int>(1332));
  EXPECT_TRUE(IsCompleteResult((out / "hopper_flat").string()));

  // One bad problem among good ones: its row says so, the others are solved, exit 1.
  const CliRun bad = RunCli(dir_, "batch problems/hopper_flat.yaml tests/data/bad/unknown_key.yaml -o '" +
                                      (dir_ / "cli_bad").string() + "' -q");
  EXPECT_EQ(bad.exit_code, 1) << bad.out << bad.err;
  EXPECT_EQ(bad.out, "");
  const auto bad_rows = ReadBatchCsv((dir_ / "cli_bad" / "summary.csv").string());
  ASSERT_EQ(bad_rows.size(), 2u);
  EXPECT_TRUE(bad_rows[0].Ok());
  EXPECT_EQ(bad_rows[1].status, batch_status::kBadInput);
  EXPECT_NE(bad_rows[1].note.find("unknown_key.yaml"), std::string::npos) << bad_rows[1].note;

  // --merge of both: exit 1 (one row is not ok), 4 rows.
  const CliRun merged = RunCli(dir_, "batch --merge '" + out.string() + "' '" +
                                         (dir_ / "cli_bad").string() + "' -o '" +
                                         (dir_ / "merged").string() + "'");
  EXPECT_EQ(merged.exit_code, 1) << merged.err;
  EXPECT_NE(merged.out.find("4 problems: 3 ok"), std::string::npos) << merged.out;
}

TEST_F(BatchRunnerTest, CliRejectsBadArguments) {
  EXPECT_EQ(RunCli(dir_, "batch").exit_code, 2);
  EXPECT_EQ(RunCli(dir_, "batch problems/hopper_flat.yaml -j 0").exit_code, 2);
  EXPECT_EQ(RunCli(dir_, "batch problems/hopper_flat.yaml --timeout -1").exit_code, 2);
  const CliRun r = RunCli(dir_, "batch --merge '" + (dir_ / "nope").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no such directory"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace towr
