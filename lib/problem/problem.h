#pragma once
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "gait/gait.h"
#include "robots/robot_model.h"
#include "terrain/terrain.h"

namespace towr {

/// Formulations (thesis ch. 5, 4, 3). Name table: FormulationNames().
enum class Formulation { kSrbdPhase, kZmpVertex, kZmpFootholds };
const std::vector<std::pair<Formulation, std::string>>& FormulationNames();
std::string FormulationName(Formulation f);

/// Base state. A z given as `nominal` in YAML is stored as z_nominal = true and resolved to
/// "terrain height under the base + robot nominal standing height" by ResolveNominal().
struct BaseState {
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();      ///< [m] world
  bool z_nominal = true;                              ///< pos.z() is "nominal"
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();      ///< [rad] Euler ZYX (roll, pitch, yaw)
  Eigen::Vector3d lin_vel = Eigen::Vector3d::Zero();  ///< [m/s] world
  Eigen::Vector3d ang_vel = Eigen::Vector3d::Zero();  ///< [rad/s] world
};

struct InitialState {
  BaseState base;
  bool feet_nominal = true;            ///< feet below their nominal position, on the terrain
  std::vector<Eigen::Vector3d> feet;   ///< [m] world, robot order (if !feet_nominal)
};

struct GoalState {
  BaseState base;                  ///< pos, rpy, lin_vel, ang_vel at t = T
  /// Goal coordinates left free: any of x, y, z, roll, pitch, yaw.
  std::vector<std::string> free = {"z"};
  bool IsFree(const std::string& coord) const;
};

struct GaitConfig {
  std::string pattern = "walk";             ///< named pattern, or "explicit" if phases given
  int steps_per_foot = 3;                   ///< [-] swings per foot for a named pattern
  bool optimize_timing = false;             ///< phase durations become decision variables
  Eigen::Vector2d phase_duration_bounds = Eigen::Vector2d(0.1, 2.0);  ///< [s]
  /// [s] with optimize_timing, each phase switch stays within this distance of its time in
  /// the schedule the solve starts from: the gait's in stages 0 and 1, the stage-1 plan's in
  /// stage 2 and the check rounds (keeps the Jacobian sparse: a time can only fall in nearby
  /// phases).
  double switch_time_window = 0.5;
  /// With optimize_timing, on terrain that gets a stage 0 (srbd_phase): the named pattern whose
  /// stage 0 is tried when the one from `pattern` does not converge; if it converges, the plan
  /// continues from it. "none": no second try; "auto": see ResolveFallbackPattern.
  std::string fallback_pattern = "auto";
  ContactSchedule phases;                   ///< explicit schedule (pattern == "explicit")
};

struct Discretization {
  double base_poly_duration = 0.025; ///< [s] duration of each base Hermite polynomial
  double dt_dynamics = 0.025;        ///< [s] dynamics constraint spacing
  double dt_range_of_motion = 0.05;  ///< [s] range-of-motion constraint spacing
  int polys_per_swing = 2;           ///< [-] foot motion polynomials per swing
  int polys_per_stance_force = 3;    ///< [-] force polynomials per stance
};

/// Options of the zmp_vertex formulation (thesis ch. 4), the `zmp_vertex:` block.
struct ZmpVertexConfig {
  double poly_duration = 0.05;     ///< [s] duration of each quartic CoM polynomial
  double cop_dt = 0.02;            ///< [s] longest interval of constant vertex loads lambda
  double robustness_weight = 1.0;  ///< [-] weight of the robustness cost J_lambda (4.21)
  double swing_height = 0.08;      ///< [m] apex of the (fixed) vertical swing profile
  double max_foot_yaw = 0.5;       ///< [rad] foot yaw range around the base yaw (polygonal feet)
};

struct SolverConfig {
  int max_iter = 3000;
  double max_cpu_time = 60.0;        ///< [s]
  double tol = 1e-4;
  std::string hessian = "limited-memory";  ///< limited-memory | exact
  std::string linear_solver = "mumps";
  int print_level = 0;
};

/// Thresholds of the independent physics check (verify; issue 2 standard). YAML `verify:`.
struct VerifyLimits {
  double lin_residual_rms = 2.0;     ///< [m/s^2]
  double ang_residual_rms = 3.0;     ///< [rad/s^2]
  double force_violation_rel = 1e-3; ///< [-] of m g: pulling / friction pyramid / swing force
  double penetration = 0.02;         ///< [m] deepest foot below terrain
  double slip = 1e-3;                ///< [m] stance foot movement
  double stance_height = 0.02;       ///< [m] |foot z - h| in stance
  double goal_tolerance = 0.02;      ///< [m] base position at T vs goal (non-free coords)
  /// [rad/s] |omega - omega(rpy, d rpy/dt)| beyond the finite-difference error estimate;
  /// catches a wrong frame or convention (errors of the order of |omega|), not rounding.
  double omega_consistency = 1e-2;
  /// [m/s^2, rad/s^2] sampled base accelerations vs the derivative of the sampled velocities,
  /// beyond the finite-difference error estimate.
  double acceleration_consistency = 0.05;
  /// [m] largest excess of a foot over its range-of-motion box anywhere (the NLP enforces the
  /// box at instants; a little excess between them is normal); infinity = reported only.
  double range_of_motion = 0.05;
};

/// Swing clearance between the foot nodes (srbd_phase): swinging feet stay `height` above the
/// terrain at `samples` evenly spaced times inside every swing piece. On by default, on every
/// terrain (a cubic swing can dip below flat ground too); auto: on unless the terrain is flat.
/// YAML `swing_clearance:`.
struct SwingClearanceConfig {
  enum class Mode { kAuto, kOn, kOff };
  Mode mode = Mode::kOn;
  double height = 0.0;  ///< [m]
  int samples = 5;      ///< [-] per swing piece
};

struct RenderConfig {
  bool frames = true;
  bool video = true;
  double fps = 30;
  int width = 960;
  int height = 540;
};

struct OutputConfig {
  double sample_dt = 0.01;  ///< [s] trajectory.csv sampling
  RenderConfig render;
};

/// Settings of the zmp_footholds formulation (thesis ch. 3), YAML block `zmp_footholds`.
/// Only read when formulation is zmp_footholds (docs/formulation-zmp-footholds.md).
struct ZmpFootholdsConfig {
  double max_step_length = 0.25;          ///< [m] largest body advance per step cycle
  double max_body_shift = 0.1;            ///< [m] goal distances up to this: no steps
  double initial_stance_duration = 1.5;   ///< [s] four-leg stance before the first step
  double step_duration = 0.7;             ///< [s] duration of each step (one foot swinging)
  double margin = 0.08;                   ///< [m] ZMP distance inside the support polygon
  double dt_zmp = 0.2;                    ///< [s] largest spacing of the ZMP constraint
  double dt_reachability = 0.3;           ///< [s] largest spacing of the reachability disc
  bool reach_radius_nominal = true;       ///< radius = smaller xy range-of-motion half-extent
  double reach_radius = 0.2;              ///< [m] foothold deviation from nominal allowed
  bool walking_height_nominal = true;     ///< height = robot nominal standing height
  double walking_height = 0.58;           ///< [m] CoM height above the terrain
  double swing_height = 0.08;             ///< [m] apex of the (not optimized) swing profile
  std::vector<std::string> step_sequence = {"LH", "LF", "RH", "RF"};  ///< lateral walk
};

/// The fully resolved task. After LoadProblem every field holds its final value.
struct Problem {
  std::string name;
  std::string source_file;             ///< path of the problem YAML (for messages, relative paths)
  /// A place in the input: file or "--set", 1-based line and column (line 0 if not known).
  /// The loader's locations of bad input are these too.
  struct Spot {
    std::string file;
    int line = 0, column = 0;
  } goal_pos_spot;  ///< where goal.base.pos was given, for CheckPlannable's goal check
  Formulation formulation = Formulation::kSrbdPhase;
  RobotModel robot;
  TerrainConfig terrain;
  double duration = 2.0;               ///< [s] horizon T
  InitialState initial;
  GoalState goal;
  GaitConfig gait;
  Discretization discretization;
  ZmpVertexConfig zmp_vertex;          ///< used by formulation zmp_vertex only
  SolverConfig solver;
  OutputConfig output;
  ZmpFootholdsConfig zmp_footholds;    ///< formulation zmp_footholds only
  VerifyLimits verify;                 ///< limits of the independent check
  SwingClearanceConfig swing_clearance;  ///< srbd_phase
};

/// Replaces "nominal" base z and nominal feet by numbers, using the terrain:
/// base z = h(base xy) + robot nominal height; feet at base-frame nominal xy rotated by yaw,
/// z = h(foot xy). Goal z likewise. Idempotent.
void ResolveNominal(Problem& problem, const Terrain& terrain);

/// The schedule to use: the explicit phases or the named pattern built for the robot.
/// Throws InputError (key "gait") if inconsistent.
ContactSchedule ResolveSchedule(const Problem& problem);

/// The pattern gait.fallback_pattern names, "" for none. "auto" is a pattern that moves
/// feet together, which the solver was not seen to make of a walk by moving its switch
/// times (docs/formulation-srbd-phase.md, "Staged solve"): "bound" for quadrupeds,
/// "hop" for bipeds ("walk" if that is already the pattern); none for other robots, for a
/// stand and for explicit phases.
std::string ResolveFallbackPattern(const Problem& problem);

}  // namespace towr
