#include "formulations/srbd_phase/srbd_phase.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "formulations/srbd_phase/srbd_constraints.h"
#include "math/euler_zyx.h"
#include "terrain/terrain_envelope.h"

namespace towr {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using Vec3 = Eigen::Vector3d;

/// Initial guess for the base pose at time t. The xy position and the yaw follow the straight
/// line from start to goal, at the progress BaseProgress gives for t. Under each nominal foot
/// position the ground level is estimated as the highest terrain point in 80 % of the foot's
/// range-of-motion box, not lower than the ground of the straight line (so pits and gaps are
/// crossed at the surrounding level); the base stands the nominal height above the mean of
/// these levels and is pitched and rolled like the plane through them (feet in front higher:
/// nose up). Start and goal poses are met exactly by blending the differences in linearly.
struct BasePose {
  Vec3 pos, rpy;
};

BasePose TerrainPose(const Problem& p, const Terrain& terrain, double s) {
  const Vec3 line = (1 - s) * p.initial.base.pos + s * p.goal.base.pos;
  const double yaw = (1 - s) * p.initial.base.rpy.z() + s * p.goal.base.rpy.z();
  const double c = std::cos(yaw), sn = std::sin(yaw);
  const double h_nom = p.robot.NominalHeight();
  const double floor = line.z() - h_nom;
  const int n = p.robot.NumFeet();
  std::vector<double> bx(n), by(n), g(n);
  for (int i = 0; i < n; ++i) {
    const FootModel& f = p.robot.feet[i];
    bx[i] = f.nominal_B.x();
    by[i] = f.nominal_B.y();
    double best = floor;
    for (int ix = -1; ix <= 1; ++ix)
      for (int iy = -1; iy <= 1; ++iy) {
        const double ox = bx[i] + ix * 0.8 * f.range_of_motion.x();
        const double oy = by[i] + iy * 0.8 * f.range_of_motion.y();
        best = std::max(best, terrain.Height(line.x() + c * ox - sn * oy,
                                             line.y() + sn * ox + c * oy));
      }
    g[i] = best;
  }
  // Least-squares plane g = a + b_x x + b_y y in the yawed base frame.
  double mx = 0, my = 0, mg = 0;
  for (int i = 0; i < n; ++i) {
    mx += bx[i] / n;
    my += by[i] / n;
    mg += g[i] / n;
  }
  double sxx = 0, syy = 0, sxg = 0, syg = 0;
  for (int i = 0; i < n; ++i) {
    sxx += (bx[i] - mx) * (bx[i] - mx);
    syy += (by[i] - my) * (by[i] - my);
    sxg += (bx[i] - mx) * (g[i] - mg);
    syg += (by[i] - my) * (g[i] - mg);
  }
  BasePose pose;
  pose.pos = Vec3(line.x(), line.y(), mg + h_nom);
  const double pitch = sxx > 1e-6 ? -std::atan(sxg / sxx) : 0.0;
  const double roll = syy > 1e-6 ? std::atan(syg / syy) : 0.0;
  pose.rpy = Vec3(roll, pitch, yaw);
  return pose;
}

/// Progress s(t) in [0, 1] of the base guess along the line from start to goal: the mean
/// over the feet of each foot's own progress (0 at t = 0 and 1 at the end, constant in its
/// stances; each swing advances it by the same amount, linearly in time), averaged over a
/// window of kProgressSmoothing either side (the values at 0 and T repeated beyond them) and
/// scaled to run from exactly 0 to 1. The base then stands while all feet stand and
/// moves with the feet, instead of at the mean speed from t = 0 (which starts and stops with
/// a velocity jump and leaves the base far ahead of the feet during the first stand). A foot
/// without a swing progresses linearly in time.
class BaseProgress {
 public:
  BaseProgress(const ContactSchedule& schedule, double T) {
    constexpr double kDt = 0.001;
    constexpr double kProgressSmoothing = 0.1;  // [s]
    const int n = std::max(2, static_cast<int>(std::ceil(T / kDt)) + 1);
    dt_ = T / (n - 1);
    std::vector<double> raw(n, 0.0);
    for (const FootPhases& f : schedule) {
      const int swings = CountSwings(f);
      if (swings == 0) {
        for (int j = 0; j < n; ++j) raw[j] += j * dt_ / T;
        continue;
      }
      // One pass over the samples: phase k starts at `start`, after `done` whole swings.
      size_t k = 0;
      double start = 0, done = 0;
      for (int j = 0; j < n; ++j) {
        const double t = j * dt_;
        while (k + 1 < f.durations.size() && t >= start + f.durations[k]) {
          if (!f.IsStance(k)) done += 1;
          start += f.durations[k++];
        }
        double progress = done;
        if (!f.IsStance(k)) {
          const double d = f.durations[k];
          progress += d > 0 ? std::clamp((t - start) / d, 0.0, 1.0) : 1.0;
        }
        raw[j] += progress / swings;
      }
    }
    for (double& r : raw) r /= std::max<size_t>(1, schedule.size());
    // (At most n samples either side, which already averages everything: a horizon far
    // shorter than the window must not overflow the count.)
    const int w = static_cast<int>(std::min<double>(std::round(kProgressSmoothing / dt_), n));
    s_.resize(n);
    for (int j = 0; j < n; ++j) {
      double sum = 0;
      for (int i = j - w; i <= j + w; ++i) sum += raw[std::clamp(i, 0, n - 1)];
      s_[j] = sum / (2 * w + 1);
    }
    // Exactly 0 at t = 0 and 1 at T (a swing that starts at t = 0 moves s(0) off 0).
    const double s0 = s_.front(), s1 = s_.back();
    for (int j = 0; j < n; ++j)
      s_[j] = s1 - s0 > 1e-9 ? (s_[j] - s0) / (s1 - s0) : static_cast<double>(j) / (n - 1);
  }
  double operator()(double t) const {
    const int last = static_cast<int>(s_.size()) - 1;
    const double u = std::clamp(t / dt_, 0.0, static_cast<double>(last));
    const int j = std::min(static_cast<int>(u), last - 1);
    return std::clamp(s_[j] + (u - j) * (s_[j + 1] - s_[j]), 0.0, 1.0);
  }

 private:
  double dt_;
  std::vector<double> s_;
};

BasePose BasePoseGuess(const Problem& p, const Terrain& terrain, const BaseProgress& progress,
                       double t) {
  const double s = progress(t);
  const BasePose start = TerrainPose(p, terrain, 0), end = TerrainPose(p, terrain, 1);
  BasePose pose = TerrainPose(p, terrain, s);
  pose.pos.z() += (1 - s) * (p.initial.base.pos.z() - start.pos.z()) +
                  s * (p.goal.base.pos.z() - end.pos.z());
  pose.rpy += (1 - s) * (p.initial.base.rpy - start.rpy) + s * (p.goal.base.rpy - end.rpy);
  return pose;
}

/// Initial foothold guess for `foot` at time t: the point of the foot's range-of-motion box
/// (around the nominal position under the guessed base; twice as long along x if nothing in it
/// is acceptable) whose terrain height is closest to
/// the nominal foot height, on locally even ground (no edges, gentle slope), preferring the
/// nominal position. Keeps the first guess out of gaps and off step edges.
Vec3 NominalFoothold(const Problem& p, const Terrain& terrain, const BaseProgress& progress,
                     int foot, double t) {
  const BasePose pose = BasePoseGuess(p, terrain, progress, t);
  const Vec3& r = pose.pos;
  const double yaw = pose.rpy.z();
  const FootModel& fm = p.robot.feet[foot];
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double z_des = (r + EulerZyx(pose.rpy).R * fm.nominal_B).z();
  constexpr int kNy = 5;
  constexpr double kProbe = 0.03;  // [m] neighbourhood that must be even
  Vec3 best = Vec3::Zero();
  // Pass 0 searches 80 % of the range-of-motion box; only if its best point lies more than a
  // leg length below the nominal foot height (a gap or pit), pass 1 searches twice the range
  // along x.
  for (int pass = 0; pass < 2; ++pass) {
    const int nx = pass == 0 ? 9 : 17;
    const double span = pass == 0 ? 0.8 : 2.0;
    const double w_dist = pass == 0 ? 0.02 : 0.01;
    double best_score = std::numeric_limits<double>::infinity();
    bool acceptable = false;
    for (int ix = 0; ix < nx; ++ix) {
      for (int iy = 0; iy < kNy; ++iy) {
        const double ox = (2.0 * ix / (nx - 1) - 1) * span * fm.range_of_motion.x();
        const double oy = (2.0 * iy / (kNy - 1) - 1) * 0.8 * fm.range_of_motion.y();
        const double bx = fm.nominal_B.x() + ox, by = fm.nominal_B.y() + oy;
        const double x = r.x() + c * bx - s * by, y = r.y() + s * bx + c * by;
        const double h = terrain.Height(x, y);
        double rough = 0;
        for (int k = 0; k < 4; ++k) {
          const double dx = (k == 0 ? kProbe : k == 1 ? -kProbe : 0);
          const double dy = (k == 2 ? kProbe : k == 3 ? -kProbe : 0);
          rough = std::max(rough, std::abs(terrain.Height(x + dx, y + dy) - h));
        }
        const double slope = terrain.Gradient(x, y).norm();
        const double score = std::abs(h - z_des) + 2.0 * rough + 0.05 * slope +
                             w_dist * (std::abs(ox) / fm.range_of_motion.x() +
                                       std::abs(oy) / fm.range_of_motion.y());
        if (score < best_score) {
          best_score = score;
          best = Vec3(x, y, h);
          acceptable = h > z_des - p.robot.NominalHeight();
        }
      }
    }
    if (acceptable) break;
  }
  return best;
}

}  // namespace

TaskBox TaskBoxOf(const Problem& problem) {
  Eigen::Vector2d lo = problem.initial.base.pos.head<2>(), hi = lo;
  auto add = [&](const Eigen::Vector2d& q) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  };
  add(problem.goal.base.pos.head<2>());
  for (const auto& f : problem.initial.feet) add(f.head<2>());
  double reach = 0;
  for (const auto& f : problem.robot.feet)
    reach = std::max(reach, f.nominal_B.head<2>().norm() + f.range_of_motion.head<2>().norm());
  const double pad = reach + 0.5;
  TaskBox box;
  box.lo = lo - Eigen::Vector2d::Constant(pad);
  box.hi = hi + Eigen::Vector2d::Constant(pad);
  box.resolution = std::max(0.01, std::sqrt((box.hi - box.lo).prod() / 4e5));
  return box;
}

FootholdRegions EvenGround(const Problem& problem, const Terrain& terrain) {
  constexpr double kEdgeSlope = 10.0;  // a face steeper than atan(10) = 84 deg is an edge
  // [m] footholds keep this far from edges: at least the planner's round envelope dilation
  // plus smoothing (3 + 1 cm), so that a bounded foothold stands outside that envelope's
  // ramp. (Stage 2's slope-limited envelope ramps reach farther in front of tall risers and
  // after drops: a swing that lands there comes down from above the ramp.)
  constexpr double kEdgeMargin = 0.04;
  const TaskBox box = TaskBoxOf(problem);
  return FootholdRegions(terrain, box.lo, box.hi, box.resolution, kEdgeSlope, kEdgeMargin);
}

namespace {

/// The base of plan x at the start, middle and end of [t0, t1]: position and w_R_b.
struct StanceBase {
  Vec3 r[3];
  Eigen::Matrix3d R[3];
};
StanceBase BaseOverStance(const SrbdModel& m, const Eigen::VectorXd& x, double t0, double t1) {
  StanceBase b;
  PhaseSpline::Eval lin = m.base_lin.MakeEval(), ang = m.base_ang.MakeEval();
  const double times[3] = {t0, 0.5 * (t0 + t1), t1};
  for (int s = 0; s < 3; ++s) {
    m.base_lin.Evaluate(x, times[s], lin);
    m.base_ang.Evaluate(x, times[s], ang);
    b.r[s] = lin.value[0];
    b.R[s] = EulerZyx(ang.value[0]).R;
  }
  return b;
}

/// How far [m] foot position p lies outside the foot's range-of-motion box with the base at
/// the three instants of `b` (the sum over them and the box axes; the box as in the
/// range_of_motion rows: |w_R_b^T (p - r) - nominal_B| <= range_of_motion).
double BoxExcess(const FootModel& foot, const StanceBase& b, const Vec3& p) {
  double excess = 0;
  for (int s = 0; s < 3; ++s) {
    const Vec3 p_B = b.R[s].transpose() * (p - b.r[s]);
    excess += ((p_B - foot.nominal_B).cwiseAbs() - foot.range_of_motion).cwiseMax(0.0).sum();
  }
  return excess;
}

}  // namespace

std::vector<VariableBound> EvenGroundBounds(const SrbdModel& m, const Eigen::VectorXd& x,
                                            const FootholdRegions& ground, bool choose_level) {
  constexpr double kRegionReach = 1.0;   // [m] a region side farther than this is left open
  constexpr double kRegionSearch = 0.1;  // [m] how far a foothold at an edge may be moved
  constexpr double kLevelTol = 0.05;     // [m] ... to ground of its own height
  // [-] Weight of a range-of-motion excess against the distance moved, choosing the level of
  // a foothold that has none of its own nearby: the box decides, the distance breaks ties.
  constexpr double kExcessWeight = 10.0;
  std::vector<VariableBound> bounds;
  if (!ground.has_edges()) return bounds;
  std::vector<double> durations;
  for (int i = 0; i < m.num_feet(); ++i) {
    m.motion[i].Durations(x, durations);
    double start = durations[0];
    for (int k = 1; k < m.motion[i].num_phases(); start += durations[k], ++k) {
      if (!m.IsStance(i, k)) continue;
      const int var = m.motion[i].nodes()[m.StanceNode(i, k)].pos_var;
      const Eigen::Vector2d q = x.segment<2>(var);
      auto r = ground.Around(q, x[var + 2], kRegionReach, kRegionSearch, kLevelTol);
      if (!r && choose_level && ground.Blocked(q)) {
        // Between two levels (a foothold of stage 0's plan on the smoothed copy of a riser
        // or a drop): the even ground nearby on the level the leg reaches best.
        const StanceBase base = BaseOverStance(m, x, start, start + durations[k]);
        const auto best = ground.BestEven(q, kRegionSearch, [&](const Vec3& s) {
          return kExcessWeight * BoxExcess(m.robot.feet[i], base, s) + (s.head<2>() - q).norm();
        });
        if (best) r = ground.Around(best->head<2>(), best->z(), kRegionReach, 0.0, kLevelTol);
      }
      if (!r) continue;
      if (!ground.Blocked(q)) {  // on even ground: the region holds q itself
        r->lo = r->lo.cwiseMin(q);
        r->hi = r->hi.cwiseMax(q);
      }
      for (int d = 0; d < 2; ++d) bounds.push_back({var + d, r->lo[d], r->hi[d]});
    }
  }
  return bounds;
}

void PlaceMovedFootholdsOnTerrain(const SrbdModel& m, const Eigen::VectorXd& before,
                                  Eigen::VectorXd& x) {
  for (int i = 0; i < m.num_feet(); ++i)
    for (int k = 1; k < m.motion[i].num_phases(); ++k) {
      if (!m.IsStance(i, k)) continue;
      const int var = m.motion[i].nodes()[m.StanceNode(i, k)].pos_var;
      if (x.segment<2>(var) != before.segment<2>(var))
        x[var + 2] = m.terrain.Height(x[var], x[var + 1]);
    }
}

SrbdPhaseFormulation::SrbdPhaseFormulation(const Problem& problem, const Terrain& terrain,
                                           const ContactSchedule& schedule, Options options)
    : problem_(problem),
      terrain_(terrain),
      options_(options),
      model_(std::make_unique<SrbdModel>(problem, terrain, schedule)) {
  // 1 cm grid (coarser for very large tasks). The dilated kind: smoothing one cell, the
  // dilation at least smoothing + 2 cells, the least with which it is >= the terrain.
  const TaskBox box = TaskBoxOf(problem);
  switch (options_.swing_envelope) {
    case SwingEnvelope::kNone: break;
    case SwingEnvelope::kDilated: {
      const double dilation = std::max(options_.swing_envelope_dilation, 3 * box.resolution);
      envelope_ = std::make_unique<EnvelopeTerrain>(terrain, box.lo, box.hi, box.resolution,
                                                    dilation, box.resolution);
      break;
    }
    case SwingEnvelope::kSlopeLimited:
      envelope_ = std::make_unique<EnvelopeTerrain>(EnvelopeTerrain::SlopeLimited(
          terrain, box.lo, box.hi, box.resolution, options_.swing_envelope_slope));
      break;
  }
  if (envelope_) model_->swing_terrain = envelope_.get();
  AddVariables();
  AddConstraints();
  nlp_.Finalize();
}

void SrbdPhaseFormulation::AddVariables() {
  const Problem& p = problem_;
  SrbdModel& m = *model_;
  const double T = p.duration;
  const BaseProgress progress(m.schedule, T);

  // Base linear and angular node splines (position and derivative per node).
  auto add_base = [&](PhaseSpline& spline, const std::string& name, bool angular) {
    const int nn = spline.num_nodes();
    VariableSet v;
    v.name = name;
    v.initial.setZero(6 * nn);
    v.lower.setConstant(6 * nn, -kInf);
    v.upper.setConstant(6 * nn, kInf);
    const double dt = T / (nn - 1);
    for (int n = 0; n < nn; ++n) {
      const double t = n * dt;
      auto guess = [&](double tt) {
        const BasePose b = BasePoseGuess(p, terrain_, progress, tt);
        return angular ? b.rpy : b.pos;
      };
      const Vec3 pos = guess(t);
      const double ta = std::max(t - dt, 0.0), tb = std::min(t + dt, T);
      const Vec3 vel = (guess(tb) - guess(ta)) / (tb - ta);
      v.initial.segment<3>(6 * n) = pos;
      v.initial.segment<3>(6 * n + 3) = vel;
    }
    // Initial state fixed; goal state bounded (free coordinates stay open).
    const BaseState& s0 = p.initial.base;
    const BaseState& sg = p.goal.base;
    Vec3 pos0 = angular ? s0.rpy : s0.pos;
    Vec3 vel0 = s0.lin_vel;
    Vec3 posg = angular ? sg.rpy : sg.pos;
    Vec3 velg = sg.lin_vel;
    if (angular) {
      vel0 = EulerZyx(s0.rpy).M.inverse() * s0.ang_vel;
      velg = EulerZyx(sg.rpy).M.inverse() * sg.ang_vel;
    }
    const char* names_lin[3] = {"x", "y", "z"};
    const char* names_ang[3] = {"roll", "pitch", "yaw"};
    const int last = 6 * (nn - 1);
    for (int d = 0; d < 3; ++d) {
      v.lower[d] = v.upper[d] = v.initial[d] = pos0[d];
      v.lower[3 + d] = v.upper[3 + d] = v.initial[3 + d] = vel0[d];
      if (!p.goal.IsFree(angular ? names_ang[d] : names_lin[d])) {
        v.lower[last + d] = v.upper[last + d] = v.initial[last + d] = posg[d];
      }
      v.lower[last + 3 + d] = v.upper[last + 3 + d] = v.initial[last + 3 + d] = velg[d];
    }
    const int offset = nlp_.AddVariables(v);
    for (int n = 0; n < nn; ++n) {
      spline.nodes()[n].pos_var = offset + 6 * n;
      spline.nodes()[n].vel_var = offset + 6 * n + 3;
    }
  };
  add_base(m.base_lin, "base_lin", false);
  add_base(m.base_ang, "base_ang", true);

  const auto& feet = p.robot.feet;
  for (int i = 0; i < m.num_feet(); ++i) {
    const FootPhases& fp = m.schedule[i];
    // Phase start times of the initial schedule.
    std::vector<double> start = {0};
    for (double d : fp.durations) start.push_back(start.back() + d);

    // --- switch times t_1 .. t_{K-1} (shared by the foot's motion and force splines).
    // Bounds: what the duration bounds allow (k lo <= t_k <= T - (K-k) lo, and the same
    // with hi), within switch_time_window (options_' if set, else the gait's) of the initial
    // switch time. The duration bounds themselves are the phase_durations rows.
    std::vector<int> dur_vars;
    std::vector<double> t_lower, t_upper;
    if (p.gait.optimize_timing && fp.durations.size() > 1) {
      VariableSet v;
      v.name = "switch_times_" + feet[i].name;
      const int K = static_cast<int>(fp.durations.size());
      const int nd = K - 1;
      const double lo = p.gait.phase_duration_bounds[0], hi = p.gait.phase_duration_bounds[1];
      const double window = options_.switch_time_window.value_or(p.gait.switch_time_window);
      v.initial.resize(nd);
      v.lower.resize(nd);
      v.upper.resize(nd);
      for (int k = 1; k < K; ++k) {
        const double s_lo = std::max(k * lo, T - (K - k) * hi);
        const double s_hi = std::max(s_lo, std::min(k * hi, T - (K - k) * lo));
        const double c = std::clamp(start[k], s_lo, s_hi);
        v.initial[k - 1] = c;
        v.lower[k - 1] = std::max(s_lo, c - window);
        v.upper[k - 1] = std::min(s_hi, c + window);
        t_lower.push_back(v.lower[k - 1]);
        t_upper.push_back(v.upper[k - 1]);
      }
      const int offset = nlp_.AddVariables(v);
      for (int k = 0; k < nd; ++k) dur_vars.push_back(offset + k);
    }

    // --- foot motion: stance nodes hold a position, swing nodes position and velocity
    PhaseSpline& mot = m.motion[i];
    std::vector<Vec3> node_pos(mot.num_nodes(), Vec3::Zero());
    std::vector<bool> node_set(mot.num_nodes(), false);
    for (int k = 0; k < mot.num_phases(); ++k) {
      if (!mot.phases()[k].constant) continue;
      const int n = m.StanceNode(i, k);
      const double tc = 0.5 * (start[k] + start[k + 1]);
      node_pos[n] = (k == 0) ? p.initial.feet[i] : NominalFoothold(p, terrain_, progress, i, tc);
      node_set[n] = true;
    }
    if (!node_set[0]) {  // starts in swing
      node_pos[0] = p.initial.feet[i];
      node_set[0] = true;
    }
    const int last_node = mot.num_nodes() - 1;
    if (!node_set[last_node]) {
      node_pos[last_node] = NominalFoothold(p, terrain_, progress, i, T);
      node_set[last_node] = true;
    }
    // Inner swing nodes: on the line between the neighbouring set nodes, lifted above the
    // swing envelope.
    std::vector<Vec3> node_vel(mot.num_nodes(), Vec3::Zero());
    for (int k = 0; k < mot.num_phases(); ++k) {
      if (mot.phases()[k].constant) continue;
      const int s0 = mot.PhaseFirstSegment(k);
      const int n = mot.phases()[k].polys;
      const int a = mot.segments()[s0].node0, b = mot.segments()[s0 + n - 1].node1;
      const double d = std::max(fp.durations[k], 1e-3);
      const Terrain& ground = m.SwingTerrain();
      for (int j = 1; j < n; ++j) {
        const double s = static_cast<double>(j) / n;
        Vec3 q = (1 - s) * node_pos[a] + s * node_pos[b];
        const double lift = 0.1 * std::sin(M_PI * s);
        q.z() = std::max({node_pos[a].z(), node_pos[b].z(), ground.Height(q.x(), q.y())}) + lift;
        node_pos[a + j] = q;
        node_vel[a + j] = (node_pos[b] - node_pos[a]) / d;
        node_vel[a + j].z() = 0;
      }
    }
    {
      VariableSet v;
      v.name = "motion_" + feet[i].name;
      std::vector<double> init, lo, hi;
      std::vector<int> pos_local(mot.num_nodes(), -1), vel_local(mot.num_nodes(), -1);
      for (int n = 0; n < mot.num_nodes(); ++n) {
        pos_local[n] = static_cast<int>(init.size());
        for (int d = 0; d < 3; ++d) {
          init.push_back(node_pos[n][d]);
          lo.push_back(-kInf);
          hi.push_back(kInf);
        }
        if (!mot.NodeIsConstant(n)) {
          vel_local[n] = static_cast<int>(init.size());
          for (int d = 0; d < 3; ++d) {
            init.push_back(node_vel[n][d]);
            lo.push_back(-kInf);
            hi.push_back(kInf);
          }
        }
      }
      // Initial foot position fixed (xy; z too if the foot starts in the air).
      const int dims = mot.NodeIsConstant(0) ? 2 : 3;
      for (int d = 0; d < dims; ++d) lo[d] = hi[d] = init[d] = p.initial.feet[i][d];
      if (dims == 3) {  // starts in swing: initial foot velocity zero
        for (int d = 0; d < 3; ++d) lo[vel_local[0] + d] = hi[vel_local[0] + d] = init[vel_local[0] + d] = 0;
      }
      v.initial = Eigen::Map<Eigen::VectorXd>(init.data(), init.size());
      v.lower = Eigen::Map<Eigen::VectorXd>(lo.data(), lo.size());
      v.upper = Eigen::Map<Eigen::VectorXd>(hi.data(), hi.size());
      const int offset = nlp_.AddVariables(v);
      for (int n = 0; n < mot.num_nodes(); ++n) {
        mot.nodes()[n].pos_var = offset + pos_local[n];
        mot.nodes()[n].vel_var = vel_local[n] < 0 ? -1 : offset + vel_local[n];
      }
    }

    // --- forces: nodes of stance pieces are variables, swing (constant) nodes are zero
    PhaseSpline& frc = m.force[i];
    {
      VariableSet v;
      v.name = "force_" + feet[i].name;
      std::vector<double> init;
      std::vector<int> local(frc.num_nodes(), -1);
      // Node times along the initial schedule.
      std::vector<double> node_time(frc.num_nodes(), 0);
      for (const auto& seg : frc.segments()) {
        const double d = fp.durations[seg.phase];
        node_time[seg.node0] = start[seg.phase] + d * seg.index / seg.count;
        node_time[seg.node1] = start[seg.phase] + d * (seg.index + 1) / seg.count;
      }
      for (int n = 0; n < frc.num_nodes(); ++n) {
        if (frc.NodeIsConstant(n)) continue;
        local[n] = static_cast<int>(init.size());
        // Statics: weight shared by the feet in contact at that time.
        int in_contact = 0;
        for (int j = 0; j < m.num_feet(); ++j) {
          const FootPhases& q = m.schedule[j];
          double s = 0;
          bool c = q.contact_at_start;
          for (size_t k = 0; k + 1 < q.durations.size(); ++k) {
            if (node_time[n] < s + q.durations[k]) break;
            s += q.durations[k];
            c = !c;
          }
          in_contact += c ? 1 : 0;
        }
        const double fz = in_contact > 0 ? p.robot.mass * kGravity / in_contact : 0.0;
        const double vals[6] = {0, 0, fz, 0, 0, 0};
        init.insert(init.end(), vals, vals + 6);
      }
      v.initial = Eigen::Map<Eigen::VectorXd>(init.data(), init.size());
      v.lower.setConstant(init.size(), -kInf);
      v.upper.setConstant(init.size(), kInf);
      const int offset = nlp_.AddVariables(v);
      for (int n = 0; n < frc.num_nodes(); ++n) {
        frc.nodes()[n].pos_var = local[n] < 0 ? -1 : offset + local[n];
        frc.nodes()[n].vel_var = local[n] < 0 ? -1 : offset + local[n] + 3;
      }
    }
    if (!dur_vars.empty()) {
      mot.SetTimingVariables(dur_vars, t_lower, t_upper);
      frc.SetTimingVariables(dur_vars, t_lower, t_upper);
    }
  }
}

void SrbdPhaseFormulation::AddConstraints() {
  const SrbdModel& m = *model_;
  const Discretization& disc = problem_.discretization;
  nlp_.AddConstraint(MakeDynamicsConstraint(m, TimeGrid(m.horizon, disc.dt_dynamics)));
  if (m.base_lin.segments().size() > 1) nlp_.AddConstraint(MakeBaseAccelerationContinuity(m));
  if (!options_.extra_dynamics.empty())
    nlp_.AddConstraint(MakeDynamicsBandConstraint(m, options_.extra_dynamics,
                                                  options_.dynamics_band_lin,
                                                  options_.dynamics_band_ang));
  nlp_.AddConstraint(MakeRangeOfMotionConstraint(m, TimeGrid(m.horizon, disc.dt_range_of_motion)));
  if (options_.swing_range_of_motion)
    nlp_.AddConstraint(MakeSwingRangeOfMotionConstraint(m, problem_.swing_clearance.samples,
                                                        options_.extra_range_of_motion));
  nlp_.AddConstraint(MakeTerrainConstraint(m));
  if (options_.swing_clearance && options_.swing_clearance_hull)
    nlp_.AddConstraint(MakeSwingHullConstraint(m));
  if (options_.swing_clearance &&
      (!options_.swing_clearance_hull || !options_.extra_clearance.empty())) {
    nlp_.AddConstraint(MakeSwingClearanceConstraint(
        m, options_.swing_clearance_hull ? 0 : problem_.swing_clearance.samples,
        problem_.swing_clearance.height, options_.extra_clearance));
  }
  if (options_.swing_ends) nlp_.AddConstraint(MakeSwingEndsConstraint(m));
  nlp_.AddConstraint(MakeForceConstraint(m));
  if (options_.swing_shape) nlp_.AddConstraint(MakeSwingConstraint(m));
  if (problem_.gait.optimize_timing) nlp_.AddConstraint(MakePhaseDurationConstraint(m));
}

ContactSchedule SrbdPhaseFormulation::Schedule(const Eigen::VectorXd& x) const {
  ContactSchedule s = model_->schedule;
  for (int i = 0; i < model_->num_feet(); ++i) model_->motion[i].Durations(x, s[i].durations);
  return s;
}

Trajectory SrbdPhaseFormulation::Sample(const Eigen::VectorXd& x, double dt) const {
  const SrbdModel& m = *model_;
  Trajectory traj;
  for (const auto& f : m.robot.feet) traj.foot_names.push_back(f.name);
  auto lin = m.base_lin.MakeEval(), ang = m.base_ang.MakeEval();
  std::vector<PhaseSpline::Eval> mot, frc;
  for (int i = 0; i < m.num_feet(); ++i) {
    mot.push_back(m.motion[i].MakeEval());
    frc.push_back(m.force[i].MakeEval());
  }
  const ContactSchedule sched = Schedule(x);
  const int n = static_cast<int>(std::llround(m.horizon / dt));
  for (int k = 0; k <= n; ++k) {
    const double t = std::min(k * dt, m.horizon);
    TrajectorySample s;
    s.t = t;
    m.base_lin.Evaluate(x, t, lin);
    m.base_ang.Evaluate(x, t, ang);
    s.base_pos = lin.value[0];
    s.base_lin_vel = lin.value[1];
    s.base_lin_acc = lin.value[2];
    s.base_rpy = ang.value[0];
    const EulerZyx eu(ang.value[0]);
    s.base_ang_vel = eu.Omega(ang.value[1]);
    s.base_ang_acc = eu.OmegaDot(ang.value[1], ang.value[2]);
    for (int i = 0; i < m.num_feet(); ++i) {
      m.motion[i].Evaluate(x, t, mot[i]);
      m.force[i].Evaluate(x, t, frc[i]);
      FootSample f;
      f.pos = mot[i].value[0];
      f.vel = mot[i].value[1];
      f.force = frc[i].value[0];
      const int phase = m.motion[i].segments()[mot[i].segment].phase;
      f.contact = m.IsStance(i, phase);
      s.feet.push_back(f);
    }
    traj.samples.push_back(std::move(s));
  }
  for (int i = 0; i < m.num_feet(); ++i) {
    double t0 = 0;
    for (int k = 0; k < static_cast<int>(sched[i].durations.size()); ++k) {
      PhaseRecord r;
      r.foot = i;
      r.index = k;
      r.contact = m.IsStance(i, k);
      r.t_start = t0;
      r.t_end = t0 + sched[i].durations[k];
      if (r.contact) r.foothold = m.motion[i].NodePos(x, m.StanceNode(i, k));
      t0 = r.t_end;
      traj.phases.push_back(r);
    }
  }
  return traj;
}

}  // namespace towr
