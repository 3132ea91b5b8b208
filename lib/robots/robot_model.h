#pragma once
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace towr {

/// Standard gravity [m/s^2] (the value the public TOWR models use).
constexpr double kGravity = 9.80665;

/// One foot (end-effector) of a robot.
struct FootModel {
  std::string name;                                  ///< e.g. "LF"; output column prefix
  Eigen::Vector3d nominal_B = Eigen::Vector3d::Zero();  ///< [m] nominal position, base frame
  Eigen::Vector3d range_of_motion = Eigen::Vector3d(0.15, 0.1, 0.1);  ///< [m] box half-extents
};

/// Picture-only data (renderer).
struct RobotVisual {
  Eigen::Vector2d leg_lengths = Eigen::Vector2d(0.25, 0.25);     ///< [m] thigh, shank
  Eigen::Vector3d body_size = Eigen::Vector3d(0.6, 0.3, 0.15);   ///< [m] box x,y,z
  std::string mesh;                                               ///< path or empty
  double mesh_scale = 1.0;                                        ///< [-]
  Eigen::Vector3d mesh_offset = Eigen::Vector3d::Zero();          ///< [m] base frame
};

/// Single-rigid-body robot model (thesis 5.3): mass, inertia at the CoM, feet.
struct RobotModel {
  std::string name;
  double mass = 1.0;                                   ///< [kg]
  Eigen::Matrix3d inertia_B = Eigen::Matrix3d::Identity();  ///< [kg m^2] at the CoM, base frame
  std::vector<FootModel> feet;                         ///< output order
  double max_normal_force = 1000.0;                    ///< [N]
  std::vector<Eigen::Vector2d> foot_vertices = {Eigen::Vector2d::Zero()};  ///< [m] foot frame
  RobotVisual visual;

  int NumFeet() const { return static_cast<int>(feet.size()); }
  /// Standing height [m] of the base above the ground: -mean nominal z.
  double NominalHeight() const {
    double z = 0;
    for (const auto& f : feet) z += f.nominal_B.z();
    return feet.empty() ? 0.0 : -z / feet.size();
  }
};

}  // namespace towr
