#pragma once
#include <memory>
#include <vector>

#include "formulations/zmp_footholds/footholds_model.h"
#include "nlp/nlp.h"

namespace towr {

/// CoM state x = [r_xy, r'_xy] (3.8), all linear in the coefficients [m, m/s]:
///  - "com_initial": x_0(0) = x_initial (4 rows);
///  - "com_continuity": x_j(T_j) - x_{j+1}(0) = 0 (4 rows per junction);
///  - "com_final": x_n(T_n) = x_final (2 velocity rows, 1 position row per axis not free).
std::unique_ptr<ConstraintSet> MakeComInitialConstraint(const FootholdsModel& m,
                                                        const Eigen::Vector2d& pos,
                                                        const Eigen::Vector2d& vel);
std::unique_ptr<ConstraintSet> MakeComContinuityConstraint(const FootholdsModel& m);
std::unique_ptr<ConstraintSet> MakeComFinalConstraint(const FootholdsModel& m,
                                                      const Eigen::Vector2d& pos,
                                                      const Eigen::Vector2d& vel, bool x_free,
                                                      bool y_free);

/// ZMP inside the support polygon (3.4, 3.6), "zmp_support": for every edge a -> b of the
/// counter-clockwise support polygon of phase j and every instant t_k of PhaseInstants(dt,
/// with ends),  [p_c(t_k) 1] n(p_a, p_b) >= margin  with p_c = r - h/g r'' and the normalized
/// line coefficients n of (3.4) [m]. Nonlinear in the footholds, linear in the CoM.
std::unique_ptr<ConstraintSet> MakeZmpSupportConstraint(const FootholdsModel& m, double dt);

/// Reachability disc (3.7), "reachability": |p_i - r(t_k) - p_nominal_i|^2 <= r^2 [m^2] for
/// every stance foot at the instants of PhaseInstants(dt, without ends), for the foot that
/// lifts off at the end of a phase at that instant, and for every foot on its final foothold
/// at T.
std::unique_ptr<ConstraintSet> MakeReachabilityConstraint(const FootholdsModel& m, double dt);

/// Acceleration cost (3.3): J = sum_j int_0^T_j |r_j''(t)|^2 dt  [m^2/s^3], exact (a
/// quadratic form of the coefficients).
std::unique_ptr<CostTerm> MakeAccelerationCost(const FootholdsModel& m);

}  // namespace towr
