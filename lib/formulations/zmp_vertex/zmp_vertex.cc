#include "formulations/zmp_vertex/zmp_vertex.h"

#include <cmath>
#include <limits>

#include "formulations/zmp_vertex/zmp_constraints.h"

namespace towr {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

VariableSet MakeSet(const std::string& name, const Eigen::VectorXd& guess, int offset, int size) {
  VariableSet v;
  v.name = name;
  v.initial = guess.segment(offset, size);
  v.lower = Eigen::VectorXd::Constant(size, -kInf);
  v.upper = Eigen::VectorXd::Constant(size, kInf);
  return v;
}
}  // namespace

ZmpVertexFormulation::ZmpVertexFormulation(const Problem& problem, const ContactSchedule& schedule,
                                           Options options)
    : problem_(problem),
      options_(options),
      model_(std::make_shared<const ZmpModel>(problem, schedule)) {
  const ZmpModel& m = *model_;
  const Eigen::VectorXd guess = m.InitialGuess(problem);

  // CoM: initial position and velocity fixed through the bounds.
  VariableSet com = MakeSet("com", guess, m.com_offset(), 10 * m.n_polys());
  for (int d = 0; d < 2; ++d) {
    const int i0 = m.ComIndex(0, d, 0) - m.com_offset();
    const int i1 = m.ComIndex(0, d, 1) - m.com_offset();
    com.lower[i0] = com.upper[i0] = com.initial[i0] = problem.initial.base.pos[d];
    com.lower[i1] = com.upper[i1] = com.initial[i1] = problem.initial.base.lin_vel[d] * m.poly_duration();
  }
  nlp_.AddVariables(com);

  for (int f = 0; f < m.n_feet(); ++f) {
    const int size = static_cast<int>(m.stances(f).size()) * m.vars_per_stance();
    VariableSet feet = MakeSet("feet_" + problem.robot.feet[f].name, guess, m.foot_offset(f), size);
    if (m.has_yaw()) {
      for (size_t s = 0; s < m.stances(f).size(); ++s) {
        const int i = m.FootIndex(f, static_cast<int>(s), 2) - m.foot_offset(f);
        feet.lower[i] = -problem.zmp_vertex.max_foot_yaw;
        feet.upper[i] = problem.zmp_vertex.max_foot_yaw;
      }
    }
    if (options_.fix_initial_footholds) {
      for (int c = 0; c < m.vars_per_stance(); ++c) {
        const int i = m.FootIndex(f, 0, c) - m.foot_offset(f);
        const double value = c < 2 ? problem.initial.feet[f][c] : 0.0;
        feet.lower[i] = feet.upper[i] = feet.initial[i] = value;
      }
    }
    nlp_.AddVariables(feet);
  }

  const int n_lambda = m.n_nodes() * m.n_feet() * m.n_vertices();
  VariableSet lambda = MakeSet("lambda", guess, m.lambda_offset(), n_lambda);
  for (int i = 0; i < m.n_nodes(); ++i)
    for (int f = 0; f < m.n_feet(); ++f)
      for (int v = 0; v < m.n_vertices(); ++v) {
        const int k = m.LambdaIndex(i, f, v) - m.lambda_offset();
        lambda.lower[k] = 0.0;
        lambda.upper[k] = m.nodes()[i].contact[f] ? 1.0 : 0.0;
      }
  nlp_.AddVariables(lambda);

  if (m.n_polys() > 1) nlp_.AddConstraint(std::make_unique<ComContinuityConstraint>(model_));
  nlp_.AddConstraint(std::make_unique<LipmDynamicsConstraint>(model_));
  if (options_.friction) {
    // 1 % inside the pyramid: the rows are sampled, the independent check looks every 1 ms.
    nlp_.AddConstraint(
        std::make_unique<LipmFrictionConstraint>(model_, 0.99 * problem.terrain.friction));
  }
  if (options_.range_of_motion) {
    nlp_.AddConstraint(std::make_unique<ZmpRangeOfMotionConstraint>(
        model_, problem.robot, problem.discretization.dt_range_of_motion));
  }
  nlp_.AddConstraint(std::make_unique<LoadSumConstraint>(model_));
  std::vector<int> goal_dims;
  if (!problem.goal.IsFree("x")) goal_dims.push_back(0);
  if (!problem.goal.IsFree("y")) goal_dims.push_back(1);
  nlp_.AddConstraint(std::make_unique<ComGoalConstraint>(
      model_, problem.goal.base.pos.head<2>(), problem.goal.base.lin_vel.head<2>(), goal_dims));
  if (options_.robustness_cost && problem.zmp_vertex.robustness_weight > 0)
    nlp_.AddCost(std::make_unique<RobustnessCost>(model_, problem.zmp_vertex.robustness_weight));
  nlp_.Finalize();
}

Trajectory ZmpVertexFormulation::Sample(const Eigen::VectorXd& x, double dt) const {
  const ZmpModel& m = *model_;
  const double swing_height = problem_.zmp_vertex.swing_height;
  Trajectory traj;
  for (const auto& f : problem_.robot.feet) traj.foot_names.push_back(f.name);
  const int n = static_cast<int>(std::llround(m.horizon() / dt));
  for (int k = 0; k <= n; ++k) {
    const double t = std::min(k * dt, m.horizon());
    TrajectorySample s;
    s.t = t;
    const int poly = m.PolyAt(t);
    const double tau = t - poly * m.poly_duration();
    Eigen::Vector2d pos, vel, acc;
    m.Com(x, poly, tau, &pos, &vel, &acc);
    s.base_pos << pos, m.ground_z() + m.height();
    s.base_lin_vel << vel, 0.0;
    s.base_lin_acc << acc, 0.0;
    const int node = m.NodeAt(t, /*left=*/false);
    s.has_cop = true;
    s.cop = m.Cop(x, t, node);
    // The LIPM's ground reaction force (its line of action passes through p_c and the CoM).
    const Eigen::Vector3d total(m.mass() * m.omega2() * (pos.x() - s.cop.x()),
                                m.mass() * m.omega2() * (pos.y() - s.cop.y()),
                                m.mass() * kGravity);
    for (int f = 0; f < m.n_feet(); ++f) {
      const ZmpModel::FootBlend b = m.Blend(f, t);
      FootSample foot;
      const Eigen::Vector2d p = m.FootXY(x, f, b);
      const Eigen::Vector2d pa(x[m.FootIndex(f, b.s_a, 0)], x[m.FootIndex(f, b.s_a, 1)]);
      const Eigen::Vector2d pb(x[m.FootIndex(f, b.s_b, 0)], x[m.FootIndex(f, b.s_b, 1)]);
      const Eigen::Vector2d v = b.db * (pb - pa);
      double z = 0, vz = 0;
      if (!b.stance) {
        const double u = b.tau * (1 - b.tau);
        z = swing_height * 16 * u * u;
        vz = swing_height * 32 * u * (1 - 2 * b.tau) / b.swing_time;
      }
      foot.pos << p, m.ground_z() + z;
      foot.vel << v, vz;
      foot.contact = m.InContact(f, t);
      foot.force = m.FootLoad(x, node, f) * total;
      s.feet.push_back(foot);
    }
    traj.samples.push_back(std::move(s));
  }
  for (int f = 0; f < m.n_feet(); ++f) {
    const auto& st = m.stances(f);
    int index = 0;
    for (size_t s = 0; s < st.size(); ++s) {
      PhaseRecord r;
      r.foot = f;
      r.index = index++;
      r.contact = true;
      r.t_start = st[s].t0;
      r.t_end = st[s].t1;
      r.foothold << x[m.FootIndex(f, static_cast<int>(s), 0)],
          x[m.FootIndex(f, static_cast<int>(s), 1)], m.ground_z();
      traj.phases.push_back(r);
      if (s + 1 < st.size()) {
        PhaseRecord sw;
        sw.foot = f;
        sw.index = index++;
        sw.contact = false;
        sw.t_start = st[s].t1;
        sw.t_end = st[s + 1].t0;
        traj.phases.push_back(sw);
      }
    }
  }
  return traj;
}

}  // namespace towr
