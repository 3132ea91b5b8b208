#include "render/draw_list.h"

#include <cmath>

namespace towr {

Eigen::Matrix4f Camera::View() const {
  const Eigen::Vector3f f = (target - eye).normalized();
  Eigen::Vector3f s = f.cross(up);
  if (s.norm() < 1e-6f) s = f.cross(Eigen::Vector3f::UnitY());  // looking straight down
  s.normalize();
  const Eigen::Vector3f u = s.cross(f);
  Eigen::Matrix4f V = Eigen::Matrix4f::Identity();
  V.block<1, 3>(0, 0) = s.transpose();
  V.block<1, 3>(1, 0) = u.transpose();
  V.block<1, 3>(2, 0) = -f.transpose();
  V(0, 3) = -s.dot(eye);
  V(1, 3) = -u.dot(eye);
  V(2, 3) = f.dot(eye);
  return V;
}

Eigen::Matrix4f Camera::Projection(float aspect) const {
  const float t = 1.f / std::tan(0.5f * fov_y_deg * 3.14159265f / 180.f);
  Eigen::Matrix4f P = Eigen::Matrix4f::Zero();
  P(0, 0) = t / aspect;
  P(1, 1) = t;
  P(2, 2) = (z_far + z_near) / (z_near - z_far);
  P(2, 3) = 2 * z_far * z_near / (z_near - z_far);
  P(3, 2) = -1;
  return P;
}

Eigen::Matrix4f Camera::ViewProjection(float aspect) const { return Projection(aspect) * View(); }

}  // namespace towr
