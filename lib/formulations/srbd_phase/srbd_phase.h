#pragma once
#include <memory>
#include <optional>

#include "formulations/srbd_phase/srbd_constraints.h"
#include "formulations/srbd_phase/srbd_model.h"
#include "nlp/nlp.h"
#include "output/trajectory.h"
#include "terrain/foothold_regions.h"
#include "terrain/terrain.h"

namespace towr {

/// The xy rectangle a task can touch: start and goal base and the initial feet, padded by
/// the legs' reach plus 0.5 m, and a grid resolution for terrain copies over it (1 cm, coarser
/// for very large tasks: at most about 4e5 cells).
struct TaskBox {
  Eigen::Vector2d lo, hi;
  double resolution = 0.01;
};
TaskBox TaskBoxOf(const Problem& problem);

/// A bound lo <= x[var] <= hi on one decision variable.
struct VariableBound {
  int var;
  double lo, hi;
};

/// The even ground of `terrain` over the task's box (TaskBoxOf, its grid): an edge is a face
/// steeper than 84 deg or a jump, and no foothold may stand within 4 cm of one.
FootholdRegions EvenGround(const Problem& problem, const Terrain& terrain);

/// Bounds that keep every stance foothold of plan x (but the initial ones, which are fixed)
/// on the even ground it stands on: its rectangle of `ground` (FootholdRegions::Around). A
/// foothold closer than the margin to an edge is moved to the nearest even ground within
/// 10 cm on its own level (within 5 cm of its height), never across the edge. With
/// `choose_level` (x is a plan on the smoothed copy of the terrain, stage 0's), a foothold
/// that has no ground of its own level there (on the copy of a riser, between the treads) is
/// moved to the even ground within 10 cm that lies least outside its range-of-motion box
/// (x's base at the start, middle and end of the stance), the nearest of those; without, it
/// is left free (on the real terrain, a foothold on a steep flank next to a rim stands where
/// stage 1 put it). The stance row p_z = h(p_xy) has no gradient on a tread or a block top,
/// so a foothold that slides over an edge is not told to come back, and one right at a riser
/// leaves the swing no room to clear it. Empty on terrain without edges.
std::vector<VariableBound> EvenGroundBounds(const SrbdModel& model, const Eigen::VectorXd& x,
                                            const FootholdRegions& ground, bool choose_level);

/// Sets the height of every stance foothold (but the initial ones) whose xy differs between
/// `before` and x (moved by EvenGroundBounds' bounds) to the model's terrain height there.
void PlaceMovedFootholdsOnTerrain(const SrbdModel& model, const Eigen::VectorXd& before,
                                  Eigen::VectorXd& x);

/// The srbd_phase formulation (thesis ch. 5): builds the NLP for a resolved problem
/// (nominal values already replaced, see ResolveNominal) and turns a solution back into a
/// sampled trajectory.
class SrbdPhaseFormulation {
 public:
  /// What swinging feet are kept above (Options::swing_envelope): the terrain itself, or one
  /// of the two smooth upper envelopes of it (EnvelopeTerrain), on which steps and edges are
  /// ramps with informative gradients.
  enum class SwingEnvelope {
    kNone,          ///< the terrain itself
    kDilated,       ///< max-filtered by swing_envelope_dilation, averaged over one cell
    kSlopeLimited,  ///< EnvelopeTerrain::SlopeLimited with swing_envelope_slope
  };
  /// Which constraint sets to build. The planner's stages choose among them
  /// (lib/planner/planner.cc; the docs explain the measurements behind each choice); the
  /// Jacobian tests switch everything on.
  struct Options {
    /// Keep swinging feet above the terrain between the nodes (swing_clearance).
    bool swing_clearance = true;
    /// With swing_clearance: the swing pieces' inner Bezier control points on or above the
    /// swing terrain (swing_clearance_hull; exact on a plane) instead of the samples, which
    /// then hold only extra_clearance. For a clearance of 0 (the planner: on flat terrain).
    bool swing_clearance_hull = false;
    /// TOWR's swing regularizer (inner swing nodes on the line between the footholds, mean
    /// swing velocity). Off by default: it slows convergence and forbids swings that go up
    /// before they go forward, which edges need.
    bool swing_shape = false;
    /// What the swing rows (inner swing nodes, swing_clearance) keep the feet above. Stance
    /// feet always stand on the terrain itself.
    SwingEnvelope swing_envelope = SwingEnvelope::kNone;
    /// [m] kDilated: how far before an edge the envelope's ramp starts (at least 3 grid
    /// cells, the least with which the envelope lies above the terrain).
    double swing_envelope_dilation = 0;
    /// [-] kSlopeLimited: the largest slope of the envelope; it is the terrain itself
    /// wherever that is no steeper, a ramp of this slope in front of steeper faces and steps.
    double swing_envelope_slope = 5.0;
    /// Lift-off and touch-down accelerations point out of the terrain (swing_ends). Off in
    /// the planner for now: it lets anymal_block converge (199 iterations, 6 cm penetration
    /// left) but pushes anymal_slope's angular residual over the limit (3.68 rad/s^2).
    bool swing_ends = false;
    /// Range of motion of swinging feet also at the swing_clearance sample times
    /// (swing_range_of_motion): the 50 ms grid alone let swings loop out of their box.
    bool swing_range_of_motion = true;
    /// Extra range-of-motion instants (t [s], foot) in swing_range_of_motion, e.g. where a
    /// solved plan left a box between the rows (the planner's check rounds). Part of that
    /// set: ignored when swing_range_of_motion is off.
    std::vector<std::pair<double, int>> extra_range_of_motion;
    /// Instants [s] between the dynamics rows where the residual is kept within a band:
    /// the `dynamics_between` set, empty by default.
    std::vector<double> extra_dynamics;
    /// Extra swing_clearance points, e.g. where a solved plan cut into the terrain between
    /// the samples (the planner's check rounds). Part of that set: ignored when
    /// swing_clearance is off.
    std::vector<PiecePoint> extra_clearance;
    double dynamics_band_lin = 1.0;  ///< [m/s^2] per linear component
    double dynamics_band_ang = 1.5;  ///< [rad/s^2], times the body inertia's diagonal
    /// [s] With optimize_timing: each switch time stays within this of its time in the
    /// schedule instead of gait.switch_time_window (the planner's solves that start from a
    /// converged stage-1 plan: LaterSwitchTimeWindow).
    std::optional<double> switch_time_window;
  };

  SrbdPhaseFormulation(const Problem& problem, const Terrain& terrain,
                       const ContactSchedule& schedule, Options options);

  Nlp& nlp() { return nlp_; }
  const Nlp& nlp() const { return nlp_; }
  const SrbdModel& model() const { return *model_; }

  /// Samples the plan every dt (and at T) [s].
  Trajectory Sample(const Eigen::VectorXd& x, double dt) const;
  /// The phase durations of each foot at x.
  ContactSchedule Schedule(const Eigen::VectorXd& x) const;

 private:
  void AddVariables();
  void AddConstraints();

  const Problem& problem_;
  const Terrain& terrain_;
  Options options_;
  std::unique_ptr<Terrain> envelope_;
  std::unique_ptr<SrbdModel> model_;
  Nlp nlp_;
};

}  // namespace towr
