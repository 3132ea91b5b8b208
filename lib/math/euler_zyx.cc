#include "math/euler_zyx.h"

#include <cmath>

namespace towr {

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

EulerZyx::EulerZyx(const Eigen::Vector3d& e) {
  const double cf = std::cos(e[0]), sf = std::sin(e[0]);
  const double ct = std::cos(e[1]), st = std::sin(e[1]);
  const double cp = std::cos(e[2]), sp = std::sin(e[2]);
  Eigen::Matrix3d Rx, Ry, Rz, dRx, dRy, dRz;
  Rx << 1, 0, 0, 0, cf, -sf, 0, sf, cf;
  Ry << ct, 0, st, 0, 1, 0, -st, 0, ct;
  Rz << cp, -sp, 0, sp, cp, 0, 0, 0, 1;
  dRx << 0, 0, 0, 0, -sf, -cf, 0, cf, -sf;
  dRy << -st, 0, ct, 0, 0, 0, -ct, 0, -st;
  dRz << -sp, -cp, 0, cp, -sp, 0, 0, 0, 0;
  R = Rz * Ry * Rx;
  dR[0] = Rz * Ry * dRx;
  dR[1] = Rz * dRy * Rx;
  dR[2] = dRz * Ry * Rx;

  M << cp * ct, -sp, 0, sp * ct, cp, 0, -st, 0, 1;
  for (auto& m : dM) m.setZero();
  for (auto& row : ddM)
    for (auto& m : row) m.setZero();
  dM[1].col(0) << -cp * st, -sp * st, -ct;
  dM[2].col(0) << -sp * ct, cp * ct, 0;
  dM[2].col(1) << -cp, -sp, 0;
  ddM[1][1].col(0) << -cp * ct, -sp * ct, st;
  ddM[1][2].col(0) << sp * st, -cp * st, 0;
  ddM[2][1] = ddM[1][2];
  ddM[2][2].col(0) << -cp * ct, -sp * ct, 0;
  ddM[2][2].col(1) << sp, -cp, 0;
}

Eigen::Vector3d EulerZyx::OmegaDot(const Eigen::Vector3d& de, const Eigen::Vector3d& dde) const {
  return M * dde + (dM[1] * de[1] + dM[2] * de[2]) * de;
}

Eigen::Matrix3d EulerZyx::DOmegaDe(const Eigen::Vector3d& de) const {
  Eigen::Matrix3d J;
  for (int k = 0; k < 3; ++k) J.col(k) = dM[k] * de;
  return J;
}

Eigen::Matrix3d EulerZyx::DOmegaDotDe(const Eigen::Vector3d& de, const Eigen::Vector3d& dde) const {
  Eigen::Matrix3d J;
  for (int k = 0; k < 3; ++k)
    J.col(k) = dM[k] * dde + (ddM[1][k] * de[1] + ddM[2][k] * de[2]) * de;
  return J;
}

Eigen::Matrix3d EulerZyx::DOmegaDotDde(const Eigen::Vector3d& de) const {
  Eigen::Matrix3d J = dM[1] * de[1] + dM[2] * de[2];
  J.col(1) += dM[1] * de;
  J.col(2) += dM[2] * de;
  return J;
}

}  // namespace towr
