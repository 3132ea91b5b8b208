#pragma once
#include <vector>

#include <Eigen/Dense>

namespace towr {

/// Indices of the convex hull of `points`, counter-clockwise, without collinear or repeated
/// points (Andrew's monotone chain). Orientation tests use a tolerance relative to the
/// point spread, so nearly collinear points are dropped instead of creating sliver edges.
/// Fewer than 3 indices means the points span no area.
std::vector<int> ConvexHullCcw(const std::vector<Eigen::Vector2d>& points);

/// Signed distance [m] of q to the line through a -> b, positive on its left (inside of a
/// counter-clockwise polygon): the normalized line equation of thesis (3.4),
/// [q_x q_y 1] n with n = [a_y - b_y, b_x - a_x, a_x b_y - b_x a_y] / |b - a|.
double SignedEdgeDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                          const Eigen::Vector2d& q);

/// Smallest signed distance of q to the edges of a counter-clockwise convex polygon
/// (> 0 inside) [m].
double InsideDistance(const std::vector<Eigen::Vector2d>& polygon_ccw, const Eigen::Vector2d& q);

/// Non-negative weights w (sum 1) of the vertices of a counter-clockwise convex polygon with
/// sum w_i v_i = q for q inside (Wachspress coordinates: barycentric on a triangle, smooth
/// inside any convex polygon). For q outside or on the boundary, the weights of the closest
/// boundary point (linear on that edge), so that sum w_i v_i != q shows the violation.
Eigen::VectorXd SupportWeights(const std::vector<Eigen::Vector2d>& polygon_ccw,
                               const Eigen::Vector2d& q);

}  // namespace towr
