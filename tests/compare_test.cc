// Golden-file comparison (lib/compare): tolerances, what counts as a difference, bad input,
// and the `towr-cli compare` exit codes. Uses the stored golden tests/golden/hopper_flat as
// real data; nothing here solves a problem.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "compare/compare.h"
#include "problem/input_error.h"
#include "test_files.h"

#ifndef TOWR_SOURCE_DIR
#error "TOWR_SOURCE_DIR must be set by tests/CMakeLists.txt"
#endif

namespace towr {
namespace {

namespace fs = std::filesystem;
using testing::ReadAll;
using testing::WriteAll;

const fs::path kGolden = fs::path(TOWR_SOURCE_DIR) / "tests" / "golden" / "hopper_flat";



/// Replaces field `col` (0-based) of line `line` (1-based) of a CSV file.
std::string EditField(const fs::path& file, int line, int col, const std::string& value) {
  std::istringstream in(ReadAll(file));
  std::string out, l, old;
  for (int n = 1; std::getline(in, l); ++n) {
    if (n == line) {
      std::vector<std::string> f;
      std::stringstream ss(l);
      std::string x;
      while (std::getline(ss, x, ',')) f.push_back(x);
      if (!l.empty() && l.back() == ',') f.push_back("");
      old = f.at(static_cast<size_t>(col));
      f[static_cast<size_t>(col)] = value;
      l.clear();
      for (size_t i = 0; i < f.size(); ++i) l += (i ? "," : "") + f[i];
    }
    out += l + "\n";
  }
  WriteAll(file, out);
  return old;
}

class CompareTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::is_directory(kGolden)) << kGolden;
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("towr_compare_test_" + std::to_string(getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    copy_ = dir_ / "copy";
    fs::copy(kGolden, copy_, fs::copy_options::recursive);
  }
  void TearDown() override { fs::remove_all(dir_); }

  int Cli(const std::string& args, std::string* out = nullptr) const {
    const fs::path o = dir_ / "out.txt";
    const std::string cmd = "'" + std::string(TOWR_CLI_PATH) + "' compare " + args + " >'" +
                            o.string() + "' 2>&1 </dev/null";
    const int status = std::system(cmd.c_str());
    if (out) *out = ReadAll(o);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  fs::path dir_, copy_;
};

TEST(CompareTolerances, GlobMatch) {
  EXPECT_TRUE(GlobMatch("*_f?", "LF_fx"));
  EXPECT_TRUE(GlobMatch("*_f?", "F_fz"));
  EXPECT_FALSE(GlobMatch("*_f?", "LF_fxx"));
  EXPECT_TRUE(GlobMatch("base_w?", "base_wx"));
  EXPECT_FALSE(GlobMatch("base_w?", "base_wdx"));
  EXPECT_TRUE(GlobMatch("*", ""));
  EXPECT_TRUE(GlobMatch("a*b*c", "axxbyyc"));
  EXPECT_FALSE(GlobMatch("a*b*c", "axxbyy"));
  EXPECT_TRUE(GlobMatch("t", "t"));
  EXPECT_FALSE(GlobMatch("t", "t_start"));
}

TEST(CompareTolerances, DefaultsPerColumnClass) {
  const auto cols = DefaultColumnTolerances();
  EXPECT_DOUBLE_EQ(ToleranceFor(cols, "base_x").atol, 2e-3);
  EXPECT_DOUBLE_EQ(ToleranceFor(cols, "LF_z").atol, 2e-3);
  EXPECT_DOUBLE_EQ(ToleranceFor(cols, "base_yaw").atol, 2e-3);
  EXPECT_DOUBLE_EQ(ToleranceFor(cols, "base_vy").atol, 1e-2);
  EXPECT_DOUBLE_EQ(ToleranceFor(cols, "base_wz").atol, 1e-2);
  EXPECT_DOUBLE_EQ(ToleranceFor(cols, "base_wdz").atol, 5e-2);
  EXPECT_DOUBLE_EQ(ToleranceFor(cols, "base_az").rtol, 2e-2);
  EXPECT_DOUBLE_EQ(ToleranceFor(cols, "RH_fz").atol, 1.0);
  EXPECT_DOUBLE_EQ(ToleranceFor(cols, "RH_fz").rtol, 1e-2);
  EXPECT_DOUBLE_EQ(ToleranceFor(cols, "RH_vz").atol, 1e-2);
  EXPECT_DOUBLE_EQ(ToleranceFor(cols, "RH_contact").atol, 0);
  EXPECT_DOUBLE_EQ(ToleranceFor(cols, "t_end").atol, 1e-3);
  EXPECT_DOUBLE_EQ(ToleranceFor(cols, "foothold_z").atol, 2e-3);
  EXPECT_DOUBLE_EQ(ToleranceFor(cols, "cop_y").atol, 2e-3);
  EXPECT_DOUBLE_EQ(ToleranceFor(cols, "unknown_column_q").atol, 0);
}

TEST(CompareTolerances, ParseColumnTolerance) {
  ColumnTolerance c = ParseColumnTolerance("base_z=1e-3");
  EXPECT_EQ(c.pattern, "base_z");
  EXPECT_DOUBLE_EQ(c.tol.atol, 1e-3);
  EXPECT_DOUBLE_EQ(c.tol.rtol, 0);
  c = ParseColumnTolerance("*_f?=2,0.01");
  EXPECT_EQ(c.pattern, "*_f?");
  EXPECT_DOUBLE_EQ(c.tol.atol, 2);
  EXPECT_DOUBLE_EQ(c.tol.rtol, 0.01);
  for (const char* bad : {"base_z", "=1", "base_z=", "base_z=abc", "base_z=-1", "x=1,y"}) {
    EXPECT_THROW(ParseColumnTolerance(bad), std::invalid_argument) << bad;
  }
}

TEST_F(CompareTest, CopyIsSame) {
  const CompareReport r = CompareResultDirs(copy_.string(), kGolden.string());
  EXPECT_TRUE(r.Same());
  EXPECT_EQ(r.n_cell_differences, 0);
  EXPECT_GT(r.trajectory_rows, 100);
  EXPECT_GT(r.phase_rows, 0);
  EXPECT_EQ(CompareVerdict(r, "a", "b").rfind("SAME: a matches b", 0), 0u);
}

TEST_F(CompareTest, OneCentimetreIsADifferenceOneMillimetreIsNot) {
  const fs::path traj = copy_ / "trajectory.csv";
  const std::string old = EditField(traj, 51, 1, "0");  // base_x at line 51
  const double x = std::stod(old);
  EditField(traj, 51, 1, std::to_string(x + 0.001));
  EXPECT_TRUE(CompareResultDirs(copy_.string(), kGolden.string()).Same());

  EditField(traj, 51, 1, std::to_string(x + 0.01));
  const CompareReport r = CompareResultDirs(copy_.string(), kGolden.string());
  EXPECT_FALSE(r.Same());
  EXPECT_EQ(r.n_cell_differences, 1);
  EXPECT_TRUE(r.mismatches.empty());
  ASSERT_EQ(r.first_cells.size(), 1u);
  EXPECT_EQ(r.first_cells[0].file, "trajectory.csv");
  EXPECT_EQ(r.first_cells[0].line, 51);
  EXPECT_EQ(r.first_cells[0].column, "base_x");
  EXPECT_EQ(r.first_cells[0].golden, old);
  EXPECT_NEAR(r.first_cells[0].abs_diff, 0.01, 1e-6);
  EXPECT_DOUBLE_EQ(r.first_cells[0].allowed, 2e-3);
  EXPECT_EQ(r.first_cells[0].row.rfind("t = ", 0), 0u);
  ASSERT_EQ(r.columns.size(), 1u);
  EXPECT_EQ(r.columns[0].count, 1);
  const std::string verdict = CompareVerdict(r, "a", "b");
  EXPECT_EQ(verdict.rfind("DIFFERENT: a vs b: 1 value outside tolerance in 1 column (base_x)", 0),
            0u)
      << verdict;
}

TEST_F(CompareTest, RoundingIsNotADifference) {
  // Every number of trajectory.csv rounded to 7 significant digits (as a different printf or
  // a last-bits change in the solver would do): still the same.
  std::istringstream in(ReadAll(copy_ / "trajectory.csv"));
  std::string line, out;
  std::getline(in, line);
  out = line + "\n";
  int changed = 0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string field, row;
    while (std::getline(ss, field, ',')) {
      char buf[64];
      std::snprintf(buf, sizeof(buf), "%.7g", std::stod(field));
      changed += field != buf;
      row += (row.empty() ? "" : ",") + std::string(buf);
    }
    out += row + "\n";
  }
  WriteAll(copy_ / "trajectory.csv", out);
  EXPECT_GT(changed, 100);
  EXPECT_TRUE(CompareResultDirs(copy_.string(), kGolden.string()).Same());
}

TEST_F(CompareTest, ContactFlagAndPhaseStructureAreExact) {
  const fs::path traj = copy_ / "trajectory.csv";
  std::string header;
  std::getline(std::istringstream(ReadAll(traj)) >> std::ws, header);
  const size_t n_cols = static_cast<size_t>(std::count(header.begin(), header.end(), ',')) + 1;
  const std::string old = EditField(traj, 2, static_cast<int>(n_cols) - 1, "x");  // F_contact
  EditField(traj, 2, static_cast<int>(n_cols) - 1, old == "1" ? "0" : "1");
  CompareReport r = CompareResultDirs(copy_.string(), kGolden.string());
  EXPECT_EQ(r.n_cell_differences, 1);
  EXPECT_EQ(r.first_cells.at(0).column, "F_contact");

  fs::copy_file(kGolden / "trajectory.csv", traj, fs::copy_options::overwrite_existing);
  EditField(copy_ / "phases.csv", 2, 2, "x");  // contact of the first phase: not a number
  r = CompareResultDirs(copy_.string(), kGolden.string());
  EXPECT_EQ(r.n_cell_differences, 1);
  EXPECT_EQ(r.first_cells.at(0).file, "phases.csv");
}

TEST_F(CompareTest, StructureDifferencesAreReported) {
  // One row fewer, and one column renamed.
  const fs::path traj = copy_ / "trajectory.csv";
  std::string text = ReadAll(traj);
  text.erase(text.rfind('\n', text.size() - 2) + 1);
  text.replace(text.find("base_y"), 6, "base_q");
  WriteAll(traj, text);
  const CompareReport r = CompareResultDirs(copy_.string(), kGolden.string());
  EXPECT_FALSE(r.Same());
  std::string all;
  for (const auto& m : r.mismatches) all += m + "\n";
  EXPECT_NE(all.find("column 'base_y' of the golden is missing"), std::string::npos) << all;
  EXPECT_NE(all.find("column 'base_q' is not in the golden"), std::string::npos) << all;
  EXPECT_NE(all.find("rows, golden has"), std::string::npos) << all;
}

TEST_F(CompareTest, SummaryFieldsAndIterationMargin) {
  const fs::path s = copy_ / "summary.json";
  const std::string text = ReadAll(s);
  const size_t at = text.find("\"iterations\": ");
  ASSERT_NE(at, std::string::npos);
  const int golden_it = std::stoi(text.substr(at + 14));
  auto with_iterations = [&](int it) {
    std::string t = text;
    const size_t end = t.find(',', at);
    t.replace(at, end - at, "\"iterations\": " + std::to_string(it));
    WriteAll(s, t);
  };
  with_iterations(golden_it + 3);  // within max(3, 10 %)
  EXPECT_TRUE(CompareResultDirs(copy_.string(), kGolden.string()).Same());
  with_iterations(golden_it + 20);
  CompareReport r = CompareResultDirs(copy_.string(), kGolden.string());
  ASSERT_EQ(r.mismatches.size(), 1u);
  EXPECT_NE(r.mismatches[0].find("iterations"), std::string::npos);
  CompareOptions wide;
  wide.iterations_abs = 50;
  EXPECT_TRUE(CompareResultDirs(copy_.string(), kGolden.string(), wide).Same());

  std::string t = text;
  t.replace(t.find("Solve_Succeeded"), 15, "Maximum_Iterations_Exceeded");
  t.replace(t.find("\"converged\": true"), 17, "\"converged\": false");
  t.replace(t.find("\"solve_time_s\": "), 16, "\"solve_time_s\": 99");  // ignored
  WriteAll(s, t);
  r = CompareResultDirs(copy_.string(), kGolden.string());
  ASSERT_EQ(r.mismatches.size(), 2u);
  EXPECT_NE(r.mismatches[0].find("status"), std::string::npos);
  EXPECT_NE(r.mismatches[1].find("converged"), std::string::npos);
}

TEST_F(CompareTest, BadInputThrowsInputError) {
  EXPECT_THROW(CompareResultDirs((dir_ / "nope").string(), kGolden.string()), InputError);
  fs::remove(copy_ / "phases.csv");
  EXPECT_THROW(CompareResultDirs(copy_.string(), kGolden.string()), InputError);
  fs::copy_file(kGolden / "phases.csv", copy_ / "phases.csv");
  WriteAll(copy_ / "trajectory.csv", "t,base_x\n0,1\n0.01\n");
  try {
    CompareResultDirs(copy_.string(), kGolden.string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("trajectory.csv"), std::string::npos);
  }
  WriteAll(copy_ / "trajectory.csv", ReadAll(kGolden / "trajectory.csv"));
  WriteAll(copy_ / "summary.json", "{not json");
  EXPECT_THROW(CompareResultDirs(copy_.string(), kGolden.string()), InputError);
}

TEST_F(CompareTest, CliExitCodes) {
  std::string out;
  EXPECT_EQ(Cli("'" + copy_.string() + "' '" + kGolden.string() + "'", &out), 0) << out;
  EXPECT_NE(out.find("SAME: "), std::string::npos) << out;

  const fs::path traj = copy_ / "trajectory.csv";
  const double z = std::stod(EditField(traj, 31, 3, "0"));  // base_z
  EditField(traj, 31, 3, std::to_string(z - 0.01));
  EXPECT_EQ(Cli("'" + copy_.string() + "' '" + kGolden.string() + "'", &out), 1) << out;
  EXPECT_NE(out.find("DIFFERENT: "), std::string::npos) << out;
  EXPECT_NE(out.find("trajectory.csv line 31"), std::string::npos) << out;
  EXPECT_NE(out.find("base_z"), std::string::npos) << out;
  // Looser tolerances accept it.
  EXPECT_EQ(Cli("'" + copy_.string() + "' '" + kGolden.string() + "' --atol 0.02", &out), 0) << out;
  EXPECT_EQ(Cli("'" + copy_.string() + "' '" + kGolden.string() + "' --tol base_z=0.011", &out), 0)
      << out;
  EXPECT_EQ(Cli("-q '" + copy_.string() + "' '" + kGolden.string() + "'", &out), 1) << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;

  EXPECT_EQ(Cli("'" + (dir_ / "missing").string() + "' '" + kGolden.string() + "'", &out), 2);
  EXPECT_NE(out.find("no such result directory"), std::string::npos) << out;
  EXPECT_EQ(Cli("'" + copy_.string() + "' '" + kGolden.string() + "' --tol base_z", &out), 2);
  EXPECT_NE(out.find("PATTERN=ATOL"), std::string::npos) << out;
  EXPECT_EQ(Cli("'" + copy_.string() + "'", &out), 2);
}

}  // namespace
}  // namespace towr
