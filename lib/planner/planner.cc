#include "planner/planner.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "formulations/srbd_phase/srbd_constraints.h"
#include "formulations/srbd_phase/srbd_phase.h"
#include "planner/formulation_plans.h"
#include "problem/goal_reach.h"
#include "terrain/terrain_envelope.h"
#include "verify/verify.h"
#include "problem/input_error.h"
#include "version.h"

namespace towr {

namespace {
constexpr double kVerifyDt = 0.001;  // [s] grid of the independent check (SPEC §10)
constexpr int kCheckRounds = 8;      // re-solves after a failed physics check, at most
constexpr double kRomCutTol = 0.01;  // [m] box excursions that get a row
constexpr double kStage0Smoothing = 0.05;  // [m] half-width of stage 0's terrain average
// Stage 0 gets max_iter / 10 iterations (at least 50) and max_cpu_time / 2. The iterations
// are the limit that binds (300 take 17 s on biped_chimney_lr, the slowest measured), so
// whether stage 0 is used does not depend on the machine's speed (up to ~1.7x slower),
// except where a fallback exists (kStage0GiveUpCpuFraction, below).
constexpr int kStage0IterShare = 10;
constexpr int kStage0MinIter = 50;
constexpr int kStage0CpuShare = 2;
// Stage 0 from gait.fallback_pattern gets a third of stage 0's iterations (100 of the default
// 3000): every stage 0 with optimized timing that converged in session 11's measurements took
// at most 96 (the fallback's at the issue-6 sweep's gap goals 21-29, biped_chimney_lr's hop
// 72), and a plan that passes after a failed stage 0 may need the rest of the budget (the
// sweep's gap at (1.5, 0): 691 iterations, 36 s of 60).
constexpr int kStage0FallbackShare = 3;
// When there is a fallback, stage 0 from the gait's own pattern is given up at iteration
// kStage0GiveUpIter (150 of its 300; half its iterations if that is more) if its constraint
// violation (the progress column: Ipopt's scaled inf_pr) has not once come down to
// kStage0GiveUpViolation by then. Measured (sessions 10 and 11, about 45 stage 0s): every
// stage 0 that converged was feasible (violation <= 1e-3) by iteration 105; every one that
// did not had a violation of at least 0.28 at iteration 150 (the least over its iterations
// up to 150 in session 11's sweep data). A slower stage 0 that is nearly feasible keeps its
// 300; one that is given up still has the fallback, and then the usual guess.
constexpr int kStage0GiveUpIter = 150;
constexpr double kStage0GiveUpViolation = 0.1;
// The same rule also applies once that stage 0 has used two thirds of the stage-0 time
// (20 s of the default 30), so that the fallback keeps about a third (session 15). Its
// iterations can be slow: ANYmal across a 0.7 m gap (tests/data/anymal_gap_wide.yaml) took
// 31 s for the walk's 150 on this machine's OpenBLAS kernel (its violation never below 30),
// which left the fallback less than the 1 s it needs to be tried, and the task failed; the
// fallback from the bound converges in 37 iterations (2.6-3.8 s). Of 852 first solves logged
// in sessions 9-15, every one that came down to the threshold did so within 9.1 s; the one
// known later case is this task's walk under Nehalem (iteration 145, ~28 s here by
// extrapolation), whose plan then runs out of time in stage 1. Not applied when the third
// would be under the kStage0FallbackMinCpu that the fallback needs.
constexpr double kStage0GiveUpCpuFraction = 2.0 / 3.0;
constexpr double kStage0FallbackMinCpu = 1.0;  // [s] less is not worth a fallback try
constexpr double kClearanceCutTol = 0.005;  // [m] swing penetrations that get a row
// [m] Once a round adds clearance rows, the swings of that round and the later ones stay
// above an upper envelope of the terrain that rises this far before every edge (Check rounds
// in docs/formulation-srbd-phase.md).
constexpr double kRoundEnvelopeDilation = 0.03;
// [-] Slope of the ramps of stage 2's swing envelope (79 deg): a face no steeper than this
// (a slope, a hill, the chimney walls of slope 3) is the envelope itself, a steeper one or a
// step gets a ramp of this slope in front of it (EnvelopeTerrain::SlopeLimited).
constexpr double kSwingEnvelopeSlope = 5.0;
// Stage 2's and the check rounds' switch-time window (LaterSwitchTimeWindow): this share of
// gait.switch_time_window, but not below kLaterSwitchWindowMin [s] nor above the window
// itself, so a window of kLaterSwitchWindowMin or less is kept whole (anymal_block with a
// 0.05 s window passed in 212 iterations with the whole window in stage 2, and failed with
// half of it, 394 iterations).
constexpr double kLaterSwitchWindowShare = 0.5;
constexpr double kLaterSwitchWindowMin = 0.25;
// Consecutive feasible iterates after which a solve of a feasibility problem (srbd_phase: no
// objective, so a plan that meets every row and bound is a solution) ends even if Ipopt's
// multipliers have not settled (SolverOptions::feasible_iterations; 15 is Ipopt's default
// acceptable_iter). Measured in session 10:
// anymal_block under OpenBLAS' Nehalem kernel was feasible from stage 2's 27th iteration on
// and ran 460 more into the CPU limit without.
constexpr int kFeasibleIterations = 15;

/// Sets the bounds of each listed variable (the variables of all srbd_phase NLPs of one task
/// are the same, whatever their constraint options).
void ApplyBounds(Nlp& nlp, const std::vector<VariableBound>& bounds) {
  for (const VariableBound& b : bounds) nlp.SetVariableBounds(b.var, b.lo, b.hi);
}

/// `progress` with every iteration labelled as one of solve `stage` (IterationInfo::stage,
/// a view of the label this callback owns).
ProgressCallback Staged(const ProgressCallback& progress, std::string stage) {
  if (!progress) return nullptr;
  return [progress, stage = std::move(stage)](const IterationInfo& info) {
    IterationInfo labelled = info;
    labelled.stage = stage;
    progress(labelled);
  };
}

/// Appends the values of `add` not yet in `to`. The scans compute a time the same way each
/// round, so a round that fails where the previous one did yields the identical value, which
/// must not become a second, identical row. Returns how many it appended.
template <class T>
size_t AppendMissing(std::vector<T>& to, const std::vector<T>& add) {
  const size_t before = to.size();
  for (const T& a : add)
    if (std::find(to.begin(), to.end(), a) == to.end()) to.push_back(a);
  return to.size() - before;
}

/// Adds the effort of `from` (iterations and times) to `to`: a plan's numbers are those of
/// every solve that led to it.
void AddEffort(SolverResult& to, const SolverResult& from) {
  to.iterations += from.iterations;
  to.solve_time_s += from.solve_time_s;
  to.cpu_time_s += from.cpu_time_s;
  to.eval_time_s += from.eval_time_s;
}

/// `base` with what the solves in `spent` left of the problem's max_iter and max_cpu_time
/// (at least 1 iteration and 1 s: a stage that gets nothing still ends cleanly).
SolverOptions Remaining(SolverOptions base, const Problem& p, const SolverResult& spent) {
  base.max_cpu_time = std::max(1.0, p.solver.max_cpu_time - spent.cpu_time_s);
  base.max_iter = std::max(1, p.solver.max_iter - spent.iterations);
  return base;
}

/// What a solver status that is not a success means, in a few words ("" if nothing to add).
std::string ExplainStatus(const std::string& status) {
  if (status == "Infeasible_Problem_Detected") return "the constraints are locally infeasible";
  if (status == "Restoration_Failed") return "the feasibility restoration phase failed";
  if (status == "Maximum_Iterations_Exceeded") return "solver.max_iter reached";
  if (status == "Maximum_CpuTime_Exceeded") return "solver.max_cpu_time reached";
  if (status == "Invalid_Number_Detected")
    return "a cost, constraint or derivative evaluated to NaN or Inf";
  if (status == "Diverging_Iterates") return "the iterates diverged";
  if (status == "Search_Direction_Becomes_Too_Small") return "no further progress possible";
  if (status == "Error_In_Step_Computation") return "the linear solver failed";
  if (status == "Not_Enough_Degrees_Of_Freedom") return "more equality constraints than variables";
  return "";
}
}  // namespace

std::string CheckRoundLabel(int round, const VerifyReport& check, size_t range_of_motion_instants,
                            size_t dynamics_instants, size_t clearance_points) {
  std::string label = "check round " + std::to_string(round + 1) + ":";
  char part[96];
  const char* sep = " ";
  if (clearance_points > 0) {
    std::snprintf(part, sizeof part, "%spenetration %.1f cm -> %zu clearance points", sep,
                  100 * check.max_penetration, clearance_points);
    label += part;
    sep = "; ";
  }
  if (range_of_motion_instants > 0) {
    std::snprintf(part, sizeof part, "%srange of motion %.1f cm out -> %zu box instants", sep,
                  100 * check.max_range_of_motion_violation, range_of_motion_instants);
    label += part;
    sep = "; ";
  }
  if (dynamics_instants > 0) {
    std::snprintf(part, sizeof part,
                  "%sdynamics residual RMS %.3f m/s^2, %.3f rad/s^2 -> %zu band instants", sep,
                  check.lin_residual_rms, check.ang_residual_rms, dynamics_instants);
    label += part;
  }
  return label;
}

VerifyReport VerifyPlan(const Problem& problem, const Trajectory& trajectory) {
  auto terrain = MakeTerrain(problem.terrain);
  return Verify(problem, *terrain, trajectory);
}

void FillSummary(PlanResult& result, int n_variables, int n_constraints) {
  SolveSummary& s = result.summary;
  s.status = result.solver.status;
  s.converged = result.solver.converged;
  s.iterations = result.solver.iterations;
  s.objective = result.solver.objective;
  s.solve_time_s = result.solver.solve_time_s;
  s.n_variables = n_variables;
  s.n_constraints = n_constraints;
  s.max_constraint_violation = result.solver.max_violation;
  s.n_jacobian_nonzeros = result.n_jacobian_nonzeros;
  s.eval_time_s = result.solver.eval_time_s;
  s.formulation = FormulationName(result.problem.formulation);
  s.robot = result.problem.robot.name;
  s.terrain = TerrainTypeName(result.problem.terrain.type);
  s.towr_cli_version = TOWR_CLI_VERSION;
  s.ipopt_version = SolverVersion();
  if (s.converged && result.verify.passed) {
    s.message = "converged; plan passed the independent physics check";
  } else if (s.converged) {
    s.message = "converged, but the plan failed the independent physics check";
  } else if (s.status == kStatusInterrupted) {
    s.message = "interrupted (SIGINT/SIGTERM) after " + std::to_string(s.iterations) +
                " iterations: the last iterate is written, marked converged: false";
  } else {
    const std::string why = ExplainStatus(s.status);
    s.message = "did not converge (" + s.status + (why.empty() ? "" : ": " + why) +
                "): no physically consistent plan was found; results are marked converged: false";
  }
  if (!result.planner_note.empty()) s.message += "; " + result.planner_note;
}

SolverOptions SolverOptionsFor(const Problem& p) {
  SolverOptions opt;
  opt.max_iter = p.solver.max_iter;
  opt.max_cpu_time = p.solver.max_cpu_time;
  opt.tol = p.solver.tol;
  opt.hessian = p.solver.hessian;
  opt.linear_solver = p.solver.linear_solver;
  opt.print_level = p.solver.print_level;
  // Used by the NLPs without costs: srbd_phase's, and zmp_vertex's with robustness_weight 0.
  opt.feasible_iterations = kFeasibleIterations;
  return opt;
}

SolverResult SolveTask(Nlp& nlp, const SolverOptions& options, const ProgressCallback& progress,
                       const Problem& problem, const std::string& stage,
                       std::vector<SolveStageSummary>& solves) {
  SolverResult r;
  try {
    r = SolveNlp(nlp, options, stage.empty() ? progress : Staged(progress, stage));
  } catch (const std::invalid_argument& e) {
    throw InputError(problem.source_file, 0, 0, "solver", e.what());
  }
  solves.push_back({stage.empty() ? "solve" : stage, r.status, r.iterations, r.solve_time_s,
                    nlp.n_constraints(), nlp.n_jacobian_nonzeros()});
  return r;
}

void FinishPlan(PlanResult& result, const Nlp& nlp, const Terrain& terrain,
                const std::function<Trajectory(const Eigen::VectorXd&, double)>& sample,
                const VerifyReport* check) {
  const Problem& p = result.problem;
  result.n_jacobian_nonzeros = nlp.n_jacobian_nonzeros();
  result.trajectory = sample(result.solver.x, p.output.sample_dt);
  result.verify = check ? *check : Verify(p, terrain, sample(result.solver.x, kVerifyDt));
  FillSummary(result, nlp.n_variables(), nlp.n_constraints());
  // A failed solve says which constraint stopped it (the row violated most, in its unit).
  if (!result.summary.converged && result.summary.status != kStatusInterrupted) {
    const Nlp::WorstRow worst = nlp.MostViolatedRow(result.solver.x);
    if (!worst.set.empty()) {
      char value[32];
      std::snprintf(value, sizeof value, "%.3g", worst.violation);
      result.summary.message += "; largest constraint violation: " + worst.set + " by " + value +
                                " (" + worst.label + ")";
    }
  }
}

namespace {
/// CheckPlannable, returning the terrain it built (Plan solves on it instead of building
/// the same terrain again; the loader's own checks build it before).
std::unique_ptr<Terrain> CheckedTerrain(const Problem& problem) {
  if (problem.formulation == Formulation::kZmpVertex) CheckZmpVertex(problem);
  if (problem.formulation == Formulation::kZmpFootholds) CheckZmpFootholds(problem);
  std::unique_ptr<Terrain> terrain;
  try {
    terrain = MakeTerrain(problem.terrain);
  } catch (const std::invalid_argument& e) {
    throw InputError(problem.source_file, 0, 0, "terrain", e.what());
  }
  const ContactSchedule schedule = ResolveSchedule(problem);
  if (problem.solver.hessian != "limited-memory")
    throw InputError(problem.source_file, 0, 0, "solver.hessian",
                     "only 'limited-memory' is available in this version, got '" +
                         problem.solver.hessian + "'");
  if (problem.formulation == Formulation::kSrbdPhase) {
    // A goal at which the feet cannot stand is reported at once: such tasks took the whole
    // CPU budget before ending not converged (the sweep's slope and stairs goals). Here and
    // not in the loader: `verify` and `render` load a result's problem.yaml and must check
    // or draw any plan.
    Problem resolved = problem;
    ResolveNominal(resolved, *terrain);
    const GoalReach reach = CheckGoalReach(resolved, *terrain, schedule);
    if (!reach.reachable) {
      const Problem::Spot& at = problem.goal_pos_spot;
      throw InputError(at.file.empty() ? problem.source_file : at.file, at.line, at.column,
                       "goal.base.pos", reach.why);
    }
  }
  return terrain;
}
}  // namespace

void CheckPlannable(const Problem& problem) { CheckedTerrain(problem); }

/// Stage 0's iterations: max_iter / kStage0IterShare, at least kStage0MinIter.
int Stage0Iterations(const Problem& p) {
  return std::max(kStage0MinIter, p.solver.max_iter / kStage0IterShare);
}

/// Stage 0's CPU time [s], shared with the fallback's stage 0: max_cpu_time / kStage0CpuShare.
double Stage0CpuTime(const Problem& p) { return p.solver.max_cpu_time / kStage0CpuShare; }

bool EdgeFree(const Problem& problem, const Terrain& terrain, double max_slope) {
  const TaskBox box = TaskBoxOf(problem);
  return !FootholdRegions(terrain, box.lo, box.hi, box.resolution, max_slope, 0.0).has_edges();
}

/// Stage 0 of the srbd_phase planner: the stage-1 problem (`options`) on a smoothed copy of
/// the terrain (heights averaged over +-kStage0Smoothing, a C2 B-spline). Edges, steps and
/// kinks have no gradient (or a jump) in the real terrain, so a foothold or a swing that
/// meets one is not told where to go; on the smoothed copy they are ramps of 10 cm. The
/// thesis models its gap as a parabola for the same reason (5.5.1.2). The variables do not
/// depend on the terrain (only their initial values do), so the result is a point of the
/// stage-1 problem. A try with a small share of the budget: where the smoothed problem is
/// not solved quickly (biped_chimney_lr: 1416 iterations), stage 1 starts from the usual
/// guess. None on flat ground (nothing to smooth) or when max_iter is too small to share.
/// A try from gait.fallback_pattern gets 1 / `share` of those iterations
/// (kStage0FallbackShare), and at most the time `opt` allows. `opt` may also set a
/// give-up rule (kStage0GiveUpViolation).
std::optional<SolverResult> SolveOnSmoothedTerrain(const Problem& p, const Terrain& terrain,
                                                   const ContactSchedule& schedule,
                                                   const SrbdPhaseFormulation::Options& options,
                                                   SolverOptions opt,
                                                   const ProgressCallback& progress,
                                                   const std::string& stage,
                                                   std::vector<SolveStageSummary>& solves,
                                                   int share = 1) {
  const int iterations = Stage0Iterations(p);
  if (p.terrain.type == TerrainType::kFlat || iterations > p.solver.max_iter / 2)
    return std::nullopt;
  // Grid fine enough for the average to smooth (TaskBoxOf coarsens it for large tasks).
  const TaskBox box = TaskBoxOf(p);
  const EnvelopeTerrain smoothed(terrain, box.lo, box.hi,
                                 std::min(box.resolution, 0.5 * kStage0Smoothing), 0.0,
                                 kStage0Smoothing);
  SrbdPhaseFormulation stage0(p, smoothed, schedule, options);
  opt.max_iter = std::max(1, iterations / share);
  opt.max_cpu_time = std::min(opt.max_cpu_time, Stage0CpuTime(p));
  return SolveTask(stage0.nlp(), opt, progress, p, stage, solves);
}

double LaterSwitchTimeWindow(double window) {
  return std::min(window, std::max(kLaterSwitchWindowShare * window, kLaterSwitchWindowMin));
}

PlanResult Plan(const Problem& input, const ProgressCallback& progress) {
  std::unique_ptr<Terrain> checked = CheckedTerrain(input);
  switch (input.formulation) {
    case Formulation::kZmpVertex: return PlanZmpVertex(input, progress);
    case Formulation::kZmpFootholds: return PlanZmpFootholds(input, progress);
    case Formulation::kSrbdPhase: break;
  }
  PlanResult result;
  result.problem = input;
  Problem& p = result.problem;
  const std::unique_ptr<Terrain> terrain = std::move(checked);  // of p.terrain
  ResolveNominal(p, *terrain);
  ContactSchedule schedule = ResolveSchedule(p);

  SolverOptions opt = SolverOptionsFor(p);
  // Every stage runs Ipopt's adaptive barrier strategy without its monotone fall-back
  // (session 14, SolverOptions::never_monotone_mu): in that mode the barrier parameter waits
  // for the dual infeasibility, which in these problems without an objective grows to
  // 1e7-1e10, and a stage or check round stalled for hundreds of iterations at mu = 0.4
  // (biped_run_stairs' first check round: 809; the task takes 21 iterations in all without
  // the fall-back). docs/formulation-srbd-phase.md, "Barrier strategy".
  opt.never_monotone_mu = true;
  auto solve = [&](Nlp& nlp, const std::string& stage) {
    return SolveTask(nlp, opt, progress, p, stage, result.summary.solves);
  };

  // Stage 1 without the swing-clearance rows: they make the feasible set of a swing over an
  // edge narrow and kinked, which traps Ipopt far from a motion. Stage 2 adds them and starts
  // from the stage-1 plan; it is skipped when that plan already clears the terrain.
  // On flat ground (a plane, no edge) with clearance 0 every stage has them instead, as the
  // swing pieces' Bezier control points (SrbdPhaseFormulation::Options::swing_clearance_hull),
  // which keep each swing above the plane everywhere, not only at samples. Measured in
  // session 20 (docs/formulation-srbd-phase.md, "Swing clearance on flat ground"): a
  // stage-1 plan whose swings dipped 0.2-7 mm between the samples needed a stage 2 of 4-6
  // iterations; the issue-6 sweep's flat goals with four robots 717 -> 592 iterations.
  const bool hull = p.terrain.type == TerrainType::kFlat &&
                    p.swing_clearance.mode == SwingClearanceConfig::Mode::kOn &&
                    p.swing_clearance.height == 0;
  SrbdPhaseFormulation::Options relaxed_options;
  relaxed_options.swing_clearance = hull;
  relaxed_options.swing_clearance_hull = hull;
  // Where stance feet may stand in the later stages (EvenGroundBounds, below).
  const FootholdRegions even_ground_regions = EvenGround(p, *terrain);
  // Stage 0: the same problem on a smoothed copy of the terrain first (SolveOnSmoothedTerrain).
  const std::string fallback_pattern =
      p.gait.optimize_timing ? ResolveFallbackPattern(p) : std::string();
  SolverOptions stage0_opt = opt;
  if (!fallback_pattern.empty()) {
    stage0_opt.give_up_iteration = std::max(kStage0GiveUpIter, Stage0Iterations(p) / 2);
    stage0_opt.give_up_violation = kStage0GiveUpViolation;
    if ((1.0 - kStage0GiveUpCpuFraction) * Stage0CpuTime(p) >= kStage0FallbackMinCpu)
      stage0_opt.give_up_cpu_time = kStage0GiveUpCpuFraction * Stage0CpuTime(p);
  }
  std::optional<SolverResult> zero = SolveOnSmoothedTerrain(
      p, *terrain, schedule, relaxed_options, stage0_opt, progress,
      "stage 0: smoothed terrain, gait '" + p.gait.pattern + "'", result.summary.solves);
  // With the step timing optimized, the gait is the solver's to change, but each foot keeps
  // its phases in their order, and from a walk the solver has not been seen to make two
  // feet swing together (the sweep's gap goals at x = 1.8 need a leap of the hind pair).
  // When stage 0 from the pattern does not converge, stage 0 from gait.fallback_pattern is
  // tried with a third of its iterations and what is left of its time, and if that
  // converges the plan continues from it (docs/formulation-srbd-phase.md, "Staged solve").
  // The result's problem then names the pattern it was planned from, so that solving it
  // again gives the same plan. (An interrupt that comes after stage 0 returned stops the
  // fallback's solve at its first iteration, which is then handled as one during it.)
  const double fallback_cpu = zero ? Stage0CpuTime(p) - zero->cpu_time_s : 0.0;
  if (zero && !zero->converged && zero->status != kStatusInterrupted &&
      fallback_cpu >= kStage0FallbackMinCpu &&
      !fallback_pattern.empty()) {
    Problem fallback = p;
    fallback.gait.pattern = fallback_pattern;
    fallback.gait.fallback_pattern = "none";
    fallback.gait.phases.clear();  // explicit phases are replaced by the named pattern
    const ContactSchedule fallback_schedule = ResolveSchedule(fallback);
    SolverOptions fallback_opt = opt;
    fallback_opt.max_cpu_time = fallback_cpu;  // the two stage 0s share max_cpu_time / 2
    std::optional<SolverResult> second =
        SolveOnSmoothedTerrain(fallback, *terrain, fallback_schedule, relaxed_options,
                               fallback_opt, progress,
                               "stage 0: smoothed terrain, fallback gait '" +
                                   fallback_pattern + "'",
                               result.summary.solves, kStage0FallbackShare);
    if (second && second->converged) {
      result.planner_note = "stage 0 from gait '" + p.gait.pattern +
                            "' did not converge on the smoothed terrain; planned from '" +
                            fallback_pattern + "' (gait.fallback_pattern)";
      AddEffort(*second, *zero);
      zero = second;
      schedule = fallback_schedule;
      p.gait = fallback.gait;
    } else if (second) {
      AddEffort(*zero, *second);
      // Interrupted during the fallback: the written iterate is the first stage 0's, of the
      // problem's own pattern.
      if (second->status == kStatusInterrupted) zero->status = kStatusInterrupted;
    }
  }
  // Default options: no swing-ends rows; measured, they do not make the benchmark set
  // better as a whole (docs/formulation-srbd-phase.md).
  SrbdPhaseFormulation::Options full_options;
  // swing_clearance.enabled: auto = on unless the terrain is flat (a swing over flat ground
  // has its nodes above it; the check still reports a dip between them).
  const SwingClearanceConfig::Mode mode = p.swing_clearance.mode;
  full_options.swing_clearance =
      mode == SwingClearanceConfig::Mode::kOn ||
      (mode == SwingClearanceConfig::Mode::kAuto && p.terrain.type != TerrainType::kFlat);
  full_options.swing_clearance_hull = hull;
  // The swings of stage 2 (and of the check rounds until one adds clearance rows, below)
  // stay above the slope-limited envelope of the terrain (kSwingEnvelopeSlope): the terrain
  // itself wherever it is no steeper, a ramp in front of every step and steeper face, so a
  // clearance row at a riser has a gradient that says how far back the swing must stay
  // (the terrain's own height is flat up to the riser). Measured in session 9: anymal_stairs
  // 255 -> 137 iterations, 43 -> 44 of the issue-6 sweep's 60 goals.
  using SwingEnvelope = SrbdPhaseFormulation::SwingEnvelope;
  full_options.swing_envelope =
      full_options.swing_clearance ? SwingEnvelope::kSlopeLimited : SwingEnvelope::kNone;
  full_options.swing_envelope_slope = kSwingEnvelopeSlope;
  // A converged stage-0 plan starts stage 1, its stance footholds kept on the even ground
  // they stand on (EvenGroundBounds, below): on the smoothed copy a foothold can stand on
  // the ramp that replaces an edge, which on the real terrain is a riser or a rim (the
  // thesis' gap as a 5 m deep parabola: stage 1 then hit the CPU limit; 21 iterations with).
  // A foothold halfway down such a ramp goes to the level its leg reaches, and onto the real
  // terrain's height there (EvenGroundBounds' choose_level, PlaceMovedFootholdsOnTerrain).
  auto start_from_stage0 = [&](SrbdPhaseFormulation& f) {
    if (!zero || !zero->converged) return;
    ApplyBounds(f.nlp(), EvenGroundBounds(f.model(), zero->x, even_ground_regions, true));
    f.nlp().SetInitialGuess(zero->x);
    Eigen::VectorXd start = f.nlp().InitialGuess();
    PlaceMovedFootholdsOnTerrain(f.model(), zero->x, start);
    f.nlp().SetInitialGuess(start);
  };
  SrbdPhaseFormulation relaxed(p, *terrain, schedule, relaxed_options);
  start_from_stage0(relaxed);
  if (zero) opt = Remaining(opt, p, *zero);
  // An interrupt during stage 0 ends the solve there (reported as interrupted; the written
  // iterate is then one of the smoothed-terrain problem).
  const bool stopped = zero && zero->status == kStatusInterrupted;
  // Where the terrain has no edge (no face steeper than kSwingEnvelopeSlope in the task's
  // box: slopes, hills, smooth height maps), stage 1 from a converged stage-0 plan has the
  // clearance rows too, against the slope-limited envelope as in stage 2 (which there is
  // the terrain itself), and a stage 2 runs only if the plan violates a row of it (with
  // optimized timing: a swing that moved away from its range-of-motion samples). If that
  // solve is still far from feasible at iteration kStage0GiveUpIter (the stage-0 rule), it
  // is given up and stage 1 runs without the rows as on other terrain; so it is when that
  // solve fails otherwise or uses its share of the budget (stage 0's iterations, half the
  // time left). Measured in session 20 (docs/formulation-srbd-phase.md, "Stage 1 with
  // clearance where there is no edge"): the five such public problems 288 -> 224
  // iterations; a biped over the slope's crest wandered for 1511 iterations without the
  // give-up.
  bool kept_try = false;               // stage 1 is that try
  std::optional<SolverResult> tried;  // that try, when it was dropped
  SolverResult first;
  if (!stopped && full_options.swing_clearance && !hull && zero && zero->converged &&
      EdgeFree(p, *terrain, kSwingEnvelopeSlope)) {
    // The full problem (as stage 2's, on the gait's schedule and window).
    SrbdPhaseFormulation cleared(p, *terrain, schedule, full_options);
    start_from_stage0(cleared);
    // A try: at most stage 0's iterations and half the time left, given up like stage 0.
    SolverOptions try_opt = opt;
    try_opt.max_iter = std::min(opt.max_iter, Stage0Iterations(p));
    try_opt.max_cpu_time = 0.5 * opt.max_cpu_time;
    try_opt.give_up_iteration = kStage0GiveUpIter;
    try_opt.give_up_violation = kStage0GiveUpViolation;
    SolverResult r = SolveTask(cleared.nlp(), try_opt, progress, p,
                               "stage 1: real terrain, with swing clearance (no edges)",
                               result.summary.solves);
    AddEffort(r, *zero);
    // Kept if it converged or was interrupted, or if nothing is left for stage 1 without
    // the rows (1 s and 1 iteration, as for any stage).
    const bool left = p.solver.max_cpu_time - r.cpu_time_s >= 1.0 &&
                      p.solver.max_iter - r.iterations >= 1;
    if (r.converged || r.status == kStatusInterrupted || !left) {
      kept_try = true;
      first = r;
    } else {
      opt = Remaining(opt, p, r);
      tried = r;
    }
  }
  if (stopped) {
    first = *zero;
  } else if (!kept_try) {
    first = solve(relaxed.nlp(), hull ? "stage 1: flat terrain, swings above it everywhere"
                                      : "stage 1: real terrain, without swing clearance");
    if (tried) AddEffort(first, *tried);  // which includes stage 0's
    else if (zero) AddEffort(first, *zero);
  }
  const bool clearance_in_stage1 = hull || kept_try;
  // Stage 2 and the check rounds take the converged stage-1 plan's timing as their initial
  // schedule (with fixed timing it is the gait's): each switch time's window is centred on
  // where stage 1 put it (not on the gait's initial time, whose window stage 1 may have used
  // up on one side), and the swing range-of-motion samples sit in the
  // swings of the plan they start from. The variables are the same (only their bounds and
  // the pattern move), so the stage-1 plan is a point of the new problem. Measured in
  // session 10 (docs/formulation-srbd-phase.md, "Staged solve").
  const ContactSchedule later_schedule = first.converged ? relaxed.Schedule(first.x) : schedule;
  // From a converged stage-1 plan each switch moves within LaterSwitchTimeWindow (half the
  // window, at least 0.25 s): a time sample can then fall in fewer phases, so the rows touch
  // fewer nodes (PhaseSpline::PossibleNodes) and MUMPS factors a sparser matrix. Measured in
  // session 18 (docs/formulation-srbd-phase.md, "Staged solve"): stage 2's Jacobian 9-16 %
  // smaller (anymal_block 171.0k -> 144.6k entries), the same passes on the four sets in
  // 11319 -> 10929 iterations.
  if (first.converged && p.gait.optimize_timing)
    full_options.switch_time_window = LaterSwitchTimeWindow(p.gait.switch_time_window);
  SrbdPhaseFormulation full(p, *terrain, later_schedule, full_options);
  // Whether the stage-1 plan already solves the full problem, judged on its rows and its
  // own bounds (the even-ground bounds below are a choice of the planner for the later
  // stages, not part of what a solution is).
  const double first_violation = full.nlp().MaxViolation(first.x);
  // Stage 2 and the check rounds keep the stance footholds of a converged stage-1 plan on
  // the even ground they stand on (EvenGroundBounds): without, anymal_stairs' last front
  // footholds slid over the drop at x = 2.4 while the clearance rows lifted the swings, and
  // nothing on the flat tread tells them to come back.
  const std::vector<VariableBound> even_ground =
      first.converged ? EvenGroundBounds(relaxed.model(), first.x, even_ground_regions, false)
                      : std::vector<VariableBound>{};
  ApplyBounds(full.nlp(), even_ground);
  full.nlp().SetInitialGuess(first.x);
  result.solver = first;
  // Stage 2 runs unless stage 1 already clears the terrain, or used up the time budget (a
  // solve must end within max_cpu_time).
  const bool out_of_time = first.status == "Maximum_CpuTime_Exceeded" ||
                           first.status == kStatusInterrupted ||
                           first.cpu_time_s >= p.solver.max_cpu_time;
  if (!out_of_time && full_options.swing_clearance &&
      (!first.converged || first_violation > opt.constr_viol_tol)) {
    opt = Remaining(opt, p, first);
    result.solver = solve(full.nlp(), clearance_in_stage1 && first.converged
                                          ? "stage 2: on the stage-1 plan's timing"
                                          : "stage 2: with swing clearance");
    AddEffort(result.solver, first);
  } else {
    result.solver.max_violation = first_violation;
    // Out of time with swings still in the ground: not a solution of the full problem.
    if (result.solver.max_violation > opt.constr_viol_tol) result.solver.converged = false;
  }
  // Check rounds: a converged plan that fails the independent check because a foot leaves
  // its box between the rows (with optimized timing a swing can move away from the swing
  // samples, which sit at the stage-1 plan's schedule) or because the dynamics residual
  // between the rows is too large, or because a swing cuts into the terrain between the clearance samples,
  // is solved again from itself, with range-of-motion rows where it left a box, banded
  // dynamics rows in the intervals of the dynamics grid whose residual is too large and
  // clearance rows where a swing is below the terrain; from the first round with clearance
  // rows on, the swings stay above an envelope of the terrain that rises 3 cm before each
  // edge, so that a swing cannot cut a riser's corner between two samples less than that
  // apart in xy (rows at the cut alone let the next plan cut in next to them: anymal_stairs
  // went 10.3 -> 8.8 cm and ran out of time). At most kCheckRounds, within the time
  // budget; a round that does not converge is dropped (the plan before it is reported, with
  // its failed check); a converged round is kept even if its plan still fails the check (the
  // check then says why).
  SrbdPhaseFormulation* final_formulation = &full;
  std::vector<std::unique_ptr<SrbdPhaseFormulation>> rounds;
  SrbdPhaseFormulation::Options round_options = full_options;
  std::optional<VerifyReport> check;  // of result.solver.x, once computed
  for (int round = 0; round < kCheckRounds && result.solver.converged && !SolverStopRequested();
       ++round) {
    check = Verify(p, *terrain, final_formulation->Sample(result.solver.x, kVerifyDt));
    if (check->passed) break;
    const SrbdModel& model = final_formulation->model();
    std::vector<std::pair<double, int>> rom_cuts;
    if (check->max_range_of_motion_violation > p.verify.range_of_motion)
      rom_cuts = RangeOfMotionExcess(model, result.solver.x, kVerifyDt, kRomCutTol);
    std::vector<PiecePoint> clearance_cuts;
    if (check->max_penetration > p.verify.penetration && round_options.swing_clearance)
      clearance_cuts = ClearanceExcess(model, result.solver.x, kClearanceCutTol);
    std::vector<double> dyn_cuts;
    if (check->lin_residual_rms > p.verify.lin_residual_rms ||
        check->ang_residual_rms > p.verify.ang_residual_rms)
      dyn_cuts = DynamicsExcess(model, result.solver.x,
                                TimeGrid(p.duration, p.discretization.dt_dynamics),
                                p.verify.lin_residual_rms, p.verify.ang_residual_rms,
                                round_options.extra_dynamics);
    if (p.solver.max_cpu_time - result.solver.cpu_time_s < 1.0 ||
        p.solver.max_iter - result.solver.iterations < 1)
      break;
    const size_t rom_added = AppendMissing(round_options.extra_range_of_motion, rom_cuts);
    const size_t dyn_added = AppendMissing(round_options.extra_dynamics, dyn_cuts);
    const size_t clearance_added = AppendMissing(round_options.extra_clearance, clearance_cuts);
    if (!clearance_cuts.empty()) {
      round_options.swing_envelope = SwingEnvelope::kDilated;
      round_options.swing_envelope_dilation = kRoundEnvelopeDilation;
    }
    if (rom_added + dyn_added + clearance_added == 0)
      break;  // nothing new to add: the same problem again would end the same way
    rounds.push_back(
        std::make_unique<SrbdPhaseFormulation>(p, *terrain, later_schedule, round_options));
    SrbdPhaseFormulation& next = *rounds.back();
    ApplyBounds(next.nlp(), even_ground);
    next.nlp().SetInitialGuess(result.solver.x);
    opt = Remaining(opt, p, result.solver);
    SolverResult r = solve(
        next.nlp(), CheckRoundLabel(round, *check, rom_added, dyn_added, clearance_added));
    if (!r.converged && r.status != kStatusInterrupted) {
      AddEffort(result.solver, r);  // the time spent counts; the plan stays the one checked
      break;
    }
    // Converged, or interrupted (reported as such, with the round's iterate).
    AddEffort(r, result.solver);
    result.solver = r;
    final_formulation = &next;
    check.reset();
  }
  FinishPlan(
      result, final_formulation->nlp(), *terrain,
      [&](const Eigen::VectorXd& x, double dt) { return final_formulation->Sample(x, dt); },
      check ? &*check : nullptr);
  return result;
}

}  // namespace towr
