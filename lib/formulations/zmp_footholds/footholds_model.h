#pragma once
#include <vector>

#include <Eigen/Dense>

#include "formulations/zmp_footholds/phase_planner.h"

namespace towr {

/// Fixed settings shared by the variables, constraints and cost of zmp_footholds (model; the
/// decision variables x carry all values that change). Variable layout:
///  - CoM xy, one quintic per phase (3.2): r_j(t) = sum_k a_jk phi_jk(t), t in [0, T_j]
///    local time, a_{j,axis,k} at column com_offset + 12 j + 6 axis + k. The basis spans the
///    quintics like the thesis' t^k but is chosen for conditioning: phi_0 = 1, phi_1 = t/T_j,
///    and phi_2..phi_5 with orthonormal second derivatives, int_0^T phi_k'' phi_l'' dt =
///    delta_kl, so the acceleration cost (3.3) is sum_{k>=2} a_k^2 (Ipopt's limited-memory
///    Hessian starts from a multiple of the identity, which is then exact for the cost);
///  - footholds xy, one per step (the position the step's foot lands on): step s at columns
///    foothold_offset + 2 s (x) and + 1 (y). Initial footholds are constants.
struct FootholdsModel {
  StepPlan plan;
  int n_feet = 0;
  double height = 0.58;      ///< [m] walking height h (CoM above the ground)
  double gravity = 9.80665;  ///< [m/s^2]
  double margin = 0.08;      ///< [m] ZMP distance inside the support polygon (3.6)
  double reach_radius = 0.2; ///< [m] radius of the reachability disc (3.7)
  std::vector<Eigen::Vector2d> initial_feet;  ///< [m] world xy, robot order
  std::vector<Eigen::Vector2d> nominal;       ///< [m] nominal foot xy relative to the CoM
  int com_offset = 0;
  int foothold_offset = 0;
  /// foothold_of[j][i]: step variable foot i stands on in phase j (for the swinging foot:
  /// the one it lifts off from), -1 = its initial foothold.
  std::vector<std::vector<int>> foothold_of;
  /// Foothold of each foot after the last phase (the last step has landed).
  std::vector<int> foothold_final;
  /// support_order[j]: the stance feet of phase j in counter-clockwise order of the convex
  /// hull of their initial footholds (the edges of the support polygon of phase j).
  std::vector<std::vector<int>> support_order;
  /// to_monomial[j]: column k holds the coefficients of phi_jk in the powers (t/T_j)^l.
  std::vector<Eigen::Matrix<double, 6, 6>> to_monomial;

  /// Builds the layout for `plan`. Throws std::invalid_argument if a phase's stance feet span
  /// no area (fewer than 3 hull vertices).
  FootholdsModel(StepPlan plan, std::vector<Eigen::Vector2d> initial_feet,
                 std::vector<Eigen::Vector2d> nominal, double height, double margin,
                 double reach_radius);

  int n_phases() const { return static_cast<int>(plan.phases.size()); }
  int n_com_variables() const { return 12 * n_phases(); }
  int n_foothold_variables() const { return 2 * plan.n_steps(); }
  int ComCol(int phase, int axis, int k) const { return com_offset + 12 * phase + 6 * axis + k; }
  /// Column of the x coordinate of foothold `step` (y is the next), or -1 for step -1.
  int FootholdCol(int step) const { return step < 0 ? -1 : foothold_offset + 2 * step; }
  /// xy of foothold `step` at x (the initial foothold of `foot` for step -1).
  Eigen::Vector2d Foothold(const Eigen::VectorXd& x, int step, int foot) const;

  /// d^order/dt^order of phi_jk(t), k = 0..5, in phase j [1/s^order].
  Eigen::Matrix<double, 6, 1> Basis(int phase, double t, int order) const;
  /// d^order r_j / dt^order at local time t of phase j [m, m/s, m/s^2].
  Eigen::Vector2d Com(const Eigen::VectorXd& x, int phase, double t, int order) const;
  /// ZMP p_c = r - h / g r'' (thesis §3.2.4) [m].
  Eigen::Vector2d Zmp(const Eigen::VectorXd& x, int phase, double t) const;
  /// Phase index at global time t (the last phase for t >= T) and the local time in it.
  int PhaseAt(double t, double* local) const;
};

/// Instants (phase, local time) at which a constraint is evaluated: in each phase j,
/// n_j = ceil(T_j / dt) equal intervals; the interval ends k = 0..n_j (with_end) or
/// k = 0..n_j - 1.
struct Instant {
  int phase = 0;
  double t = 0;  ///< [s] local time in the phase
};
std::vector<Instant> PhaseInstants(const StepPlan& plan, double dt, bool with_end);

}  // namespace towr
