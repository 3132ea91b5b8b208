#pragma once
#include <string>
#include <vector>

#include "output/trajectory.h"
#include "problem/problem.h"
#include "terrain/terrain.h"

namespace towr {


/// Result of the independent check. Computed from the samples only, never from NLP code.
struct VerifyReport {
  int n_samples = 0;
  double lin_residual_rms = 0, lin_residual_max = 0;   ///< [m/s^2]
  double ang_residual_rms = 0, ang_residual_max = 0;   ///< [rad/s^2]
  double max_penetration = 0;                          ///< [m] >= 0
  double max_penetration_t = 0;                        ///< [s]
  std::string max_penetration_foot;
  double max_pulling_force = 0;            ///< [N] max(-f.n) in stance
  double max_friction_violation = 0;       ///< [N] max(|f.t| - mu f.n) in stance
  double max_normal_force_excess = 0;      ///< [N] f.n - max_normal_force
  double max_swing_force = 0;              ///< [N] |f| while not in contact
  double max_stance_slip = 0;              ///< [m] max distance from stance start position
  double max_stance_height_error = 0;      ///< [m]
  double max_range_of_motion_violation = 0;  ///< [m]
  double goal_error = 0;                   ///< [m] base position at T (non-free coordinates)
  /// [rad/s] max over samples 2..n-3 of |omega - C(rpy) D(rpy)| minus twice the estimated
  /// truncation error of the central difference D (Richardson, D_h vs D_2h): the part of the
  /// mismatch the sampling cannot explain. 0 for fewer than 5 samples.
  double omega_inconsistency = 0;
  /// [m/s^2 or rad/s^2] max over samples 2..n-3 of |a - D(v)| (linear and angular) minus twice
  /// the Richardson estimate of the difference's truncation error. 0 for fewer than 5 samples.
  double acceleration_inconsistency = 0;
  double sim_pos_drift = 0;                ///< [m] open-loop RK4 simulation, end of horizon
  double sim_rot_drift = 0;                ///< [rad]
  bool passed = false;
  std::vector<std::string> failures;       ///< human-readable reasons when !passed
};

/// Checks a plan against the problem's robot and terrain. Uses only the samples (at their own
/// spacing: sample finely, e.g. 1 ms, for SPEC §10), the robot and the terrain; its math is its
/// own (no NLP code). The simulation drifts are reported, not checked; range of motion is
/// checked only when limits.range_of_motion is finite (default: reported only).
/// problem.goal.base.pos must be resolved (z_nominal false) unless z is free.
/// Throws std::invalid_argument if the samples' feet do not match the robot.
VerifyReport Verify(const Problem& problem, const Terrain& terrain, const Trajectory& traj,
                    const VerifyLimits& limits);
/// Same, with the problem's own limits (problem.verify).
VerifyReport Verify(const Problem& problem, const Terrain& terrain, const Trajectory& traj);

}  // namespace towr
