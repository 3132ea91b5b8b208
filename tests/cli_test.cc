// The towr-cli executable: exit codes, messages and the commands that need no solve
// (--version, --help, list, validate, verify of bad directories, unknown commands).
// Runs the built binary (TOWR_CLI_PATH) through the shell; nothing here solves a problem.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include "test_files.h"

#ifndef TOWR_CLI_PATH
#error "TOWR_CLI_PATH must point at the towr-cli binary (set by tests/CMakeLists.txt)"
#endif

namespace {

namespace fs = std::filesystem;
using towr::testing::ReadAll;
using towr::testing::WriteAll;

struct CliRun {
  int exit_code = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};



class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("towr_cli_test_" + std::to_string(getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Runs `towr-cli <args>` (args are passed through the shell as written).
  CliRun Run(const std::string& args) const {
    const fs::path out = dir_ / "stdout.txt";
    const fs::path err = dir_ / "stderr.txt";
    const std::string cmd = "'" + std::string(TOWR_CLI_PATH) + "' " + args + " >'" +
                            out.string() + "' 2>'" + err.string() + "' </dev/null";
    const int status = std::system(cmd.c_str());
    CliRun run;
    run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    run.out = ReadAll(out);
    run.err = ReadAll(err);
    return run;
  }

  fs::path dir_;
};

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "in: " << (haystack)

TEST_F(CliTest, VersionNamesProgramAndIpopt) {
  const CliRun r = Run("--version");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("towr-cli ", 0), 0u) << r.out;
  EXPECT_CONTAINS(r.out, "(Ipopt ");
}

TEST_F(CliTest, HelpListsEverySubcommand) {
  const CliRun r = Run("--help");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* cmd : {"solve", "batch", "render", "verify", "compare", "validate", "list"}) {
    EXPECT_CONTAINS(r.out, cmd);
  }
}

TEST_F(CliTest, SubcommandHelpExitsZero) {
  const CliRun r = Run("solve --help");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_CONTAINS(r.out, "--set");
  EXPECT_CONTAINS(r.out, "--no-render");
}

TEST_F(CliTest, NoCommandExits2) {
  const CliRun r = Run("");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_CONTAINS(r.err, "no command");
}

TEST_F(CliTest, UnknownSubcommandExits2AndNamesIt) {
  const CliRun r = Run("frobnicate x.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_CONTAINS(r.err, "unknown command 'frobnicate'");
}

TEST_F(CliTest, ParseErrorsExit2) {
  EXPECT_EQ(Run("solve").exit_code, 2);                       // PROBLEM missing
  EXPECT_EQ(Run("solve p.yaml -q -v").exit_code, 2);          // exclusive flags
  EXPECT_EQ(Run("solve p.yaml --render --no-render").exit_code, 2);
  EXPECT_EQ(Run("validate a.yaml b.yaml").exit_code, 2);      // extra argument
  EXPECT_EQ(Run("list robots --bogus").exit_code, 2);
}

TEST_F(CliTest, ListRobotsShowsPresetsWithFeet) {
  const CliRun r = Run("list robots");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_CONTAINS(r.out, "anymal");
  EXPECT_CONTAINS(r.out, "monoped");
  EXPECT_CONTAINS(r.out, "4 feet");
}

TEST_F(CliTest, ListTablesAreCaseInsensitive) {
  const CliRun terrains = Run("list TERRAINS");
  EXPECT_EQ(terrains.exit_code, 0) << terrains.err;
  EXPECT_CONTAINS(terrains.out, "gap");
  const CliRun gaits = Run("list gaits");
  EXPECT_EQ(gaits.exit_code, 0) << gaits.err;
  EXPECT_CONTAINS(gaits.out, "trot");
  const CliRun formulations = Run("list formulations");
  EXPECT_EQ(formulations.exit_code, 0) << formulations.err;
  EXPECT_CONTAINS(formulations.out, "srbd_phase");
}

TEST_F(CliTest, ListUnknownTableExits2) { EXPECT_EQ(Run("list pets").exit_code, 2); }

TEST_F(CliTest, ValidateGoodProblemPrintsSummary) {
  WriteAll(dir_ / "ok.yaml", "name: cli_ok\nrobot: anymal\nterrain: flat\nduration: 2.0\n");
  const CliRun r = Run("validate '" + (dir_ / "ok.yaml").string() + "' --set duration=3");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_CONTAINS(r.out, "ok: cli_ok (srbd_phase, robot anymal with 4 feet, terrain flat, T = 3 s)");
}

TEST_F(CliTest, ValidateUnknownKeyExits2WithLocation) {
  const fs::path file = dir_ / "bad.yaml";
  WriteAll(file, "robot: anymal\nduraton: 3.0\n");
  const CliRun r = Run("validate '" + file.string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_CONTAINS(r.err, "error: " + file.string() + ":2:1:");
  EXPECT_CONTAINS(r.err, "did you mean 'duration'");
}

TEST_F(CliTest, ValidateBadOverrideExits2WithLocation) {
  WriteAll(dir_ / "ok.yaml", "robot: anymal\n");
  const CliRun r = Run("validate '" + (dir_ / "ok.yaml").string() + "' --set duration=-1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_CONTAINS(r.err, "--set:1:");
}

TEST_F(CliTest, ValidateRejectsWhatSolveCannotDo) {
  WriteAll(dir_ / "ok.yaml", "robot: anymal\n");
  // zmp_vertex cannot plan a flight phase (the LIPM needs a support at every instant).
  const CliRun zmp = Run("validate '" + (dir_ / "ok.yaml").string() +
                         "' --set formulation=zmp_vertex --set gait.pattern=bound");
  EXPECT_EQ(zmp.exit_code, 2);
  EXPECT_CONTAINS(zmp.err, "gait: zmp_vertex: no foot is in contact");
  const CliRun exact = Run("validate '" + (dir_ / "ok.yaml").string() + "' --set solver.hessian=exact");
  EXPECT_EQ(exact.exit_code, 2);
  EXPECT_CONTAINS(exact.err, "solver.hessian");
}

TEST_F(CliTest, ValidateAndSolveRefuseAGoalTheFeetCannotReach) {
  // A level ANYmal 0.6 m above the stairs' top tread with its front feet over the drop to 0 m
  // (the sweep's stairs x = 2.4): the box allows 0.2 m between the feet, the ground 0.4 m.
  WriteAll(dir_ / "stairs.yaml",
           "robot: anymal\nterrain: stairs\nduration: 2.4\n"
           "goal:\n  base: {pos: [2.4, 0, nominal]}\n");
  const CliRun v = Run("validate '" + (dir_ / "stairs.yaml").string() + "'");
  EXPECT_EQ(v.exit_code, 2);
  EXPECT_CONTAINS(v.err, "stairs.yaml:5:15: goal.base.pos: the task cannot be solved");
  EXPECT_CONTAINS(v.err, "RF [");
  const fs::path out = dir_ / "result";
  const CliRun s = Run("solve '" + (dir_ / "stairs.yaml").string() + "' -q -o '" + out.string() + "'");
  EXPECT_EQ(s.exit_code, 2);
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  // Left free to pitch, the goal is left to the solver.
  EXPECT_EQ(Run("validate '" + (dir_ / "stairs.yaml").string() + "' --set goal.free=[z,pitch]")
                .exit_code,
            0);
}

TEST_F(CliTest, ValidateMissingFileExits2) {
  const CliRun r = Run("validate '" + (dir_ / "nope.yaml").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_CONTAINS(r.err, "nope.yaml");
}

TEST_F(CliTest, SolveBadProblemExits2AndWritesNothing) {
  WriteAll(dir_ / "bad.yaml", "robot: anymal\nduraton: 3.0\n");
  const fs::path out = dir_ / "result";
  const CliRun r = Run("solve '" + (dir_ / "bad.yaml").string() + "' -q -o '" + out.string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CliTest, VerifyMissingDirectoryExits2) {
  const CliRun r = Run("verify '" + (dir_ / "no_such_result").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_CONTAINS(r.err, "no_such_result");
}

TEST_F(CliTest, VerifyMissingOrMalformedFilesExit2) {
  const fs::path result = dir_ / "result";
  fs::create_directories(result);
  WriteAll(result / "problem.yaml", "robot: monoped\nterrain: flat\n");
  const CliRun missing = Run("verify '" + result.string() + "'");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_CONTAINS(missing.err, "trajectory.csv");

  WriteAll(result / "trajectory.csv", "t,base_x\n0,not_a_number\n");
  const CliRun malformed = Run("verify '" + result.string() + "'");
  EXPECT_EQ(malformed.exit_code, 2);
  EXPECT_CONTAINS(malformed.err, "trajectory.csv");
}

}  // namespace
