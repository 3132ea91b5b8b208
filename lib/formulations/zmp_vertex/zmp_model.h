#pragma once
#include <vector>

#include <Eigen/Dense>

#include "gait/gait.h"
#include "problem/problem.h"

namespace towr {

/// Layout and evaluation of the zmp_vertex decision variables (thesis ch. 4):
///
///  - CoM xy: n quartic polynomials of duration T_p, r_d(t_k + tau) = sum_i c_{k,d,i} s^i with
///    s = tau / T_p in [0, 1] (coefficients in [m], i = 0..4, d = x, y; the normalized time keeps
///    all coefficients of the same scale), height constant h above the ground.
///  - Feet: per foot and stance s the foothold p_s = (x, y) [m] and, for feet with a polygon
///    that is not a single point at the origin, the yaw alpha_s [rad]; between two stances the
///    foot moves on the cubic p(tau) = p_s + (p_{s+1} - p_s)(3 tau^2 - 2 tau^3) (zero velocity
///    at lift-off and touch-down), the same for the yaw. tau = elapsed swing time / swing time.
///  - Vertex loads lambda_{i,f,v} in [0, 1], piecewise constant on the nodes i (intervals of
///    at most cop_dt between the contact switches of all feet, so contact is constant per node).
///
/// CoP (4.17): p_c(t) = sum_f sum_v lambda_{i(t),f,v} (p_f(t) + R(alpha_f(t)) v_v).
/// Immutable after construction; all methods are pure functions of x.
class ZmpModel {
 public:
  ZmpModel(const Problem& problem, const ContactSchedule& schedule);

  struct Stance {
    double t0, t1;  ///< [s]
  };
  struct LambdaNode {
    double t0, t1;              ///< [s]
    std::vector<bool> contact;  ///< per foot, constant on [t0, t1]
  };
  /// Where a foot is at time t: blend b in [0, 1] between stance a and stance b.
  struct FootBlend {
    int s_a = 0, s_b = 0;  ///< equal in stance
    double b = 0;          ///< [-] weight of stance s_b
    double db = 0;         ///< [1/s] d b / dt
    double tau = 0;        ///< [-] swing phase (0 in stance)
    double swing_time = 0; ///< [s] duration of the swing (0 in stance)
    bool stance = true;
  };

  // --- sizes and indices (global variable indices).
  int n_feet() const { return n_feet_; }
  int n_vertices() const { return static_cast<int>(vertices_.size()); }
  int n_polys() const { return n_polys_; }
  int n_nodes() const { return static_cast<int>(nodes_.size()); }
  int n_variables() const { return n_variables_; }
  bool has_yaw() const { return has_yaw_; }
  int vars_per_stance() const { return has_yaw_ ? 3 : 2; }
  int ComIndex(int k, int dim, int i) const { return com_offset_ + (k * 2 + dim) * 5 + i; }
  /// c = 0 x, 1 y, 2 yaw (has_yaw only).
  int FootIndex(int f, int s, int c) const {
    return foot_offsets_[f] + s * vars_per_stance() + c;
  }
  int LambdaIndex(int i, int f, int v) const {
    return lambda_offset_ + (i * n_feet_ + f) * n_vertices() + v;
  }
  int com_offset() const { return com_offset_; }
  int foot_offset(int f) const { return foot_offsets_[f]; }
  int lambda_offset() const { return lambda_offset_; }

  // --- data.
  double horizon() const { return horizon_; }
  double poly_duration() const { return poly_T_; }
  double height() const { return height_; }      ///< [m] CoM above the ground
  double ground_z() const { return ground_z_; }  ///< [m]
  double omega2() const { return kGravity / height_; }  ///< [1/s^2] g / h
  double mass() const { return mass_; }
  const std::vector<Eigen::Vector2d>& vertices() const { return vertices_; }
  const std::vector<Stance>& stances(int f) const { return stances_[f]; }
  const std::vector<LambdaNode>& nodes() const { return nodes_; }
  bool InContact(int f, double t) const;
  /// Optimal loads lambda* of node i (4.20): c_f / n_v(t) for every vertex.
  double LambdaStar(int i, int f) const;

  // --- evaluation.
  /// Polynomial containing t (the last one for t = T).
  int PolyAt(double t) const;
  /// Node containing t; at a node boundary the left (earlier) or right (later) node.
  int NodeAt(double t, bool left) const;
  FootBlend Blend(int f, double t) const;

  /// d^n/dt^n of the basis function s^i (s = tau / T_p) at local time tau [s], n = 0, 1, 2.
  double ComBasis(int i, int n, double tau) const;
  /// CoM xy position, velocity, acceleration of polynomial k at local time tau.
  void Com(const Eigen::VectorXd& x, int k, double tau, Eigen::Vector2d* pos,
           Eigen::Vector2d* vel, Eigen::Vector2d* acc) const;
  Eigen::Vector2d FootXY(const Eigen::VectorXd& x, int f, const FootBlend& b) const;
  double FootYaw(const Eigen::VectorXd& x, int f, const FootBlend& b) const;
  /// World position of vertex v of foot f at yaw alpha and foot position p.
  Eigen::Vector2d VertexOffset(int v, double alpha) const;
  /// d VertexOffset / d alpha.
  Eigen::Vector2d VertexOffsetDerivative(int v, double alpha) const;
  /// CoP (4.17) at time t with the loads of node i.
  Eigen::Vector2d Cop(const Eigen::VectorXd& x, double t, int node) const;
  /// Sum of the loads of foot f at node i.
  double FootLoad(const Eigen::VectorXd& x, int node, int f) const;

  /// The initial guess of all variables (standing at the start, CoM on the straight line).
  Eigen::VectorXd InitialGuess(const Problem& problem) const;

 private:
  int n_feet_ = 0;
  int n_polys_ = 0;
  double horizon_ = 0, poly_T_ = 0, height_ = 0, ground_z_ = 0, mass_ = 0;
  bool has_yaw_ = false;
  std::vector<Eigen::Vector2d> vertices_;
  std::vector<std::vector<Stance>> stances_;
  std::vector<LambdaNode> nodes_;
  int com_offset_ = 0, lambda_offset_ = 0, n_variables_ = 0;
  std::vector<int> foot_offsets_;
};

}  // namespace towr
