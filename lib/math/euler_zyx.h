#pragma once
#include <Eigen/Dense>

namespace towr {

/// Euler angles e = (roll phi, pitch theta, yaw psi), ZYX convention:
///   w_R_b = Rz(psi) Ry(theta) Rx(phi)   (base to world).
/// World angular velocity  omega = M(e) de,  M = [Rz Ry ex, Rz ey, ez]  (depends on theta, psi);
/// world angular accel.    domega = M dde + (M_theta dtheta + M_psi dpsi) de.
/// Derivatives of R, M are analytic; the second derivatives of M are needed for d(domega)/de.
struct EulerZyx {
  /// Evaluates all quantities at e.
  explicit EulerZyx(const Eigen::Vector3d& e);

  Eigen::Matrix3d R;      ///< w_R_b
  Eigen::Matrix3d dR[3];  ///< dR/de_k
  Eigen::Matrix3d M;      ///< omega = M de
  Eigen::Matrix3d dM[3];  ///< dM/de_k (dM[0] = 0)
  Eigen::Matrix3d ddM[3][3];  ///< d2M/(de_k de_l)

  Eigen::Vector3d Omega(const Eigen::Vector3d& de) const { return M * de; }
  Eigen::Vector3d OmegaDot(const Eigen::Vector3d& de, const Eigen::Vector3d& dde) const;
  /// d omega / d e (3x3): columns dM[k] de.
  Eigen::Matrix3d DOmegaDe(const Eigen::Vector3d& de) const;
  /// d domega / d e, d de, d dde.
  Eigen::Matrix3d DOmegaDotDe(const Eigen::Vector3d& de, const Eigen::Vector3d& dde) const;
  Eigen::Matrix3d DOmegaDotDde(const Eigen::Vector3d& de) const;
};

/// Skew-symmetric matrix [v]x with [v]x u = v x u.
Eigen::Matrix3d Skew(const Eigen::Vector3d& v);

}  // namespace towr
