#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "output/summary.h"
#include "output/trajectory.h"
#include "output/writers.h"
#include "verify/verify.h"
#include "test_files.h"

namespace towr {
namespace {

namespace fs = std::filesystem;
using testing::ReadAll;

/// A fresh, empty directory per test, removed at the end of the test.
class ScopedTestDir {
 public:
  ScopedTestDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("towr_output_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScopedTestDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};


/// A trajectory whose numbers exercise the formatting (fractions, tiny, large, negative).
Trajectory MakeTrajectory(bool with_cop) {
  Trajectory traj;
  traj.foot_names = {"L", "R"};
  for (int k = 0; k < 7; ++k) {
    TrajectorySample s;
    s.t = 0.01 * k;
    const double a = 1.0 / 3.0 + k;
    s.base_pos = Eigen::Vector3d(a, -a * 1e-7, 12345.678901234 + k);
    s.base_rpy = Eigen::Vector3d(std::sin(a), std::cos(a), -std::sqrt(2.0) * k);
    s.base_lin_vel = Eigen::Vector3d(1e-12 * a, 0.0, -0.0);
    s.base_ang_vel = Eigen::Vector3d(M_PI, -M_E, 1e9 / 7.0);
    s.base_lin_acc = Eigen::Vector3d(0.1, 0.2, 0.3) * a;
    s.base_ang_acc = Eigen::Vector3d(-9.80665, 1e-300, 1e300);
    for (int i = 0; i < 2; ++i) {
      FootSample f;
      f.pos = Eigen::Vector3d(0.3 * i, -0.1, 1.0 / 7.0) * a;
      f.vel = Eigen::Vector3d(2.0 / 3.0, -1.0 / 9.0, 5.5) * k;
      f.force = Eigen::Vector3d(1.5, -2.25, 147.09975) * (i + 1);
      f.contact = (k + i) % 3 != 0;
      s.feet.push_back(f);
    }
    s.has_cop = with_cop;
    s.cop = Eigen::Vector2d(0.123456789123, -a);
    traj.samples.push_back(s);
  }
  return traj;
}

void ExpectNear9(double expected, double actual, const std::string& what) {
  // "%.9g" keeps 9 significant digits: relative rounding error <= 5e-9.
  EXPECT_LE(std::abs(expected - actual), 5e-9 * std::abs(expected)) << what;
}

void ExpectNear9(const Eigen::VectorXd& e, const Eigen::VectorXd& a, const std::string& what) {
  ASSERT_EQ(e.size(), a.size());
  for (int i = 0; i < e.size(); ++i) ExpectNear9(e[i], a[i], what + "[" + std::to_string(i) + "]");
}

std::string ErrorOf(const std::string& text) {
  try {
    ParseTrajectoryCsv(text, "bad.csv");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(TrajectoryColumns, ExactNames) {
  const std::vector<std::string> expected = {
      "t",       "base_x",  "base_y",   "base_z",   "base_roll", "base_pitch", "base_yaw",
      "base_vx", "base_vy", "base_vz",  "base_wx",  "base_wy",   "base_wz",    "base_ax",
      "base_ay", "base_az", "base_wdx", "base_wdy", "base_wdz",  "LF_x",       "LF_y",
      "LF_z",    "LF_vx",   "LF_vy",    "LF_vz",    "LF_fx",     "LF_fy",      "LF_fz",
      "LF_contact", "RH_x", "RH_y",     "RH_z",     "RH_vx",     "RH_vy",      "RH_vz",
      "RH_fx",   "RH_fy",   "RH_fz",    "RH_contact"};
  EXPECT_EQ(TrajectoryColumns({"LF", "RH"}, false), expected);
  std::vector<std::string> with_cop = expected;
  with_cop.push_back("cop_x");
  with_cop.push_back("cop_y");
  EXPECT_EQ(TrajectoryColumns({"LF", "RH"}, true), with_cop);
  EXPECT_EQ(TrajectoryColumns({}, false).size(), 19u);
}

TEST(TrajectoryCsv, HeaderIsExact) {
  Trajectory traj;
  traj.foot_names = {"F"};
  const std::string csv = TrajectoryToCsv(traj);
  EXPECT_EQ(csv,
            "t,base_x,base_y,base_z,base_roll,base_pitch,base_yaw,base_vx,base_vy,base_vz,"
            "base_wx,base_wy,base_wz,base_ax,base_ay,base_az,base_wdx,base_wdy,base_wdz,"
            "F_x,F_y,F_z,F_vx,F_vy,F_vz,F_fx,F_fy,F_fz,F_contact\n");
}

TEST(TrajectoryCsv, RowFormatting) {
  Trajectory traj;
  traj.foot_names = {"F"};
  TrajectorySample s;
  s.t = 0.1;
  s.base_pos = Eigen::Vector3d(1.0 / 3.0, 2.0, -0.0);
  s.feet.resize(1);
  s.feet[0].contact = true;
  s.feet[0].force.z() = 294.1995;
  traj.samples.push_back(s);
  const std::string csv = TrajectoryToCsv(traj);
  const std::string row = csv.substr(csv.find('\n') + 1);
  EXPECT_EQ(row, "0.1,0.333333333,2,-0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,294.1995,1\n");
}

TEST(TrajectoryCsv, RoundTrip) {
  for (bool with_cop : {false, true}) {
    const Trajectory traj = MakeTrajectory(with_cop);
    const std::string csv = TrajectoryToCsv(traj);
    const Trajectory back = ParseTrajectoryCsv(csv, "mem.csv");
    EXPECT_EQ(back.foot_names, traj.foot_names);
    ASSERT_EQ(back.samples.size(), traj.samples.size());
    for (size_t k = 0; k < traj.samples.size(); ++k) {
      const auto& a = traj.samples[k];
      const auto& b = back.samples[k];
      const std::string row = "row " + std::to_string(k) + " ";
      ExpectNear9(a.t, b.t, row + "t");
      ExpectNear9(a.base_pos, b.base_pos, row + "base_pos");
      ExpectNear9(a.base_rpy, b.base_rpy, row + "base_rpy");
      ExpectNear9(a.base_lin_vel, b.base_lin_vel, row + "base_lin_vel");
      ExpectNear9(a.base_ang_vel, b.base_ang_vel, row + "base_ang_vel");
      ExpectNear9(a.base_lin_acc, b.base_lin_acc, row + "base_lin_acc");
      ExpectNear9(a.base_ang_acc, b.base_ang_acc, row + "base_ang_acc");
      ASSERT_EQ(b.feet.size(), 2u);
      for (int i = 0; i < 2; ++i) {
        ExpectNear9(a.feet[i].pos, b.feet[i].pos, row + "pos");
        ExpectNear9(a.feet[i].vel, b.feet[i].vel, row + "vel");
        ExpectNear9(a.feet[i].force, b.feet[i].force, row + "force");
        EXPECT_EQ(a.feet[i].contact, b.feet[i].contact) << row;
      }
      EXPECT_EQ(b.has_cop, with_cop);
      if (with_cop) ExpectNear9(a.cop, b.cop, row + "cop");
    }
    // Writing what was read gives the same bytes (deterministic output).
    EXPECT_EQ(TrajectoryToCsv(back), csv);
  }
}

TEST(TrajectoryCsv, FileRoundTripAndColumnOrderFree) {
  const ScopedTestDir scoped;
  const fs::path& dir = scoped.path();
  const Trajectory traj = MakeTrajectory(true);
  const std::string path = (dir / "trajectory.csv").string();
  WriteFileAtomic(path, TrajectoryToCsv(traj));
  const Trajectory back = ReadTrajectoryCsv(path);
  EXPECT_EQ(TrajectoryToCsv(back), TrajectoryToCsv(traj));

  // Columns are found by name: swapping two columns (header and data) reads the same.
  const std::string text = "base_x,t,base_y,base_z,base_roll,base_pitch,base_yaw,base_vx,base_vy,"
                           "base_vz,base_wx,base_wy,base_wz,base_ax,base_ay,base_az,base_wdx,"
                           "base_wdy,base_wdz,extra\n"
                           "5,0.5,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,7\n";
  const Trajectory swapped = ParseTrajectoryCsv(text, "swapped.csv");
  ASSERT_EQ(swapped.samples.size(), 1u);
  EXPECT_EQ(swapped.samples[0].t, 0.5);
  EXPECT_EQ(swapped.samples[0].base_pos.x(), 5.0);
  EXPECT_TRUE(swapped.foot_names.empty());
  EXPECT_FALSE(swapped.samples[0].has_cop);
}

TEST(TrajectoryCsv, MalformedInputNamesLineAndColumn) {
  const std::string csv = TrajectoryToCsv(MakeTrajectory(false));
  std::vector<std::string> lines;
  std::istringstream in(csv);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  auto join = [](const std::vector<std::string>& ls) {
    std::string out;
    for (const auto& l : ls) out += l + "\n";
    return out;
  };

  {  // Wrong field count on line 3.
    auto ls = lines;
    ls[2] = ls[2].substr(0, ls[2].rfind(','));
    const std::string err = ErrorOf(join(ls));
    EXPECT_NE(err.find("bad.csv"), std::string::npos) << err;
    EXPECT_NE(err.find("line 3"), std::string::npos) << err;
    EXPECT_NE(err.find("expected 39 fields, got 38"), std::string::npos) << err;
  }
  {  // Non-number in base_y on line 2.
    auto ls = lines;
    std::vector<std::string> f;
    std::stringstream ss(ls[1]);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    f[2] = "abc";
    std::string row;
    for (size_t i = 0; i < f.size(); ++i) row += (i ? "," : "") + f[i];
    ls[1] = row;
    const std::string err = ErrorOf(join(ls));
    EXPECT_NE(err.find("line 2"), std::string::npos) << err;
    EXPECT_NE(err.find("column 'base_y'"), std::string::npos) << err;
    EXPECT_NE(err.find("'abc' is not a number"), std::string::npos) << err;
  }
  {  // Contact flag that is not 0/1 on line 4.
    auto ls = lines;
    ls[3] = ls[3].substr(0, ls[3].rfind(',')) + ",2";
    const std::string err = ErrorOf(join(ls));
    EXPECT_NE(err.find("line 4"), std::string::npos) << err;
    EXPECT_NE(err.find("column 'R_contact'"), std::string::npos) << err;
  }
  {  // Missing required column.
    auto ls = lines;
    ls[0].replace(ls[0].find("L_fz"), 4, "L_qq");
    const std::string err = ErrorOf(join(ls));
    EXPECT_NE(err.find("line 1"), std::string::npos) << err;
    EXPECT_NE(err.find("missing required column 'L_fz'"), std::string::npos) << err;
  }
  {  // Empty line in the middle.
    auto ls = lines;
    ls[4] = "";
    const std::string err = ErrorOf(join(ls));
    EXPECT_NE(err.find("line 5"), std::string::npos) << err;
  }
  EXPECT_NE(ErrorOf("").find("empty file"), std::string::npos);
  // A missing file names the path.
  try {
    ReadTrajectoryCsv("/nonexistent/dir/trajectory.csv");
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/trajectory.csv"), std::string::npos);
  }
}

TEST(PhasesCsv, WriteExactAndRoundTrip) {
  Trajectory traj;
  traj.foot_names = {"LF", "RF"};
  traj.phases.push_back({0, 0, true, 0.0, 0.4, Eigen::Vector3d(0.34, 0.19, 0.0)});
  traj.phases.push_back({0, 1, false, 0.4, 0.7, Eigen::Vector3d::Zero()});
  traj.phases.push_back({1, 0, true, 0.0, 1.0 / 3.0, Eigen::Vector3d(0.34, -0.19, 0.125)});
  const std::string csv = PhasesToCsv(traj);
  EXPECT_EQ(csv,
            "foot,phase,contact,t_start,t_end,foothold_x,foothold_y,foothold_z\n"
            "LF,0,1,0,0.4,0.34,0.19,0\n"
            "LF,1,0,0.4,0.7,,,\n"
            "RF,0,1,0,0.333333333,0.34,-0.19,0.125\n");
  const ScopedTestDir scoped;
  const fs::path& dir = scoped.path();
  const std::string path = (dir / "phases.csv").string();
  WriteFileAtomic(path, csv);
  const std::vector<PhaseRecord> back = ReadPhasesCsv(path, traj.foot_names);
  ASSERT_EQ(back.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(back[k].foot, traj.phases[k].foot);
    EXPECT_EQ(back[k].index, traj.phases[k].index);
    EXPECT_EQ(back[k].contact, traj.phases[k].contact);
    ExpectNear9(traj.phases[k].t_start, back[k].t_start, "t_start");
    ExpectNear9(traj.phases[k].t_end, back[k].t_end, "t_end");
    ExpectNear9(traj.phases[k].foothold, back[k].foothold, "foothold");
  }
  // Unknown foot name.
  try {
    ParsePhasesCsv(csv, "p.csv", {"LF"});
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string err = e.what();
    EXPECT_NE(err.find("line 4"), std::string::npos) << err;
    EXPECT_NE(err.find("unknown foot 'RF'"), std::string::npos) << err;
  }
  // A stance phase needs a foothold.
  EXPECT_THROW(ParsePhasesCsv("foot,phase,contact,t_start,t_end,foothold_x,foothold_y,foothold_z\n"
                              "LF,0,1,0,0.4,,,\n",
                              "p.csv", {"LF"}),
               std::runtime_error);
  Trajectory bad = traj;
  bad.phases[0].foot = 5;
  EXPECT_THROW(PhasesToCsv(bad), std::out_of_range);
}

SolveSummary MakeSummary() {
  SolveSummary s;
  s.status = "Solve_Succeeded";
  s.converged = true;
  s.iterations = 42;
  s.objective = 1.25;
  s.solve_time_s = 0.5;
  s.n_variables = 1234;
  s.n_constraints = 987;
  s.max_constraint_violation = 1e-7;
  s.n_jacobian_nonzeros = 5678;
  s.eval_time_s = 0.125;
  s.formulation = "srbd_phase";
  s.robot = "biped";
  s.terrain = "gap";
  s.towr_cli_version = "0.1.0";
  s.ipopt_version = "3.11.9";
  s.message = "solved in 42 iterations";
  s.solves = {{"stage 0: smoothed terrain, gait 'walk'", "Solve_Succeeded", 30, 0.375, 900, 5000},
              {"stage 1: real terrain, without swing clearance", "Solve_Succeeded", 12, 0.125,
               987, 5678}};
  return s;
}

TEST(SummaryJson, HasEveryKeyInOrder) {
  VerifyReport v;
  v.passed = false;
  v.failures = {"linear SRBD residual RMS 3.41 m/s^2 > 2 m/s^2"};
  v.n_samples = 101;
  v.lin_residual_rms = 3.41;
  v.max_penetration_foot = "LF";
  v.sim_rot_drift = std::numeric_limits<double>::quiet_NaN();
  v.sim_pos_drift = std::numeric_limits<double>::infinity();
  const std::string text = SummaryToJson(MakeSummary(), &v);
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
  const std::vector<std::string> top = {
      "status",        "converged",   "iterations",    "objective",
      "solve_time_s",  "n_variables", "n_constraints", "max_constraint_violation",
      "n_jacobian_nonzeros", "eval_time_s",
      "formulation",   "robot",       "terrain",       "towr_cli_version",
      "ipopt_version", "message",     "solves",        "verify"};
  std::vector<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
  EXPECT_EQ(keys, top);
  const std::vector<std::string> verify_keys = {
      "passed",          "failures",           "n_samples",
      "lin_residual_rms", "lin_residual_max",  "ang_residual_rms",
      "ang_residual_max", "max_penetration",   "max_penetration_t",
      "max_penetration_foot", "max_pulling_force", "max_friction_violation",
      "max_normal_force_excess", "max_swing_force", "max_stance_slip",
      "max_stance_height_error", "max_range_of_motion_violation", "goal_error",
      "omega_inconsistency", "acceleration_inconsistency", "sim_pos_drift", "sim_rot_drift"};
  keys.clear();
  for (auto it = j["verify"].begin(); it != j["verify"].end(); ++it) keys.push_back(it.key());
  EXPECT_EQ(keys, verify_keys);
  EXPECT_EQ(j["status"], "Solve_Succeeded");
  EXPECT_EQ(j["converged"], true);
  EXPECT_EQ(j["iterations"], 42);
  ASSERT_EQ(j["solves"].size(), 2u);
  keys.clear();
  for (auto it = j["solves"][1].begin(); it != j["solves"][1].end(); ++it)
    keys.push_back(it.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"stage", "status", "iterations", "solve_time_s",
                                            "n_constraints", "n_jacobian_nonzeros"}));
  EXPECT_EQ(j["solves"][0]["stage"], "stage 0: smoothed terrain, gait 'walk'");
  EXPECT_EQ(j["solves"][1]["iterations"], 12);
  EXPECT_EQ(j["solves"][1]["n_jacobian_nonzeros"], 5678);
  EXPECT_EQ(j["verify"]["failures"][0], "linear SRBD residual RMS 3.41 m/s^2 > 2 m/s^2");
  EXPECT_TRUE(j["verify"]["sim_rot_drift"].is_null());
  EXPECT_TRUE(j["verify"]["sim_pos_drift"].is_null());
  // Pretty-printed with 2 spaces.
  const std::string start = "{\n  \"status\": \"Solve_Succeeded\",\n  \"converged\": true,\n";
  EXPECT_EQ(text.substr(0, start.size()), start);
}

TEST(SummaryJson, NullVerifyAndRoundTrip) {
  SolveSummary s = MakeSummary();
  s.objective = std::numeric_limits<double>::quiet_NaN();
  const nlohmann::json j = nlohmann::json::parse(SummaryToJson(s, nullptr));
  EXPECT_TRUE(j["verify"].is_null());
  EXPECT_TRUE(j["objective"].is_null());

  const ScopedTestDir scoped;
  const fs::path& dir = scoped.path();
  const std::string path = (dir / "summary.json").string();
  VerifyReport v;
  v.passed = true;
  v.n_samples = 7;
  v.lin_residual_rms = 0.125;
  v.max_penetration_t = 1.5;
  v.max_penetration_foot = "RH";
  v.sim_rot_drift = 3e-5;
  v.failures = {"a", "b"};
  WriteFileAtomic(path, SummaryToJson(MakeSummary(), &v));
  VerifyReport back_v;
  const SolveSummary back = ReadSummaryJson(path, &back_v);
  EXPECT_EQ(back.status, "Solve_Succeeded");
  EXPECT_TRUE(back.converged);
  EXPECT_EQ(back.iterations, 42);
  EXPECT_EQ(back.n_variables, 1234);
  EXPECT_EQ(back.n_constraints, 987);
  EXPECT_DOUBLE_EQ(back.max_constraint_violation, 1e-7);
  EXPECT_EQ(back.n_jacobian_nonzeros, 5678);
  EXPECT_DOUBLE_EQ(back.eval_time_s, 0.125);
  EXPECT_EQ(back.ipopt_version, "3.11.9");
  EXPECT_EQ(back.message, "solved in 42 iterations");
  EXPECT_TRUE(back_v.passed);
  EXPECT_EQ(back_v.n_samples, 7);
  EXPECT_DOUBLE_EQ(back_v.lin_residual_rms, 0.125);
  EXPECT_DOUBLE_EQ(back_v.max_penetration_t, 1.5);
  EXPECT_EQ(back_v.max_penetration_foot, "RH");
  EXPECT_DOUBLE_EQ(back_v.sim_rot_drift, 3e-5);
  EXPECT_EQ(back_v.failures, v.failures);
  ASSERT_EQ(back.solves.size(), 2u);
  EXPECT_EQ(back.solves[0].stage, "stage 0: smoothed terrain, gait 'walk'");
  EXPECT_EQ(back.solves[0].status, "Solve_Succeeded");
  EXPECT_EQ(back.solves[0].iterations, 30);
  EXPECT_DOUBLE_EQ(back.solves[0].solve_time_s, 0.375);
  EXPECT_EQ(back.solves[0].n_constraints, 900);
  EXPECT_EQ(back.solves[1].n_jacobian_nonzeros, 5678);

  // A summary written before `solves` existed reads with none; a malformed one is an error
  // naming the key.
  nlohmann::ordered_json old = nlohmann::ordered_json::parse(SummaryToJson(MakeSummary(), &v));
  old.erase("solves");
  WriteFileAtomic(path, old.dump(2));
  EXPECT_TRUE(ReadSummaryJson(path).solves.empty());
  old["solves"] = nlohmann::ordered_json::array({{{"stage", "stage 1"}, {"status", "x"}}});
  WriteFileAtomic(path, old.dump(2));
  try {
    ReadSummaryJson(path);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'solves[0].iterations': missing"), std::string::npos)
        << e.what();
  }
  old["solves"] = 3;
  WriteFileAtomic(path, old.dump(2));
  EXPECT_THROW(ReadSummaryJson(path), std::runtime_error);

  WriteFileAtomic(path, SummaryToJson(s, nullptr));
  EXPECT_TRUE(std::isnan(ReadSummaryJson(path).objective));
  WriteFileAtomic(path, "{\"status\": 3}");
  try {
    ReadSummaryJson(path);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'status'"), std::string::npos) << e.what();
  }
  WriteFileAtomic(path, "{not json");
  EXPECT_THROW(ReadSummaryJson(path), std::runtime_error);
}

TEST(WriteFileAtomic, LeavesNoTemporaryFile) {
  const ScopedTestDir scoped;
  const fs::path& dir = scoped.path();
  const std::string path = (dir / "out.txt").string();
  WriteFileAtomic(path, "first\n");
  WriteFileAtomic(path, "second\n");
  EXPECT_EQ(ReadAll(path), "second\n");
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"out.txt"});

  // Failure: the target is a directory, so the rename fails; the error names the path and the
  // temporary file is removed.
  fs::create_directories(dir / "sub" / "child");
  try {
    WriteFileAtomic((dir / "sub").string(), "x");
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "sub").string()), std::string::npos);
  }
  names.clear();
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"out.txt", "sub"}));
  EXPECT_THROW(WriteFileAtomic("/nonexistent/dir/x.txt", "x"), std::runtime_error);
}

}  // namespace
}  // namespace towr
