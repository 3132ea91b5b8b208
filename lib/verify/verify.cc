#include "verify/verify.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include <Eigen/Geometry>

namespace towr {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kSimStep = 1e-3;  ///< [s] forward simulation step (SPEC §10)
constexpr double kPi = 3.14159265358979323846;

std::string Format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string Format(const char* fmt, ...) {
  char buf[512];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof(buf), fmt, args);
  va_end(args);
  return buf;
}

/// w_R_b = Rz(yaw) Ry(pitch) Rx(roll), rpy = (roll, pitch, yaw).
Matrix3d RotationFromRpy(const Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vector3d::UnitX()))
      .toRotationMatrix();
}

/// C(rpy) with omega_W = C d(rpy)/dt for ZYX Euler angles:
/// omega = yaw_dot ez + pitch_dot Rz ey + roll_dot Rz Ry ex.
Matrix3d EulerRateToOmega(const Vector3d& rpy) {
  const Matrix3d rz = Eigen::AngleAxisd(rpy.z(), Vector3d::UnitZ()).toRotationMatrix();
  const Matrix3d ry = Eigen::AngleAxisd(rpy.y(), Vector3d::UnitY()).toRotationMatrix();
  Matrix3d c;
  c.col(0) = rz * ry * Vector3d::UnitX();
  c.col(1) = rz * Vector3d::UnitY();
  c.col(2) = Vector3d::UnitZ();
  return c;
}

/// Terrain basis at (x, y) computed here from the gradient (independent of Terrain::Normal):
/// n = (-h_x, -h_y, 1)/|.|, t1 = (1, 0, h_x)/|.|, t2 = n x t1.
struct TerrainBasis {
  Vector3d n, t1, t2;
};
TerrainBasis BasisAt(const Terrain& terrain, double x, double y) {
  const Eigen::Vector2d g = terrain.Gradient(x, y);
  TerrainBasis b;
  b.n = Vector3d(-g.x(), -g.y(), 1.0).normalized();
  b.t1 = Vector3d(1.0, 0.0, g.x()).normalized();
  b.t2 = b.n.cross(b.t1);
  return b;
}

/// Largest value seen so far, with where it happened. Starts at 0, so it reports max(0, ...).
struct Worst {
  double value = 0;
  double t = 0;
  int foot = -1;
  void Update(double v, double time, int foot_index) {
    if (v > value) {
      value = v;
      t = time;
      foot = foot_index;
    }
  }
};

/// Angle difference wrapped to [-pi, pi] (Euler angles may be written wrapped).
double AngleDiff(double a, double b) { return std::remainder(a - b, 2.0 * kPi); }

/// Three-point derivative on a non-uniform grid at the middle point, from the differences
/// d_m = f0 - f_{-1} over h_m and d_p = f_{+1} - f0 over h_p. Error -(h_m h_p / 6) f''' + ...
Vector3d CentralDerivative(const Vector3d& d_m, double h_m, const Vector3d& d_p, double h_p) {
  return h_p / (h_m * (h_m + h_p)) * d_m + h_m / (h_p * (h_m + h_p)) * d_p;
}

Vector3d RpyDiff(const Vector3d& a, const Vector3d& b) {
  return Vector3d(AngleDiff(a.x(), b.x()), AngleDiff(a.y(), b.y()), AngleDiff(a.z(), b.z()));
}

/// Single-rigid-body state of the open-loop simulation.
struct BodyState {
  Vector3d pos = Vector3d::Zero();        ///< [m] CoM, world
  Vector3d vel = Vector3d::Zero();        ///< [m/s]
  Eigen::Vector4d quat = Eigen::Vector4d(0, 0, 0, 1);  ///< (x, y, z, w) of w_R_b
  Vector3d omega = Vector3d::Zero();      ///< [rad/s] world
};

BodyState Axpy(const BodyState& s, double h, const BodyState& d) {
  BodyState r;
  r.pos = s.pos + h * d.pos;
  r.vel = s.vel + h * d.vel;
  r.quat = s.quat + h * d.quat;
  r.omega = s.omega + h * d.omega;
  return r;
}

/// Open-loop SRBD (thesis 5.2) under given foot forces and positions (world).
class RigidBodySim {
 public:
  RigidBodySim(double mass, const Matrix3d& inertia_B) : mass_(mass), inertia_B_(inertia_B) {}

  /// Time derivative of the state for feet at `pos` with forces `force`.
  BodyState Derivative(const BodyState& s, const std::vector<Vector3d>& pos,
                       const std::vector<Vector3d>& force) const {
    Vector3d f_sum = Vector3d::Zero();
    Vector3d torque = Vector3d::Zero();
    for (size_t i = 0; i < pos.size(); ++i) {
      f_sum += force[i];
      torque += (pos[i] - s.pos).cross(force[i]);
    }
    const Eigen::Quaterniond q(s.quat.w(), s.quat.x(), s.quat.y(), s.quat.z());
    const Matrix3d w_R_b = q.normalized().toRotationMatrix();
    const Matrix3d inertia_W = w_R_b * inertia_B_ * w_R_b.transpose();
    BodyState d;
    d.pos = s.vel;
    d.vel = f_sum / mass_ - kGravity * Vector3d::UnitZ();
    d.omega = inertia_W.inverse() * (torque - s.omega.cross(inertia_W * s.omega));
    // q_dot = 1/2 (0, omega_W) * q  (world-frame angular velocity).
    const Eigen::Quaterniond w(0.0, s.omega.x(), s.omega.y(), s.omega.z());
    const Eigen::Quaterniond qd = w * q;
    d.quat = 0.5 * Eigen::Vector4d(qd.x(), qd.y(), qd.z(), qd.w());
    return d;
  }

 private:
  double mass_;
  Matrix3d inertia_B_;
};

/// RK4 over the whole trajectory with steps <= kSimStep landing on every sample time; forces
/// and foot positions linear between samples. Returns the final state.
BodyState Simulate(const RobotModel& robot, const std::vector<TrajectorySample>& samples) {
  const RigidBodySim sim(robot.mass, robot.inertia_B);
  const TrajectorySample& s0 = samples.front();
  BodyState x;
  x.pos = s0.base_pos;
  x.vel = s0.base_lin_vel;
  const Eigen::Quaterniond q0(RotationFromRpy(s0.base_rpy));
  x.quat = Eigen::Vector4d(q0.x(), q0.y(), q0.z(), q0.w());
  x.omega = s0.base_ang_vel;

  const size_t n_feet = s0.feet.size();
  std::vector<Vector3d> pos(n_feet), force(n_feet);
  for (size_t k = 0; k + 1 < samples.size(); ++k) {
    const TrajectorySample& a = samples[k];
    const TrajectorySample& b = samples[k + 1];
    const double seg = b.t - a.t;
    auto inputs = [&](double tau) {  // tau in [0, seg]
      const double alpha = tau / seg;
      for (size_t i = 0; i < n_feet; ++i) {
        pos[i] = (1 - alpha) * a.feet[i].pos + alpha * b.feet[i].pos;
        force[i] = (1 - alpha) * a.feet[i].force + alpha * b.feet[i].force;
      }
    };
    const int n_steps = std::max(1, static_cast<int>(std::ceil(seg / kSimStep - 1e-9)));
    const double h = seg / n_steps;
    for (int j = 0; j < n_steps; ++j) {
      const double tau = j * h;
      inputs(tau);
      const BodyState k1 = sim.Derivative(x, pos, force);
      inputs(tau + 0.5 * h);
      const BodyState k2 = sim.Derivative(Axpy(x, 0.5 * h, k1), pos, force);
      const BodyState k3 = sim.Derivative(Axpy(x, 0.5 * h, k2), pos, force);
      inputs(tau + h);
      const BodyState k4 = sim.Derivative(Axpy(x, h, k3), pos, force);
      x.pos += h / 6 * (k1.pos + 2 * k2.pos + 2 * k3.pos + k4.pos);
      x.vel += h / 6 * (k1.vel + 2 * k2.vel + 2 * k3.vel + k4.vel);
      x.quat += h / 6 * (k1.quat + 2 * k2.quat + 2 * k3.quat + k4.quat);
      x.omega += h / 6 * (k1.omega + 2 * k2.omega + 2 * k3.omega + k4.omega);
      x.quat.normalize();
    }
  }
  return x;
}

bool AllFinite(const TrajectorySample& s) {
  bool ok = std::isfinite(s.t) && s.base_pos.allFinite() && s.base_rpy.allFinite() &&
            s.base_lin_vel.allFinite() && s.base_ang_vel.allFinite() &&
            s.base_lin_acc.allFinite() && s.base_ang_acc.allFinite();
  for (const auto& f : s.feet) {
    ok = ok && f.pos.allFinite() && f.vel.allFinite() && f.force.allFinite();
  }
  return ok;
}

}  // namespace

VerifyReport Verify(const Problem& problem, const Terrain& terrain, const Trajectory& traj) {
  return Verify(problem, terrain, traj, problem.verify);
}

VerifyReport Verify(const Problem& problem, const Terrain& terrain, const Trajectory& traj,
                    const VerifyLimits& limits) {
  const RobotModel& robot = problem.robot;
  const std::vector<TrajectorySample>& samples = traj.samples;
  const int n_feet = robot.NumFeet();
  const double mass = robot.mass;
  const double mu = terrain.friction();
  const auto foot_name = [&](int i) { return i >= 0 ? robot.feet[i].name : std::string(); };

  if (!traj.foot_names.empty()) {
    bool same = traj.foot_names.size() == robot.feet.size();
    for (size_t i = 0; same && i < robot.feet.size(); ++i) {
      same = traj.foot_names[i] == robot.feet[i].name;
    }
    if (!same) {
      throw std::invalid_argument("Verify: the trajectory's feet do not match robot '" +
                                  robot.name + "'");
    }
  }
  for (const auto& s : samples) {
    if (static_cast<int>(s.feet.size()) != n_feet) {
      throw std::invalid_argument(Format("Verify: sample at t = %g s has %zu feet, robot '%s' has %d",
                                         s.t, s.feet.size(), robot.name.c_str(), n_feet));
    }
  }
  const bool z_free = std::find(problem.goal.free.begin(), problem.goal.free.end(), "z") !=
                      problem.goal.free.end();
  if (problem.goal.base.z_nominal && !z_free) {
    throw std::invalid_argument("Verify: goal base z is still 'nominal'; resolve it first");
  }

  VerifyReport rep;
  rep.n_samples = static_cast<int>(samples.size());
  if (samples.empty()) {
    rep.failures.push_back("the trajectory has no samples");
    rep.passed = false;
    return rep;
  }

  std::vector<std::string>& fail = rep.failures;
  for (size_t k = 0; k < samples.size(); ++k) {
    if (!AllFinite(samples[k])) {
      fail.push_back(Format("sample %zu (t = %g s) holds a non-finite value", k, samples[k].t));
      break;
    }
  }
  bool times_increasing = true;
  for (size_t k = 0; k + 1 < samples.size(); ++k) {
    if (!(samples[k + 1].t > samples[k].t)) {
      fail.push_back(Format("sample times do not increase at sample %zu (t = %g s)", k + 1,
                            samples[k + 1].t));
      times_increasing = false;
      break;
    }
  }

  // --- Per sample: SRBD residual (thesis 5.2), terrain, forces, range of motion.
  Worst penetration, pulling, friction, normal_excess, swing, slip, height, rom;
  std::vector<Vector3d> stance_start(n_feet, Vector3d::Zero());
  double lin_sq = 0, ang_sq = 0;
  for (size_t k = 0; k < samples.size(); ++k) {
    const TrajectorySample& s = samples[k];
    const Matrix3d w_R_b = RotationFromRpy(s.base_rpy);
    const Matrix3d inertia_W = w_R_b * robot.inertia_B * w_R_b.transpose();
    Vector3d f_sum = Vector3d::Zero();
    Vector3d torque = Vector3d::Zero();
    for (int i = 0; i < n_feet; ++i) {
      const FootSample& foot = s.feet[i];
      const Vector3d& p = foot.pos;
      const Vector3d& f = foot.force;
      f_sum += f;
      torque += (p - s.base_pos).cross(f);

      const double h = terrain.Height(p.x(), p.y());
      penetration.Update(h - p.z(), s.t, i);

      const Vector3d dev_B =
          w_R_b.transpose() * (p - s.base_pos) - robot.feet[i].nominal_B;
      const Vector3d excess =
          (dev_B.cwiseAbs() - robot.feet[i].range_of_motion).cwiseMax(0.0);
      rom.Update(excess.maxCoeff(), s.t, i);

      if (foot.contact) {
        const TerrainBasis b = BasisAt(terrain, p.x(), p.y());
        const double fn = f.dot(b.n);
        pulling.Update(-fn, s.t, i);
        friction.Update(std::max(std::abs(f.dot(b.t1)), std::abs(f.dot(b.t2))) - mu * fn, s.t, i);
        normal_excess.Update(fn - robot.max_normal_force, s.t, i);
        height.Update(std::abs(p.z() - h), s.t, i);
        if (k == 0 || !samples[k - 1].feet[i].contact) stance_start[i] = p;
        slip.Update((p - stance_start[i]).norm(), s.t, i);
      } else {
        swing.Update(f.norm(), s.t, i);
      }
    }
    const Vector3d lin_implied = f_sum / mass - kGravity * Vector3d::UnitZ();
    const Vector3d ang_implied =
        inertia_W.inverse() * (torque - s.base_ang_vel.cross(inertia_W * s.base_ang_vel));
    const double lin_res = (s.base_lin_acc - lin_implied).norm();
    const double ang_res = (s.base_ang_acc - ang_implied).norm();
    lin_sq += lin_res * lin_res;
    ang_sq += ang_res * ang_res;
    rep.lin_residual_max = std::max(rep.lin_residual_max, lin_res);
    rep.ang_residual_max = std::max(rep.ang_residual_max, ang_res);
  }
  const double n = static_cast<double>(samples.size());
  rep.lin_residual_rms = std::sqrt(lin_sq / n);
  rep.ang_residual_rms = std::sqrt(ang_sq / n);
  rep.max_penetration = penetration.value;
  rep.max_penetration_t = penetration.t;
  rep.max_penetration_foot = foot_name(penetration.foot);
  rep.max_pulling_force = pulling.value;
  rep.max_friction_violation = friction.value;
  rep.max_normal_force_excess = normal_excess.value;
  rep.max_swing_force = swing.value;
  rep.max_stance_slip = slip.value;
  rep.max_stance_height_error = height.value;
  rep.max_range_of_motion_violation = rom.value;

  // --- Goal: base position at the last sample, coordinates not left free.
  {
    const Vector3d err = samples.back().base_pos - problem.goal.base.pos;
    static const char* const kAxes[] = {"x", "y", "z"};
    double sq = 0;
    for (int a = 0; a < 3; ++a) {
      const bool free = std::find(problem.goal.free.begin(), problem.goal.free.end(),
                                  kAxes[a]) != problem.goal.free.end();
      if (!free) sq += err[a] * err[a];
    }
    rep.goal_error = std::sqrt(sq);
  }

  // --- Consistency of the sampled derivatives, by central differences over samples
  // k-1, k, k+1 (D_h) and k-2, k, k+2 (D_2h); needs 5 samples, interior k = 2 .. n-3.
  // * Omega: omega_W vs C(rpy) d(rpy)/dt. The three-point difference has a truncation error
  //   ~ (h^2/6) rpy'''; Richardson estimates it as e = |D_h - D_2h| / 3, and the inconsistency
  //   is max_k max(0, |omega_k - C D_h| - 2 |C e|): what the sampling cannot explain (factor 2
  //   covers higher-order terms and non-uniform steps).
  // * Accelerations (linear, and angular in the world frame) vs D(velocity), with the same
  //   Richardson allowance or, where larger, the second difference of the sampled
  //   accelerations |a_{k+1} - 2 a_k + a_{k-1}|: next to a jerk jump (piecewise cubic motion
  //   sampled coarsely) the central difference is off by ~|jerk jump| h / 8 while the second
  //   difference is ~|jerk jump| h; at an acceleration jump (zmp_footholds joins its CoM pieces
  //   in position and velocity only) it is the jump. Catches accelerations that do not belong
  //   to the motion (e.g. a column off by 1 m/s^2), which the SRBD residual would only see
  //   through its RMS.
  if (times_increasing) {
    double worst_omega = 0, worst_acc = 0;
    for (size_t k = 2; k + 2 < samples.size(); ++k) {
      const auto& sm2 = samples[k - 2];
      const auto& sm1 = samples[k - 1];
      const auto& s0 = samples[k];
      const auto& sp1 = samples[k + 1];
      const auto& sp2 = samples[k + 2];
      const Vector3d d_h = CentralDerivative(RpyDiff(s0.base_rpy, sm1.base_rpy), s0.t - sm1.t,
                                             RpyDiff(sp1.base_rpy, s0.base_rpy), sp1.t - s0.t);
      const Vector3d d_2h = CentralDerivative(RpyDiff(s0.base_rpy, sm2.base_rpy), s0.t - sm2.t,
                                              RpyDiff(sp2.base_rpy, s0.base_rpy), sp2.t - s0.t);
      const Matrix3d c = EulerRateToOmega(s0.base_rpy);
      const double mismatch = (s0.base_ang_vel - c * d_h).norm();
      const double fd_error = (c * (d_h - d_2h)).norm() / 3.0;
      const double v = mismatch - 2.0 * fd_error;
      if (v > worst_omega || std::isnan(v)) worst_omega = v;

      for (int kind = 0; kind < 2; ++kind) {
        auto vel = [kind](const TrajectorySample& q) {
          return kind == 0 ? q.base_lin_vel : q.base_ang_vel;
        };
        auto acc = [kind](const TrajectorySample& q) {
          return kind == 0 ? q.base_lin_acc : q.base_ang_acc;
        };
        const Vector3d a_h = CentralDerivative(vel(s0) - vel(sm1), s0.t - sm1.t,
                                               vel(sp1) - vel(s0), sp1.t - s0.t);
        const Vector3d a_2h = CentralDerivative(vel(s0) - vel(sm2), s0.t - sm2.t,
                                                vel(sp2) - vel(s0), sp2.t - s0.t);
        const double allowance = std::max(2.0 * (a_h - a_2h).norm() / 3.0,
                                          (acc(sp1) - 2.0 * acc(s0) + acc(sm1)).norm());
        // One-sided differences explain a sample that sits right on a kink: their error is at
        // most |D+ - D-| (jerk h for a smooth motion, the jump at a kink).
        const Vector3d a_fwd = (vel(sp1) - vel(s0)) / (sp1.t - s0.t);
        const Vector3d a_bwd = (vel(s0) - vel(sm1)) / (s0.t - sm1.t);
        const double one_sided = (a_fwd - a_bwd).norm();
        const double va = std::min({(acc(s0) - a_h).norm() - allowance,
                                    (acc(s0) - a_fwd).norm() - one_sided,
                                    (acc(s0) - a_bwd).norm() - one_sided});
        if (va > worst_acc || std::isnan(va)) worst_acc = va;
      }
    }
    rep.omega_inconsistency = worst_omega;
    rep.acceleration_inconsistency = worst_acc;
  } else {
    rep.omega_inconsistency = kNaN;
    rep.acceleration_inconsistency = kNaN;
  }

  // --- Open-loop forward simulation (reported only).
  if (times_increasing) {
    const BodyState end = Simulate(robot, samples);
    const TrajectorySample& last = samples.back();
    rep.sim_pos_drift = (end.pos - last.base_pos).norm();
    const Eigen::Quaterniond q(end.quat.w(), end.quat.x(), end.quat.y(), end.quat.z());
    const Matrix3d diff = q.toRotationMatrix() * RotationFromRpy(last.base_rpy).transpose();
    rep.sim_rot_drift = Eigen::AngleAxisd(diff).angle();
  } else {
    rep.sim_pos_drift = kNaN;
    rep.sim_rot_drift = kNaN;
  }

  // --- Pass/fail. Written as !(value <= limit) so NaN fails.
  const double force_limit = limits.force_violation_rel * mass * kGravity;
  auto where = [&](const Worst& w) {
    return w.foot < 0 ? std::string()
                      : Format(" (foot %s, t = %.4g s)", foot_name(w.foot).c_str(), w.t);
  };
  if (!(rep.lin_residual_rms <= limits.lin_residual_rms)) {
    fail.push_back(Format("linear SRBD residual RMS %.3g m/s^2 > %.3g m/s^2",
                          rep.lin_residual_rms, limits.lin_residual_rms));
  }
  if (!(rep.ang_residual_rms <= limits.ang_residual_rms)) {
    fail.push_back(Format("angular SRBD residual RMS %.3g rad/s^2 > %.3g rad/s^2",
                          rep.ang_residual_rms, limits.ang_residual_rms));
  }
  if (!(pulling.value <= force_limit)) {
    fail.push_back(Format("pulling force in stance %.3g N > %.3g N", pulling.value, force_limit) +
                   where(pulling));
  }
  if (!(friction.value <= force_limit)) {
    fail.push_back(Format("friction pyramid violation %.3g N > %.3g N", friction.value,
                          force_limit) + where(friction));
  }
  if (!(normal_excess.value <= force_limit)) {
    fail.push_back(Format("normal force above max_normal_force %.3g N by %.3g N > %.3g N",
                          robot.max_normal_force, normal_excess.value, force_limit) +
                   where(normal_excess));
  }
  if (!(swing.value <= force_limit)) {
    fail.push_back(Format("force in swing %.3g N > %.3g N", swing.value, force_limit) +
                   where(swing));
  }
  if (!(penetration.value <= limits.penetration)) {
    fail.push_back(Format("terrain penetration %.3g m > %.3g m", penetration.value,
                          limits.penetration) + where(penetration));
  }
  if (!(slip.value <= limits.slip)) {
    fail.push_back(Format("stance foot slip %.3g m > %.3g m", slip.value, limits.slip) +
                   where(slip));
  }
  if (!(height.value <= limits.stance_height)) {
    fail.push_back(Format("stance foot height error %.3g m > %.3g m", height.value,
                          limits.stance_height) + where(height));
  }
  if (!(rep.goal_error <= limits.goal_tolerance)) {
    fail.push_back(Format("goal position error %.3g m > %.3g m", rep.goal_error,
                          limits.goal_tolerance));
  }
  if (times_increasing && !(rep.omega_inconsistency <= limits.omega_consistency)) {
    fail.push_back(Format("angular velocity inconsistent with Euler rates by %.3g rad/s > %.3g rad/s",
                          rep.omega_inconsistency, limits.omega_consistency));
  }
  if (times_increasing &&
      !(rep.acceleration_inconsistency <= limits.acceleration_consistency)) {
    fail.push_back(Format("base accelerations inconsistent with the velocities by %.3g (m or "
                          "rad)/s^2 > %.3g",
                          rep.acceleration_inconsistency, limits.acceleration_consistency));
  }
  if (!(rep.max_range_of_motion_violation <= limits.range_of_motion)) {
    fail.push_back(Format("range-of-motion violation %.3g m > %.3g m",
                          rep.max_range_of_motion_violation, limits.range_of_motion));
  }
  rep.passed = fail.empty();
  return rep;
}

}  // namespace towr
