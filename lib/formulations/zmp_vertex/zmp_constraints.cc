#include "formulations/zmp_vertex/zmp_constraints.h"

#include <cmath>
#include <utility>

namespace towr {

namespace {

/// CoP (4.17) with the loads of `node` and the feet where `blend` puts them.
Eigen::Vector2d CopAt(const ZmpModel& m, const Eigen::VectorXd& x, int node,
                      const std::vector<ZmpModel::FootBlend>& blend) {
  Eigen::Vector2d cop = Eigen::Vector2d::Zero();
  for (int f = 0; f < m.n_feet(); ++f) {
    const Eigen::Vector2d foot = m.FootXY(x, f, blend[f]);
    const double alpha = m.FootYaw(x, f, blend[f]);
    for (int v = 0; v < m.n_vertices(); ++v)
      cop += x[m.LambdaIndex(node, f, v)] * (foot + m.VertexOffset(v, alpha));
  }
  return cop;
}

/// Emits scale * d p_c,d / dx for row `row` (loads, footholds, foot yaws).
void AddCopJacobian(const ZmpModel& m, const Eigen::VectorXd& x, int node,
                    const std::vector<ZmpModel::FootBlend>& blend, int d, double scale, int row,
                    JacobianWriter& jac) {
  for (int f = 0; f < m.n_feet(); ++f) {
    const ZmpModel::FootBlend& b = blend[f];
    const Eigen::Vector2d foot = m.FootXY(x, f, b);
    const double alpha = m.FootYaw(x, f, b);
    double load = 0, dyaw = 0;
    for (int v = 0; v < m.n_vertices(); ++v) {
      const double lambda = x[m.LambdaIndex(node, f, v)];
      load += lambda;
      if (m.has_yaw()) dyaw += lambda * m.VertexOffsetDerivative(v, alpha)[d];
      jac.Add(row, m.LambdaIndex(node, f, v), scale * (foot[d] + m.VertexOffset(v, alpha)[d]));
    }
    if (b.s_a == b.s_b) {
      jac.Add(row, m.FootIndex(f, b.s_a, d), scale * load);
      if (m.has_yaw()) jac.Add(row, m.FootIndex(f, b.s_a, 2), scale * dyaw);
    } else {
      jac.Add(row, m.FootIndex(f, b.s_a, d), scale * load * (1 - b.b));
      jac.Add(row, m.FootIndex(f, b.s_b, d), scale * load * b.b);
      if (m.has_yaw()) {
        jac.Add(row, m.FootIndex(f, b.s_a, 2), scale * dyaw * (1 - b.b));
        jac.Add(row, m.FootIndex(f, b.s_b, 2), scale * dyaw * b.b);
      }
    }
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
ComContinuityConstraint::ComContinuityConstraint(ZmpModelPtr model)
    : ConstraintSet("com_continuity", 4 * (model->n_polys() - 1)), m_(std::move(model)) {}

void ComContinuityConstraint::Bounds(Eigen::Ref<Eigen::VectorXd> lo,
                                     Eigen::Ref<Eigen::VectorXd> hi) const {
  lo.setZero();
  hi.setZero();
}

void ComContinuityConstraint::Evaluate(const Eigen::VectorXd& x,
                                       Eigen::Ref<Eigen::VectorXd> g) const {
  const double T = m_->poly_duration();
  for (int k = 0; k + 1 < m_->n_polys(); ++k) {
    Eigen::Vector2d p_end, v_end, p_start, v_start;
    m_->Com(x, k, T, &p_end, &v_end, nullptr);
    m_->Com(x, k + 1, 0.0, &p_start, &v_start, nullptr);
    g.segment<2>(4 * k) = p_end - p_start;
    g.segment<2>(4 * k + 2) = v_end - v_start;
  }
}

void ComContinuityConstraint::Jacobian(const Eigen::VectorXd&, JacobianWriter& jac) const {
  const double T = m_->poly_duration();
  for (int k = 0; k + 1 < m_->n_polys(); ++k) {
    for (int d = 0; d < 2; ++d) {
      const int row_p = 4 * k + d, row_v = 4 * k + 2 + d;
      for (int i = 0; i <= 4; ++i) jac.Add(row_p, m_->ComIndex(k, d, i), m_->ComBasis(i, 0, T));
      jac.Add(row_p, m_->ComIndex(k + 1, d, 0), -m_->ComBasis(0, 0, 0.0));
      for (int i = 1; i <= 4; ++i) jac.Add(row_v, m_->ComIndex(k, d, i), m_->ComBasis(i, 1, T));
      jac.Add(row_v, m_->ComIndex(k + 1, d, 1), -m_->ComBasis(1, 1, 0.0));
    }
  }
}

// ---------------------------------------------------------------------------------------------
ComGoalConstraint::ComGoalConstraint(ZmpModelPtr model, const Eigen::Vector2d& pos,
                                     const Eigen::Vector2d& vel, std::vector<int> pos_dims)
    : ConstraintSet("com_goal", static_cast<int>(pos_dims.size()) + 2),
      m_(std::move(model)),
      pos_(pos),
      vel_(vel),
      pos_dims_(std::move(pos_dims)) {}

void ComGoalConstraint::Bounds(Eigen::Ref<Eigen::VectorXd> lo,
                               Eigen::Ref<Eigen::VectorXd> hi) const {
  const int n = static_cast<int>(pos_dims_.size());
  for (int r = 0; r < n; ++r) lo[r] = hi[r] = pos_[pos_dims_[r]];
  lo.segment<2>(n) = vel_;
  hi.segment<2>(n) = vel_;
}

void ComGoalConstraint::Evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const {
  Eigen::Vector2d p, v;
  m_->Com(x, m_->n_polys() - 1, m_->poly_duration(), &p, &v, nullptr);
  const int n = static_cast<int>(pos_dims_.size());
  for (int r = 0; r < n; ++r) g[r] = p[pos_dims_[r]];
  g.segment<2>(n) = v;
}

void ComGoalConstraint::Jacobian(const Eigen::VectorXd&, JacobianWriter& jac) const {
  const int k = m_->n_polys() - 1;
  const double T = m_->poly_duration();
  const int n = static_cast<int>(pos_dims_.size());
  for (int r = 0; r < n; ++r)
    for (int i = 0; i <= 4; ++i)
      jac.Add(r, m_->ComIndex(k, pos_dims_[r], i), m_->ComBasis(i, 0, T));
  for (int d = 0; d < 2; ++d)
    for (int i = 1; i <= 4; ++i) jac.Add(n + d, m_->ComIndex(k, d, i), m_->ComBasis(i, 1, T));
}

// ---------------------------------------------------------------------------------------------
LipmDynamicsConstraint::LipmDynamicsConstraint(ZmpModelPtr model)
    : ConstraintSet("lipm_dynamics", 6 * model->n_polys()), m_(std::move(model)) {
  const double T = m_->poly_duration();
  for (int k = 0; k < m_->n_polys(); ++k) {
    for (int j = 0; j < 3; ++j) {
      Point p;
      p.poly = k;
      p.tau = 0.5 * j * T;
      p.t = k * T + p.tau;
      p.node = m_->NodeAt(p.t, /*left=*/j == 2);
      for (int f = 0; f < m_->n_feet(); ++f) p.blend.push_back(m_->Blend(f, p.t));
      points_.push_back(std::move(p));
    }
  }
}

void LipmDynamicsConstraint::Bounds(Eigen::Ref<Eigen::VectorXd> lo,
                                    Eigen::Ref<Eigen::VectorXd> hi) const {
  lo.setZero();
  hi.setZero();
}

void LipmDynamicsConstraint::Evaluate(const Eigen::VectorXd& x,
                                      Eigen::Ref<Eigen::VectorXd> g) const {
  const double w2 = m_->omega2();
  for (size_t p = 0; p < points_.size(); ++p) {
    const Point& pt = points_[p];
    Eigen::Vector2d pos, acc;
    m_->Com(x, pt.poly, pt.tau, &pos, nullptr, &acc);
    g.segment<2>(2 * p) = acc - w2 * (pos - CopAt(*m_, x, pt.node, pt.blend));
  }
}

void LipmDynamicsConstraint::Jacobian(const Eigen::VectorXd& x, JacobianWriter& jac) const {
  const double w2 = m_->omega2();
  for (size_t p = 0; p < points_.size(); ++p) {
    const Point& pt = points_[p];
    for (int d = 0; d < 2; ++d) {
      const int row = static_cast<int>(2 * p) + d;
      for (int i = 0; i <= 4; ++i) {
        jac.Add(row, m_->ComIndex(pt.poly, d, i),
                m_->ComBasis(i, 2, pt.tau) - w2 * m_->ComBasis(i, 0, pt.tau));
      }
      AddCopJacobian(*m_, x, pt.node, pt.blend, d, w2, row, jac);
    }
  }
}

// ---------------------------------------------------------------------------------------------
LipmFrictionConstraint::LipmFrictionConstraint(ZmpModelPtr model, double mu)
    : ConstraintSet("lipm_friction", 0), m_(std::move(model)), bound_(mu * m_->height()) {
  for (int i = 0; i < m_->n_nodes(); ++i) {
    const auto& n = m_->nodes()[i];
    for (int j = 0; j < 3; ++j) {
      Point p;
      const double t = n.t0 + 0.5 * j * (n.t1 - n.t0);
      p.t = t;
      p.node = i;
      p.poly = m_->PolyAt(t);
      p.tau = t - p.poly * m_->poly_duration();
      for (int f = 0; f < m_->n_feet(); ++f) p.blend.push_back(m_->Blend(f, t));
      points_.push_back(std::move(p));
    }
  }
  set_rows(2 * static_cast<int>(points_.size()));
}

void LipmFrictionConstraint::Bounds(Eigen::Ref<Eigen::VectorXd> lo,
                                    Eigen::Ref<Eigen::VectorXd> hi) const {
  lo.setConstant(-bound_);
  hi.setConstant(bound_);
}

void LipmFrictionConstraint::Evaluate(const Eigen::VectorXd& x,
                                      Eigen::Ref<Eigen::VectorXd> g) const {
  for (size_t p = 0; p < points_.size(); ++p) {
    const Point& pt = points_[p];
    Eigen::Vector2d pos;
    m_->Com(x, pt.poly, pt.tau, &pos, nullptr, nullptr);
    g.segment<2>(2 * p) = pos - CopAt(*m_, x, pt.node, pt.blend);
  }
}

void LipmFrictionConstraint::Jacobian(const Eigen::VectorXd& x, JacobianWriter& jac) const {
  for (size_t p = 0; p < points_.size(); ++p) {
    const Point& pt = points_[p];
    for (int d = 0; d < 2; ++d) {
      const int row = static_cast<int>(2 * p) + d;
      for (int i = 0; i <= 4; ++i)
        jac.Add(row, m_->ComIndex(pt.poly, d, i), m_->ComBasis(i, 0, pt.tau));
      AddCopJacobian(*m_, x, pt.node, pt.blend, d, -1.0, row, jac);
    }
  }
}

// ---------------------------------------------------------------------------------------------
ZmpRangeOfMotionConstraint::ZmpRangeOfMotionConstraint(ZmpModelPtr model, const RobotModel& robot,
                                                       double dt)
    : ConstraintSet("range_of_motion", 0), m_(std::move(model)) {
  std::vector<double> times;
  const int n = static_cast<int>(std::floor(m_->horizon() / dt + 1e-9));
  for (int k = 0; k <= n; ++k) times.push_back(k * dt);
  if (m_->horizon() - times.back() > 1e-9) times.push_back(m_->horizon());
  for (double t : times) {
    const int poly = m_->PolyAt(t);
    const double tau = t - poly * m_->poly_duration();
    for (int f = 0; f < m_->n_feet(); ++f) {
      const ZmpModel::FootBlend b = m_->Blend(f, t);
      for (int d = 0; d < 2; ++d) {
        const double nom = robot.feet[f].nominal_B[d];
        const double r = robot.feet[f].range_of_motion[d];
        rows_.push_back({f, d, poly, tau, b, nom - r, nom + r});
      }
    }
  }
  set_rows(static_cast<int>(rows_.size()));
}

void ZmpRangeOfMotionConstraint::Bounds(Eigen::Ref<Eigen::VectorXd> lo,
                                        Eigen::Ref<Eigen::VectorXd> hi) const {
  for (size_t r = 0; r < rows_.size(); ++r) {
    lo[r] = rows_[r].lo;
    hi[r] = rows_[r].hi;
  }
}

void ZmpRangeOfMotionConstraint::Evaluate(const Eigen::VectorXd& x,
                                          Eigen::Ref<Eigen::VectorXd> g) const {
  for (size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    Eigen::Vector2d com;
    m_->Com(x, row.poly, row.tau, &com, nullptr, nullptr);
    g[r] = m_->FootXY(x, row.foot, row.blend)[row.dim] - com[row.dim];
  }
}

void ZmpRangeOfMotionConstraint::Jacobian(const Eigen::VectorXd&, JacobianWriter& jac) const {
  for (size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    const int ri = static_cast<int>(r);
    for (int i = 0; i <= 4; ++i)
      jac.Add(ri, m_->ComIndex(row.poly, row.dim, i), -m_->ComBasis(i, 0, row.tau));
    const ZmpModel::FootBlend& b = row.blend;
    if (b.s_a == b.s_b) {
      jac.Add(ri, m_->FootIndex(row.foot, b.s_a, row.dim), 1.0);
    } else {
      jac.Add(ri, m_->FootIndex(row.foot, b.s_a, row.dim), 1 - b.b);
      jac.Add(ri, m_->FootIndex(row.foot, b.s_b, row.dim), b.b);
    }
  }
}

// ---------------------------------------------------------------------------------------------
LoadSumConstraint::LoadSumConstraint(ZmpModelPtr model)
    : ConstraintSet("load_sum", model->n_nodes()), m_(std::move(model)) {}

void LoadSumConstraint::Bounds(Eigen::Ref<Eigen::VectorXd> lo,
                               Eigen::Ref<Eigen::VectorXd> hi) const {
  lo.setOnes();
  hi.setOnes();
}

void LoadSumConstraint::Evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const {
  for (int i = 0; i < m_->n_nodes(); ++i) {
    double sum = 0;
    for (int f = 0; f < m_->n_feet(); ++f) sum += m_->FootLoad(x, i, f);
    g[i] = sum;
  }
}

void LoadSumConstraint::Jacobian(const Eigen::VectorXd&, JacobianWriter& jac) const {
  for (int i = 0; i < m_->n_nodes(); ++i)
    for (int f = 0; f < m_->n_feet(); ++f)
      for (int v = 0; v < m_->n_vertices(); ++v) jac.Add(i, m_->LambdaIndex(i, f, v), 1.0);
}

// ---------------------------------------------------------------------------------------------
RobustnessCost::RobustnessCost(ZmpModelPtr model, double weight)
    : CostTerm("robustness"), m_(std::move(model)), weight_(weight) {}

double RobustnessCost::Value(const Eigen::VectorXd& x) const {
  double j = 0;
  for (int i = 0; i < m_->n_nodes(); ++i)
    for (int f = 0; f < m_->n_feet(); ++f) {
      const double star = m_->LambdaStar(i, f);
      for (int v = 0; v < m_->n_vertices(); ++v) {
        const double e = x[m_->LambdaIndex(i, f, v)] - star;
        j += e * e;
      }
    }
  return weight_ * j;
}

void RobustnessCost::AddGradient(const Eigen::VectorXd& x,
                                 Eigen::Ref<Eigen::VectorXd> grad) const {
  for (int i = 0; i < m_->n_nodes(); ++i)
    for (int f = 0; f < m_->n_feet(); ++f) {
      const double star = m_->LambdaStar(i, f);
      for (int v = 0; v < m_->n_vertices(); ++v) {
        const int idx = m_->LambdaIndex(i, f, v);
        grad[idx] += 2 * weight_ * (x[idx] - star);
      }
    }
}

}  // namespace towr
