#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "output/trajectory.h"
#include "robots/robot_model.h"
#include "terrain/terrain.h"
#include "verify/verify.h"

namespace towr {
namespace {

using Eigen::Vector3d;

/// h(x, y) = slope_x * x + height (flat if slope_x = 0). Only the three virtual functions;
/// the verifier builds its normal and tangents from the gradient itself.
class TestPlaneTerrain : public Terrain {
 public:
  TestPlaneTerrain(double height, double slope_x, double friction)
      : Terrain(friction), height_(height), slope_x_(slope_x) {}
  double Height(double x, double) const override { return height_ + slope_x_ * x; }
  Eigen::Vector2d Gradient(double, double) const override { return {slope_x_, 0.0}; }
  Eigen::Matrix2d Hessian(double, double) const override { return Eigen::Matrix2d::Zero(); }

 private:
  double height_, slope_x_;
};

constexpr double kMass = 30.0;
constexpr double kBaseHeight = 0.45;

Problem MakeQuadrupedProblem() {
  Problem p;
  p.name = "verify_test";
  p.robot.name = "test_quad";
  p.robot.mass = kMass;
  p.robot.inertia_B = Eigen::Vector3d(1.0, 2.0, 2.5).asDiagonal();
  const char* names[] = {"LF", "RF", "LH", "RH"};
  const double sx[] = {0.3, 0.3, -0.3, -0.3};
  const double sy[] = {0.2, -0.2, 0.2, -0.2};
  for (int i = 0; i < 4; ++i) {
    FootModel f;
    f.name = names[i];
    f.nominal_B = Vector3d(sx[i], sy[i], -kBaseHeight);
    f.range_of_motion = Vector3d(0.15, 0.1, 0.1);
    p.robot.feet.push_back(f);
  }
  p.robot.max_normal_force = 1000;
  p.goal.base.pos = Vector3d(0, 0, kBaseHeight);
  p.goal.base.z_nominal = false;
  p.goal.free = {"z"};
  return p;
}

Eigen::Matrix3d Rpy(const Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vector3d::UnitX()))
      .toRotationMatrix();
}

/// Base at rest at (0, 0, z0), feet on flat ground under their nominal positions, each foot
/// carrying m g / 4: satisfies SRBD exactly.
Trajectory MakeStanding(const Problem& p, double duration = 1.0, double dt = 0.01) {
  Trajectory traj;
  for (const auto& f : p.robot.feet) traj.foot_names.push_back(f.name);
  const int n = static_cast<int>(std::lround(duration / dt));
  for (int k = 0; k <= n; ++k) {
    TrajectorySample s;
    s.t = k * dt;
    s.base_pos = Vector3d(0, 0, kBaseHeight);
    for (const auto& fm : p.robot.feet) {
      FootSample f;
      f.pos = Vector3d(fm.nominal_B.x(), fm.nominal_B.y(), 0.0);
      f.force = Vector3d(0, 0, kMass * kGravity / 4);
      f.contact = true;
      s.feet.push_back(f);
    }
    traj.samples.push_back(s);
  }
  return traj;
}

bool ReportHas(const VerifyReport& r, const std::string& text) {
  return std::any_of(r.failures.begin(), r.failures.end(),
                     [&](const std::string& f) { return f.find(text) != std::string::npos; });
}

std::string AllFailures(const VerifyReport& r) {
  std::string s;
  for (const auto& f : r.failures) s += f + "\n";
  return s;
}

const TestPlaneTerrain kFlat(0.0, 0.0, 0.5);

TEST(Verify, StandingPasses) {
  const Problem p = MakeQuadrupedProblem();
  const Trajectory traj = MakeStanding(p);
  const VerifyReport r = Verify(p, kFlat, traj);
  EXPECT_TRUE(r.passed) << AllFailures(r);
  EXPECT_EQ(r.n_samples, 101);
  EXPECT_LT(r.lin_residual_max, 1e-12);
  EXPECT_LT(r.ang_residual_max, 1e-12);
  EXPECT_EQ(r.max_penetration, 0.0);
  EXPECT_EQ(r.max_penetration_foot, "");
  EXPECT_EQ(r.max_pulling_force, 0.0);
  EXPECT_EQ(r.max_friction_violation, 0.0);
  EXPECT_EQ(r.max_swing_force, 0.0);
  EXPECT_EQ(r.max_stance_slip, 0.0);
  EXPECT_EQ(r.max_range_of_motion_violation, 0.0);
  EXPECT_LT(r.goal_error, 1e-12);
  EXPECT_LT(r.omega_inconsistency, 1e-12);
  EXPECT_LT(r.sim_pos_drift, 1e-9);
  EXPECT_LT(r.sim_rot_drift, 1e-9);
}

TEST(Verify, VerticalSinusoidWithMatchingForcesPasses) {
  const Problem p = MakeQuadrupedProblem();
  Trajectory traj = MakeStanding(p, 2.0);
  const double amp = 0.03, w = 2 * M_PI;
  for (auto& s : traj.samples) {
    s.base_pos.z() = kBaseHeight + amp * std::sin(w * s.t);
    s.base_lin_vel.z() = amp * w * std::cos(w * s.t);
    s.base_lin_acc.z() = -amp * w * w * std::sin(w * s.t);
    for (auto& f : s.feet) f.force.z() = kMass * (kGravity + s.base_lin_acc.z()) / 4;
  }
  const VerifyReport r = Verify(p, kFlat, traj);
  EXPECT_TRUE(r.passed) << AllFailures(r);
  EXPECT_LT(r.lin_residual_max, 1e-12);
  EXPECT_LT(r.ang_residual_max, 1e-12);
  // The simulation interpolates forces linearly between 10 ms samples; on average the chord
  // of a sinusoid overshoots it by (w dt)^2/12, so the simulated z gains
  // (w dt)^2/12 * (z(T) - z(0) - v(0) T) = (w dt)^2/12 * amp w T (T = 2 s) ~ 1.2e-4 m.
  const double eps = std::pow(w * 0.01, 2) / 12;
  EXPECT_NEAR(r.sim_pos_drift, eps * amp * w * 2.0, 1e-5);
  EXPECT_LT(r.sim_rot_drift, 1e-9);
}

/// Constant roll rate about the body x axis (a principal axis) with a fixed yaw and pitch:
/// omega_W = roll_dot * R e_x is constant and needs no torque; feet fixed symmetric about the CoM.
Trajectory MakeRolling(const Problem& p, double roll_rate) {
  Trajectory traj = MakeStanding(p, 1.0);
  const double yaw = 0.3, pitch = 0.2;
  for (auto& s : traj.samples) {
    s.base_rpy = Vector3d(roll_rate * s.t, pitch, yaw);
    s.base_ang_vel = roll_rate * (Rpy(s.base_rpy) * Vector3d::UnitX());
  }
  return traj;
}

TEST(Verify, ConstantRotationAboutPrincipalAxisPasses) {
  Problem p = MakeQuadrupedProblem();
  // The body rolls over fixed feet, out of their boxes: range of motion reported only here.
  p.verify.range_of_motion = std::numeric_limits<double>::infinity();
  const Trajectory traj = MakeRolling(p, 0.5);
  // omega is the same at every sample although the Euler angles change.
  EXPECT_LT((traj.samples.front().base_ang_vel - traj.samples.back().base_ang_vel).norm(), 1e-12);
  const VerifyReport r = Verify(p, kFlat, traj);
  EXPECT_TRUE(r.passed) << AllFailures(r);
  EXPECT_LT(r.lin_residual_max, 1e-12);
  EXPECT_LT(r.ang_residual_max, 1e-12);
  EXPECT_LT(r.omega_inconsistency, 1e-9);
  EXPECT_LT(r.sim_pos_drift, 1e-9);
  EXPECT_LT(r.sim_rot_drift, 1e-9);
  // The body rolls 0.5 rad over fixed feet: outside the range-of-motion box.
  EXPECT_GT(r.max_range_of_motion_violation, 0.0);
}

TEST(Verify, BallisticFlightWithSpinPasses) {
  Problem p = MakeQuadrupedProblem();
  const double z0 = 1.5, vz0 = 1.0, yaw_rate = 2.0;
  Trajectory traj = MakeStanding(p, 0.5);
  for (auto& s : traj.samples) {
    s.base_pos = Vector3d(0.2 * s.t, 0, z0 + vz0 * s.t - 0.5 * kGravity * s.t * s.t);
    s.base_lin_vel = Vector3d(0.2, 0, vz0 - kGravity * s.t);
    s.base_lin_acc = Vector3d(0, 0, -kGravity);
    s.base_rpy = Vector3d(0, 0, yaw_rate * s.t);
    s.base_ang_vel = Vector3d(0, 0, yaw_rate);
    for (int i = 0; i < 4; ++i) {
      s.feet[i].pos = s.base_pos + Rpy(s.base_rpy) * p.robot.feet[i].nominal_B;
      s.feet[i].force.setZero();
      s.feet[i].contact = false;
    }
  }
  p.goal.base.pos = Vector3d(0.1, 0, 0);
  const VerifyReport r = Verify(p, kFlat, traj);
  EXPECT_TRUE(r.passed) << AllFailures(r);
  EXPECT_LT(r.lin_residual_max, 1e-12);
  EXPECT_LT(r.ang_residual_max, 1e-12);
  EXPECT_LT(r.sim_pos_drift, 1e-9);
  EXPECT_LT(r.sim_rot_drift, 1e-9);
}

TEST(Verify, PerturbedForcesFailWithLinearResidual) {
  const Problem p = MakeQuadrupedProblem();
  Trajectory traj = MakeStanding(p);
  for (auto& s : traj.samples) s.feet[0].force.x() += 100.0;  // 100 N / 30 kg = 3.33 m/s^2
  const VerifyReport r = Verify(p, kFlat, traj);
  EXPECT_FALSE(r.passed);
  EXPECT_NEAR(r.lin_residual_rms, 100.0 / kMass, 1e-9);
  EXPECT_NEAR(r.lin_residual_max, 100.0 / kMass, 1e-9);
  EXPECT_TRUE(ReportHas(r, "linear SRBD residual RMS 3.33 m/s^2 > 2 m/s^2")) << AllFailures(r);
  // 100 N sideways on 73.5 N normal force with mu = 0.5.
  EXPECT_NEAR(r.max_friction_violation, 100.0 - 0.5 * kMass * kGravity / 4, 1e-9);
  EXPECT_TRUE(ReportHas(r, "friction pyramid violation")) << AllFailures(r);
}

TEST(Verify, PerturbedForcesFailWithAngularResidual) {
  const Problem p = MakeQuadrupedProblem();
  Trajectory traj = MakeStanding(p);
  // +10 N on the front feet, -10 N on the hind feet: no net force, pitch torque -12 Nm.
  for (auto& s : traj.samples) {
    s.feet[0].force.z() += 10;
    s.feet[1].force.z() += 10;
    s.feet[2].force.z() -= 10;
    s.feet[3].force.z() -= 10;
  }
  const VerifyReport r = Verify(p, kFlat, traj);
  EXPECT_FALSE(r.passed);
  EXPECT_LT(r.lin_residual_max, 1e-12);
  EXPECT_NEAR(r.ang_residual_rms, 12.0 / 2.0, 1e-9);
  EXPECT_TRUE(ReportHas(r, "angular SRBD residual RMS 6 rad/s^2 > 3 rad/s^2")) << AllFailures(r);
  EXPECT_EQ(r.failures.size(), 1u) << AllFailures(r);
}

TEST(Verify, FootBelowTerrainIsReportedWithTimeAndFoot) {
  const Problem p = MakeQuadrupedProblem();
  Trajectory traj = MakeStanding(p);
  traj.samples[37].feet[3].pos.z() = -0.03;
  traj.samples[60].feet[1].pos.z() = -0.01;
  const VerifyReport r = Verify(p, kFlat, traj);
  EXPECT_FALSE(r.passed);
  EXPECT_NEAR(r.max_penetration, 0.03, 1e-12);
  EXPECT_NEAR(r.max_penetration_t, 0.37, 1e-12);
  EXPECT_EQ(r.max_penetration_foot, "RH");
  EXPECT_TRUE(ReportHas(r, "terrain penetration 0.03 m > 0.02 m (foot RH, t = 0.37 s)"))
      << AllFailures(r);
  EXPECT_NEAR(r.max_stance_height_error, 0.03, 1e-12);
}

TEST(Verify, PullingForceInStanceIsDetected) {
  const Problem p = MakeQuadrupedProblem();
  Trajectory traj = MakeStanding(p);
  traj.samples[10].feet[0].force = Vector3d(0, 0, -5.0);
  const VerifyReport r = Verify(p, kFlat, traj);
  EXPECT_FALSE(r.passed);
  EXPECT_NEAR(r.max_pulling_force, 5.0, 1e-12);
  EXPECT_TRUE(ReportHas(r, "pulling force in stance 5 N > 0.294 N (foot LF, t = 0.1 s)"))
      << AllFailures(r);
}

TEST(Verify, ForceInSwingIsDetected) {
  const Problem p = MakeQuadrupedProblem();
  Trajectory traj = MakeStanding(p);
  traj.samples[20].feet[2].contact = false;  // keeps its 73.5 N
  const VerifyReport r = Verify(p, kFlat, traj);
  EXPECT_FALSE(r.passed);
  EXPECT_NEAR(r.max_swing_force, kMass * kGravity / 4, 1e-9);
  EXPECT_TRUE(ReportHas(r, "force in swing 73.5 N > 0.294 N (foot LH, t = 0.2 s)"))
      << AllFailures(r);
  EXPECT_EQ(r.max_stance_slip, 0.0);
}

TEST(Verify, StanceSlipIsDetected) {
  const Problem p = MakeQuadrupedProblem();
  Trajectory traj = MakeStanding(p);
  for (size_t k = 0; k < traj.samples.size(); ++k) traj.samples[k].feet[0].pos.x() += 1e-4 * k;
  const VerifyReport r = Verify(p, kFlat, traj);
  EXPECT_FALSE(r.passed);
  EXPECT_NEAR(r.max_stance_slip, 0.01, 1e-12);
  EXPECT_TRUE(ReportHas(r, "stance foot slip 0.01 m > 0.001 m (foot LF, t = 1 s)"))
      << AllFailures(r);

  // Moving only between two contact intervals (during a swing) is not slip.
  Trajectory step = MakeStanding(p);
  for (size_t k = 0; k < step.samples.size(); ++k) {
    auto& f = step.samples[k].feet[0];
    if (k >= 40 && k < 60) {
      f.contact = false;
      f.force.setZero();
      f.pos.z() = 0.05;
    }
    if (k >= 40) f.pos.x() += 0.05;
  }
  const VerifyReport r2 = Verify(p, kFlat, step);
  EXPECT_EQ(r2.max_stance_slip, 0.0);
  EXPECT_EQ(r2.max_swing_force, 0.0);
  EXPECT_FALSE(ReportHas(r2, "slip")) << AllFailures(r2);
}

TEST(Verify, FrictionPyramidUsesTerrainNormal) {
  Problem p = MakeQuadrupedProblem();
  for (double slope : {0.2, 0.6}) {
    const TestPlaneTerrain terrain(0.0, slope, 0.5);
    Trajectory traj = MakeStanding(p);
    for (auto& s : traj.samples) {
      for (auto& f : s.feet) f.pos.z() = slope * f.pos.x();
    }
    const VerifyReport r = Verify(p, terrain, traj);
    const double force = kMass * kGravity / 4;  // vertical, on a slope of angle atan(slope)
    const double expected = std::max(0.0, force * (slope - 0.5) / std::sqrt(1 + slope * slope));
    EXPECT_NEAR(r.max_friction_violation, expected, 1e-9) << "slope " << slope;
    EXPECT_EQ(ReportHas(r, "friction pyramid violation"), expected > 0) << AllFailures(r);
    EXPECT_EQ(r.max_pulling_force, 0.0);
    EXPECT_LT(r.max_stance_height_error, 1e-12);
  }
}

TEST(Verify, NormalForceLimit) {
  Problem p = MakeQuadrupedProblem();
  p.robot.max_normal_force = 50;
  const VerifyReport r = Verify(p, kFlat, MakeStanding(p));
  EXPECT_NEAR(r.max_normal_force_excess, kMass * kGravity / 4 - 50, 1e-9);
  EXPECT_TRUE(ReportHas(r, "normal force above max_normal_force 50 N by 23.5 N"))
      << AllFailures(r);
}

TEST(Verify, GoalErrorIgnoresFreeCoordinates) {
  Problem p = MakeQuadrupedProblem();
  p.goal.base.pos = Vector3d(0.1, 0.0, 0.0);  // z is free
  const Trajectory traj = MakeStanding(p);
  VerifyReport r = Verify(p, kFlat, traj);
  EXPECT_NEAR(r.goal_error, 0.1, 1e-12);
  EXPECT_TRUE(ReportHas(r, "goal position error 0.1 m > 0.02 m")) << AllFailures(r);
  p.goal.free = {"x", "z"};
  r = Verify(p, kFlat, traj);
  EXPECT_LT(r.goal_error, 1e-12);
  EXPECT_TRUE(r.passed) << AllFailures(r);
}

TEST(Verify, OmegaConsistencyToleratesSamplingButCatchesOffset) {
  const Problem p = MakeQuadrupedProblem();
  // Coarse sampling (50 ms) of a fast yaw oscillation: the plain central difference is off by
  // about (dt^2/6) |yaw'''| ~ 0.05 rad/s; the Richardson estimate removes that.
  Trajectory traj = MakeStanding(p, 2.0, 0.05);
  for (auto& s : traj.samples) {
    s.base_rpy = Vector3d(0.1, -0.05, 0.5 * std::sin(2 * M_PI * s.t));
    const Vector3d rpy_dot(0, 0, 0.5 * 2 * M_PI * std::cos(2 * M_PI * s.t));
    const Eigen::Matrix3d rz = Eigen::AngleAxisd(s.base_rpy.z(), Vector3d::UnitZ()).matrix();
    const Eigen::Matrix3d ry = Eigen::AngleAxisd(s.base_rpy.y(), Vector3d::UnitY()).matrix();
    s.base_ang_vel = rpy_dot.z() * Vector3d::UnitZ() + rpy_dot.y() * (rz * Vector3d::UnitY()) +
                     rpy_dot.x() * (rz * ry * Vector3d::UnitX());
  }
  VerifyReport r = Verify(p, kFlat, traj);
  EXPECT_LE(r.omega_inconsistency, 1e-3);
  EXPECT_FALSE(ReportHas(r, "angular velocity inconsistent")) << AllFailures(r);

  for (auto& s : traj.samples) s.base_ang_vel.x() += 0.02;
  r = Verify(p, kFlat, traj);
  EXPECT_GT(r.omega_inconsistency, 1e-3);
  EXPECT_TRUE(ReportHas(r, "angular velocity inconsistent with Euler rates")) << AllFailures(r);

  Trajectory rolling = MakeRolling(p, 0.5);
  for (auto& s : rolling.samples) s.base_ang_vel.z() += 0.01;
  r = Verify(p, kFlat, rolling);
  EXPECT_NEAR(r.omega_inconsistency, 0.01, 1e-9);
}

TEST(Verify, NonFiniteAndEmptyTrajectoriesFail) {
  const Problem p = MakeQuadrupedProblem();
  Trajectory traj = MakeStanding(p);
  traj.samples[5].feet[1].force.y() = std::numeric_limits<double>::quiet_NaN();
  VerifyReport r = Verify(p, kFlat, traj);
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(ReportHas(r, "sample 5 (t = 0.05 s) holds a non-finite value")) << AllFailures(r);

  traj.samples.clear();
  r = Verify(p, kFlat, traj);
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(ReportHas(r, "no samples"));

  Trajectory wrong = MakeStanding(p);
  wrong.samples[3].feet.pop_back();
  EXPECT_THROW(Verify(p, kFlat, wrong), std::invalid_argument);
}

TEST(Verify, WorksWithLibraryTerrain) {
  const Problem p = MakeQuadrupedProblem();
  const std::unique_ptr<Terrain> flat = MakeTerrain(DefaultTerrainConfig(TerrainType::kFlat));
  const VerifyReport r = Verify(p, *flat, MakeStanding(p));
  EXPECT_TRUE(r.passed) << AllFailures(r);
  EXPECT_LT(r.lin_residual_max, 1e-12);
}

TEST(Verify, AccelerationOffByOneIsDetected) {
  // The sinusoid with matching forces passes; the same plan with base_az 1 m/s^2 too high
  // everywhere (forces unchanged) keeps its SRBD residual RMS at 1 m/s^2, inside the 2 m/s^2
  // limit, but the accelerations no longer belong to the velocities.
  Problem p = MakeQuadrupedProblem();
  Trajectory traj = MakeStanding(p, 2.0);
  const double amp = 0.03, w = 2 * M_PI;
  for (auto& s : traj.samples) {
    s.base_pos.z() = kBaseHeight + amp * std::sin(w * s.t);
    s.base_lin_vel.z() = amp * w * std::cos(w * s.t);
    s.base_lin_acc.z() = -amp * w * w * std::sin(w * s.t);
    s.base_ang_acc = Vector3d::Zero();
    for (auto& f : s.feet) f.force.z() = kMass * (kGravity + s.base_lin_acc.z()) / 4;
  }
  VerifyReport r = Verify(p, kFlat, traj);
  EXPECT_TRUE(r.passed) << AllFailures(r);
  EXPECT_LT(r.acceleration_inconsistency, 0.01);
  for (auto& s : traj.samples) s.base_lin_acc.z() += 1.0;
  r = Verify(p, kFlat, traj);
  EXPECT_FALSE(r.passed);
  EXPECT_LT(r.lin_residual_rms, 2.0);
  EXPECT_NEAR(r.acceleration_inconsistency, 1.0, 0.05);
  EXPECT_TRUE(ReportHas(r, "base accelerations inconsistent with the velocities")) << AllFailures(r);
  // Angular: the rolling body's world angular acceleration off by 1 rad/s^2 (the roll takes
  // the feet out of their boxes: range of motion not checked here).
  p.verify.range_of_motion = std::numeric_limits<double>::infinity();
  Trajectory rolling = MakeRolling(p, 0.5);
  EXPECT_TRUE(Verify(p, kFlat, rolling).passed) << AllFailures(Verify(p, kFlat, rolling));
  for (auto& s : rolling.samples) s.base_ang_acc.y() += 1.0;
  EXPECT_TRUE(ReportHas(Verify(p, kFlat, rolling), "base accelerations inconsistent"));
}

TEST(Verify, AccelerationJumpBetweenPiecesIsNotAnInconsistency) {
  // Velocity continuous with a kink (acceleration 0 then 2 m/s^2 from t = 1 s, a sample on the
  // kink takes the right-hand value); forces follow, so the plan is consistent.
  const Problem p = MakeQuadrupedProblem();
  Trajectory traj = MakeStanding(p, 2.0);
  for (auto& s : traj.samples) {
    const double tau = std::max(0.0, s.t - 1.0);
    s.base_pos.x() = tau * tau;
    s.base_lin_vel.x() = 2 * tau;
    s.base_lin_acc.x() = s.t >= 1.0 - 1e-12 ? 2.0 : 0.0;
  }
  const VerifyReport r = Verify(p, kFlat, traj);
  EXPECT_LT(r.acceleration_inconsistency, 1e-9);
  EXPECT_FALSE(ReportHas(r, "base accelerations inconsistent")) << AllFailures(r);
}

TEST(Verify, RangeOfMotionHasALimitThatCanBeSwitchedOff) {
  Problem p = MakeQuadrupedProblem();
  Trajectory traj = MakeStanding(p);
  VerifyReport r = Verify(p, kFlat, traj);
  EXPECT_FALSE(ReportHas(r, "range-of-motion violation")) << AllFailures(r);
  for (auto& s : traj.samples) s.feet[1].pos.x() += 0.25;  // RF 25 cm forward: out of its box
  r = Verify(p, kFlat, traj);
  EXPECT_NEAR(r.max_range_of_motion_violation, 0.25 - p.robot.feet[1].range_of_motion.x(), 1e-9);
  EXPECT_TRUE(ReportHas(r, "range-of-motion violation")) << AllFailures(r);
  p.verify.range_of_motion = std::numeric_limits<double>::infinity();  // YAML null
  r = Verify(p, kFlat, traj);
  EXPECT_FALSE(ReportHas(r, "range-of-motion violation"));
}

TEST(Verify, UsesTheGivenLimits) {
  const Problem p = MakeQuadrupedProblem();
  Trajectory traj = MakeStanding(p);
  for (auto& s : traj.samples) s.feet[0].force.z() += 30.0;  // 1 m/s^2 up, pitch/roll torque
  VerifyLimits limits;
  limits.ang_residual_rms = 100;
  limits.lin_residual_rms = 2.0;
  EXPECT_TRUE(Verify(p, kFlat, traj, limits).passed);
  limits.lin_residual_rms = 0.5;
  const VerifyReport r = Verify(p, kFlat, traj, limits);
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(ReportHas(r, "linear SRBD residual RMS 1 m/s^2 > 0.5 m/s^2")) << AllFailures(r);
}

}  // namespace
}  // namespace towr
