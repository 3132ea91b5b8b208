#pragma once
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace towr {

/// One foot at one instant, world frame.
struct FootSample {
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();    ///< [m]
  Eigen::Vector3d vel = Eigen::Vector3d::Zero();    ///< [m/s]
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< [N] force the ground exerts on the foot
  bool contact = false;
};

/// The planned state at one instant (the rows of trajectory.csv).
struct TrajectorySample {
  double t = 0;                                          ///< [s]
  Eigen::Vector3d base_pos = Eigen::Vector3d::Zero();    ///< [m] CoM, world
  Eigen::Vector3d base_rpy = Eigen::Vector3d::Zero();    ///< [rad] Euler ZYX
  Eigen::Vector3d base_lin_vel = Eigen::Vector3d::Zero();  ///< [m/s]
  Eigen::Vector3d base_ang_vel = Eigen::Vector3d::Zero();  ///< [rad/s] world
  Eigen::Vector3d base_lin_acc = Eigen::Vector3d::Zero();  ///< [m/s^2]
  Eigen::Vector3d base_ang_acc = Eigen::Vector3d::Zero();  ///< [rad/s^2] world
  std::vector<FootSample> feet;                          ///< robot order
  bool has_cop = false;                                  ///< zmp_* formulations
  Eigen::Vector2d cop = Eigen::Vector2d::Zero();         ///< [m]
  bool has_zmp = false;                                  ///< zmp_footholds: ZMP of the LIPM
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();         ///< [m] r - h/g r''
};

/// One row of phases.csv.
struct PhaseRecord {
  int foot = 0;
  int index = 0;
  bool contact = false;
  double t_start = 0;
  double t_end = 0;
  Eigen::Vector3d foothold = Eigen::Vector3d::Zero();  ///< stance only
};

/// A solved plan: what the writers and the verifier read.
struct Trajectory {
  std::vector<std::string> foot_names;
  std::vector<TrajectorySample> samples;
  std::vector<PhaseRecord> phases;
};

/// The trajectory.csv column names, in order (a contract, SPEC §8); zmp_x, zmp_y last
/// if with_zmp (zmp_footholds).
std::vector<std::string> TrajectoryColumns(const std::vector<std::string>& foot_names,
                                           bool with_cop, bool with_zmp = false);

}  // namespace towr
