#pragma once
#include <memory>
#include <vector>

#include "formulations/srbd_phase/srbd_model.h"
#include "nlp/nlp.h"

namespace towr {

/// 0, dt, 2 dt, ... and the horizon T (if it is not on the grid) [s].
std::vector<double> TimeGrid(double horizon, double dt);

/// Single-rigid-body dynamics (thesis 5.2) at times t_k = k dt_dynamics (and T):
///   g_lin = r'' + g e_z - sum f_i / m                          = 0   [m/s^2]
///   g_ang = I_W w' + w x (I_W w) - sum (p_i - r) x f_i         = 0   [N m]
/// with I_W = R I_B R^T, w = M(e) e', w' = M e'' + M' e' (math/euler_zyx.h).
std::unique_ptr<ConstraintSet> MakeDynamicsConstraint(const SrbdModel& m,
                                                      const std::vector<double>& times);

/// The same residual at `times` between the rows above, kept within a band:
/// |g_lin| <= lin_band [m/s^2] and |g_ang,k| <= ang_band I_kk [N m] (I the body inertia).
std::unique_ptr<ConstraintSet> MakeDynamicsBandConstraint(const SrbdModel& m,
                                                          const std::vector<double>& times,
                                                          double lin_band, double ang_band);

/// Base linear and angular acceleration continuous at the base polynomial junctions [m/s^2].
std::unique_ptr<ConstraintSet> MakeBaseAccelerationContinuity(const SrbdModel& m);

/// Range of motion (thesis 5.1): -b <= R^T (p_i - r) - p_nominal_i <= b [m] at `times`.
std::unique_ptr<ConstraintSet> MakeRangeOfMotionConstraint(const SrbdModel& m,
                                                           const std::vector<double>& times);
/// Range of motion of each swinging foot at `samples` evenly spaced times inside every swing
/// piece and at the inner swing nodes, at the times of the model's schedule (exact with fixed
/// timing; with optimized timing the samples stay where the swings were when the NLP was
/// built: the gait's schedule, or for stage 2 and the check rounds the stage-1 plan's). The
/// uniform grid alone lets a swing loop far out of its box between two instants.
/// `extra` adds instants (t [s], foot) for one foot each, e.g. where a solved plan left its
/// box between the samples (RangeOfMotionExcess).
std::unique_ptr<ConstraintSet> MakeSwingRangeOfMotionConstraint(
    const SrbdModel& m, int samples, const std::vector<std::pair<double, int>>& extra = {});

/// Where the plan x leaves a foot's range-of-motion box by more than `tol` [m] on a grid of
/// spacing dt [s]: for each foot, the time of the largest excess of every run of grid times
/// above `tol`; the largest excess found anywhere goes to `max_excess` [m] if given.
std::vector<std::pair<double, int>> RangeOfMotionExcess(const SrbdModel& m,
                                                        const Eigen::VectorXd& x, double dt,
                                                        double tol,
                                                        double* max_excess = nullptr);

/// Where the plan x violates the dynamics most between the rows: for every interval
/// [t_k, t_k+1] of `times`, the RMS of the residual at 5 inner points, linear [m/s^2] and
/// angular (torque residual through the body inertia, [rad/s^2]); returns, for each interval
/// whose RMS exceeds `lin_limit` or `ang_limit`, where to add a banded row: its mid-point, or
/// if that already has one (a time of `taken` within 1e-9 s) the inner point with the
/// largest residual (relative to the limits) that has none, if any is left.
std::vector<double> DynamicsExcess(const SrbdModel& m, const Eigen::VectorXd& x,
                                   const std::vector<double>& times, double lin_limit,
                                   double ang_limit, const std::vector<double>& taken = {});

/// Foot height on the terrain in stance (5.7): p_z - h(p_x, p_y) = 0 for every stance node,
/// and >= 0 for every swing node [m].
std::unique_ptr<ConstraintSet> MakeTerrainConstraint(const SrbdModel& m);

/// A point of a foot's motion spline: `fraction` (0..1) of piece `segment` of foot `foot`.
/// It follows the piece when the phase durations change.
struct PiecePoint {
  int foot = 0, segment = 0;
  double fraction = 0;
  bool operator==(const PiecePoint& o) const {
    return foot == o.foot && segment == o.segment && fraction == o.fraction;
  }
};

/// Swing polynomials above the terrain between nodes: p_z(s T) - h(p_xy(s T)) >= clearance
/// at fractions s = j/(samples+1) of every swing piece [m], and at the `extra` points (e.g.
/// where a solved plan cut into the terrain between the samples, ClearanceExcess).
std::unique_ptr<ConstraintSet> MakeSwingClearanceConstraint(
    const SrbdModel& m, int samples, double clearance, const std::vector<PiecePoint>& extra = {});

/// Swing polynomials above a plane everywhere: the inner Bezier control points of every
/// swing piece (b1 = x0 + v0 T/3 unless x0 is a stance node, b2 = x1 - v1 T/3 unless x1 is
/// one) on or above the swing terrain, b_z - h(b_xy) >= 0 [m]. At a stance node the
/// velocity is zero and the control point is the foothold, which stands on the terrain
/// (MakeTerrainConstraint); the piece's end nodes have terrain rows of their own. On a plane h, p_z(t) - h(p_xy(t)) is a cubic whose
/// control points are those of the foot minus h, so by the convex hull property the whole
/// swing stays above the plane (the clearance of the force pieces' MakeForceConstraint,
/// applied to the feet). On other terrain the rows are a condition at the control points only.
std::unique_ptr<ConstraintSet> MakeSwingHullConstraint(const SrbdModel& m);

/// Where the plan x has a swinging foot more than `tol` [m] below the terrain itself (what
/// the check measures, also when the swing rows use an envelope): each
/// swing piece is scanned at `per_piece` + 1 evenly spaced fractions, and every run of
/// fractions deeper than `tol` gives its first, deepest and last point (each moved at least
/// one scan step inside the piece: its end nodes have terrain rows of their own). The
/// deepest penetration found goes to `deepest` [m] if given.
std::vector<PiecePoint> ClearanceExcess(const SrbdModel& m, const Eigen::VectorXd& x, double tol,
                                        int per_piece = 100, double* deepest = nullptr);

/// Feet leave and reach the ground from outside: at lift-off and touch-down of every swing
/// (velocity zero there), the foot acceleration points out of the terrain,
///   n(p_stance) . p''(lift-off) >= 0,  n(p_stance) . p''(touch-down) >= 0   [m/s^2],
/// the limit of the clearance condition at the swing's ends (where sampled clearance cannot
/// see a foot that starts on a steep flank and moves into the ground).
std::unique_ptr<ConstraintSet> MakeSwingEndsConstraint(const SrbdModel& m);

/// Unilateral force, normal-force limit and friction pyramid (5.8, 5.9) on every free force
/// node and on the inner Bezier control points of every stance force piece. By the convex
/// hull property the whole cubic force piece then stays in the (convex) pyramid [N].
std::unique_ptr<ConstraintSet> MakeForceConstraint(const SrbdModel& m);

/// Swing shape: inner swing nodes on the straight line between the footholds (xy) and
/// moving with the mean swing velocity (xy) [m], [m/s].
std::unique_ptr<ConstraintSet> MakeSwingConstraint(const SrbdModel& m);

/// Every phase of each foot with optimized timing within the duration bounds:
/// lo <= t_{k+1} - t_k <= hi (switch times t, t_0 = 0, t_K = T) [s].
std::unique_ptr<ConstraintSet> MakePhaseDurationConstraint(const SrbdModel& m);

}  // namespace towr
