#include "formulations/zmp_footholds/zmp_footholds.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "formulations/zmp_footholds/footholds_constraints.h"
#include "formulations/zmp_footholds/support_polygon.h"

namespace towr {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

void ResolveZmpFootholds(Problem& p, double ground_height) {
  ZmpFootholdsConfig& c = p.zmp_footholds;
  if (c.walking_height_nominal) {
    c.walking_height = p.robot.NominalHeight();
    c.walking_height_nominal = false;
  }
  if (c.reach_radius_nominal) {
    double r = kInf;
    for (const auto& f : p.robot.feet) {
      r = std::min({r, f.range_of_motion.x(), f.range_of_motion.y()});
    }
    c.reach_radius = r;
    c.reach_radius_nominal = false;
  }
  for (BaseState* base : {&p.initial.base, &p.goal.base}) {
    if (!base->z_nominal) continue;
    base->pos.z() = ground_height + c.walking_height;
    base->z_nominal = false;
  }
}

ZmpFootholdsFormulation::ZmpFootholdsFormulation(const Problem& problem, double ground_height)
    : problem_(problem), ground_(ground_height) {
  const ZmpFootholdsConfig& c = problem.zmp_footholds;
  const Eigen::Vector2d start = problem.initial.base.pos.head<2>();
  const Eigen::Vector2d goal = problem.goal.base.pos.head<2>();
  StepPlan plan = PlanSteps(c, ResolveStepSequence(c, problem.robot), start, goal);
  std::vector<Eigen::Vector2d> feet, nominal;
  for (int i = 0; i < problem.robot.NumFeet(); ++i) {
    feet.push_back(problem.initial.feet[i].head<2>());
    nominal.push_back(problem.robot.feet[i].nominal_B.head<2>());
  }
  model_ = std::make_unique<FootholdsModel>(std::move(plan), feet, nominal, c.walking_height,
                                            c.margin, c.reach_radius);
  const FootholdsModel& m = *model_;

  // Initial guess (thesis §3.3.2): standing in the initial stance for the whole horizon.
  VariableSet com;
  com.name = "com";
  com.initial = Eigen::VectorXd::Zero(m.n_com_variables());
  for (int j = 0; j < m.n_phases(); ++j) {
    com.initial[m.ComCol(j, 0, 0)] = start.x();
    com.initial[m.ComCol(j, 1, 0)] = start.y();
  }
  com.lower = Eigen::VectorXd::Constant(com.size(), -kInf);
  com.upper = Eigen::VectorXd::Constant(com.size(), kInf);
  nlp_.AddVariables(com);
  if (m.plan.n_steps() > 0) {
    VariableSet footholds;
    footholds.name = "footholds";
    footholds.initial.resize(m.n_foothold_variables());
    for (int s = 0; s < m.plan.n_steps(); ++s) {
      footholds.initial.segment<2>(2 * s) = feet[m.plan.step_feet[s]];
    }
    footholds.lower = Eigen::VectorXd::Constant(footholds.size(), -kInf);
    footholds.upper = Eigen::VectorXd::Constant(footholds.size(), kInf);
    nlp_.AddVariables(footholds);
  }

  nlp_.AddConstraint(MakeComInitialConstraint(m, start, problem.initial.base.lin_vel.head<2>()));
  if (m.n_phases() > 1) nlp_.AddConstraint(MakeComContinuityConstraint(m));
  nlp_.AddConstraint(MakeComFinalConstraint(m, goal, problem.goal.base.lin_vel.head<2>(),
                                            problem.goal.IsFree("x"), problem.goal.IsFree("y")));
  nlp_.AddConstraint(MakeZmpSupportConstraint(m, c.dt_zmp));
  nlp_.AddConstraint(MakeReachabilityConstraint(m, c.dt_reachability));
  nlp_.AddCost(MakeAccelerationCost(m));
  nlp_.Finalize();
}

Trajectory ZmpFootholdsFormulation::Sample(const Eigen::VectorXd& x, double dt) const {
  const FootholdsModel& m = *model_;
  const RobotModel& robot = problem_.robot;
  const double h = m.height;
  const double mass = robot.mass;
  const double swing_height = problem_.zmp_footholds.swing_height;
  Trajectory traj;
  for (const auto& f : robot.feet) traj.foot_names.push_back(f.name);

  std::vector<double> times;
  const double horizon = m.plan.horizon;
  const int n = static_cast<int>(std::floor(horizon / dt + 1e-9));
  for (int k = 0; k <= n; ++k) times.push_back(k * dt);
  if (horizon - times.back() > 1e-9) times.push_back(horizon);

  for (double t : times) {
    double tau = 0;
    const int j = m.PhaseAt(t, &tau);
    const FootholdPhase& phase = m.plan.phases[j];
    TrajectorySample s;
    s.t = t;
    const Eigen::Vector2d r = m.Com(x, j, tau, 0);
    const Eigen::Vector2d v = m.Com(x, j, tau, 1);
    const Eigen::Vector2d a = m.Com(x, j, tau, 2);
    const Eigen::Vector2d zmp = r - h / m.gravity * a;
    s.base_pos << r, ground_ + h;
    s.base_lin_vel << v, 0.0;
    s.base_lin_acc << a, 0.0;
    s.has_cop = true;
    s.cop = zmp;
    s.has_zmp = true;
    s.zmp = zmp;

    s.feet.resize(m.n_feet);
    std::vector<Eigen::Vector2d> stance_xy;
    std::vector<int> stance_feet;
    for (int i = 0; i < m.n_feet; ++i) {
      FootSample& foot = s.feet[i];
      const Eigen::Vector2d p0 = m.Foothold(x, m.foothold_of[j][i], i);
      if (i != phase.swing_foot) {
        foot.contact = true;
        foot.pos << p0, ground_;
        stance_xy.push_back(p0);
        stance_feet.push_back(i);
        continue;
      }
      const Eigen::Vector2d p1 = m.Foothold(x, j - 1, i);  // phase j is step j - 1
      const double u = tau / phase.duration;
      const double blend = u * u * u * (10 - 15 * u + 6 * u * u);
      const double blend_d = 30 * u * u * (1 - u) * (1 - u) / phase.duration;
      const double lift = 64 * std::pow(u * (1 - u), 3);
      const double lift_d = 64 * 3 * std::pow(u * (1 - u), 2) * (1 - 2 * u) / phase.duration;
      foot.pos << p0 + blend * (p1 - p0), ground_ + swing_height * lift;
      foot.vel << blend_d * (p1 - p0), swing_height * lift_d;
    }
    // Total contact force of the LIPM, acting at the ZMP, split over the stance feet.
    const Eigen::Vector3d total(mass * a.x(), mass * a.y(), mass * m.gravity);
    const std::vector<int> hull = ConvexHullCcw(stance_xy);
    std::vector<Eigen::Vector2d> polygon;
    for (int k : hull) polygon.push_back(stance_xy[k]);
    if (polygon.size() >= 3) {
      const Eigen::VectorXd w = SupportWeights(polygon, zmp);
      for (size_t k = 0; k < hull.size(); ++k) s.feet[stance_feet[hull[k]]].force = w[k] * total;
    }
    traj.samples.push_back(std::move(s));
  }

  // phases.csv: per foot, its contact intervals with the foothold and the swings between.
  for (int i = 0; i < m.n_feet; ++i) {
    int index = 0;
    int j = 0;
    while (j < m.n_phases()) {
      const bool contact = m.plan.phases[j].swing_foot != i;
      int end = j;
      while (end + 1 < m.n_phases() && (m.plan.phases[end + 1].swing_foot != i) == contact) ++end;
      PhaseRecord rec;
      rec.foot = i;
      rec.index = index++;
      rec.contact = contact;
      rec.t_start = m.plan.phases[j].t_start;
      rec.t_end = m.plan.phases[end].t_start + m.plan.phases[end].duration;
      if (contact) rec.foothold << m.Foothold(x, m.foothold_of[j][i], i), ground_;
      traj.phases.push_back(rec);
      j = end + 1;
    }
    // The last step lands at T: a stance record of zero duration keeps its foothold.
    if (m.plan.phases.back().swing_foot == i) {
      PhaseRecord rec;
      rec.foot = i;
      rec.index = index;
      rec.contact = true;
      rec.t_start = rec.t_end = horizon;
      rec.foothold << m.Foothold(x, m.foothold_final[i], i), ground_;
      traj.phases.push_back(rec);
    }
  }
  return traj;
}

}  // namespace towr
