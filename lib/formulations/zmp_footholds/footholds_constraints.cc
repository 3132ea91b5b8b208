#include "formulations/zmp_footholds/footholds_constraints.h"

#include <cmath>
#include <limits>
#include <string>

namespace towr {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using Vec6 = Eigen::Matrix<double, 6, 1>;

/// Rows that are linear in x: g_r = sum coeff * x[col], lo_r <= g_r <= hi_r.
class LinearConstraint : public ConstraintSet {
 public:
  struct Row {
    std::vector<std::pair<int, double>> entries;  ///< (global column, coefficient)
    double lo = 0, hi = 0;
  };
  LinearConstraint(std::string name, std::vector<Row> rows)
      : ConstraintSet(std::move(name), static_cast<int>(rows.size())), rows_(std::move(rows)) {}

  void Bounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override {
    for (size_t r = 0; r < rows_.size(); ++r) {
      lo[r] = rows_[r].lo;
      hi[r] = rows_[r].hi;
    }
  }
  void Evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    for (size_t r = 0; r < rows_.size(); ++r) {
      double v = 0;
      for (const auto& [col, c] : rows_[r].entries) v += c * x[col];
      g[r] = v;
    }
  }
  void Jacobian(const Eigen::VectorXd&, JacobianWriter& jac) const override {
    for (size_t r = 0; r < rows_.size(); ++r) {
      for (const auto& [col, c] : rows_[r].entries) jac.Add(static_cast<int>(r), col, c);
    }
  }

 private:
  std::vector<Row> rows_;
};

/// Row "d^order r_axis of phase j at local time t" (+ `sign` times), appended to `row`.
void AddComTerm(const FootholdsModel& m, int phase, int axis, double t, int order, double sign,
                LinearConstraint::Row* row) {
  const Vec6 b = m.Basis(phase, t, order);
  for (int k = 0; k < 6; ++k) {
    if (b[k] != 0.0) row->entries.emplace_back(m.ComCol(phase, axis, k), sign * b[k]);
  }
}

class ZmpSupportConstraint : public ConstraintSet {
 public:
  struct Row {
    int phase, foot_a, foot_b;
    double t;
  };
  ZmpSupportConstraint(const FootholdsModel& m, std::vector<Row> rows)
      : ConstraintSet("zmp_support", static_cast<int>(rows.size())), m_(m), rows_(std::move(rows)) {
    for (const Row& r : rows_) {
      zmp_basis_.push_back(m.Basis(r.phase, r.t, 0) -
                           m.height / m.gravity * m.Basis(r.phase, r.t, 2));
    }
  }

  void Bounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override {
    lo.setConstant(m_.margin);
    hi.setConstant(kInf);
  }
  void Evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    for (size_t r = 0; r < rows_.size(); ++r) {
      Eigen::Vector2d a, b, q;
      Points(x, r, &a, &b, &q);
      const Eigen::Vector2d e = b - a;
      g[r] = (e.x() * (q.y() - a.y()) - e.y() * (q.x() - a.x())) / e.norm();
    }
  }
  void Jacobian(const Eigen::VectorXd& x, JacobianWriter& jac) const override {
    for (size_t r = 0; r < rows_.size(); ++r) {
      const Row& row = rows_[r];
      Eigen::Vector2d a, b, q;
      Points(x, r, &a, &b, &q);
      const Eigen::Vector2d e = b - a;
      const Eigen::Vector2d w = q - a;
      const double d = e.norm();
      const double n = e.x() * w.y() - e.y() * w.x();
      const Eigen::Vector2d ds_dq(-e.y() / d, e.x() / d);
      const Eigen::Vector2d ds_db = Eigen::Vector2d(w.y(), -w.x()) / d - n / (d * d * d) * e;
      const Eigen::Vector2d ds_da = -ds_db - ds_dq;
      const int ri = static_cast<int>(r);
      for (int axis = 0; axis < 2; ++axis) {
        for (int k = 0; k < 6; ++k) {
          jac.Add(ri, m_.ComCol(row.phase, axis, k), ds_dq[axis] * zmp_basis_[r][k]);
        }
      }
      for (const auto& [foot, grad] : {std::make_pair(row.foot_a, ds_da),
                                       std::make_pair(row.foot_b, ds_db)}) {
        const int col = m_.FootholdCol(m_.foothold_of[row.phase][foot]);
        if (col < 0) continue;
        jac.Add(ri, col, grad.x());
        jac.Add(ri, col + 1, grad.y());
      }
    }
  }

 private:
  void Points(const Eigen::VectorXd& x, size_t r, Eigen::Vector2d* a, Eigen::Vector2d* b,
              Eigen::Vector2d* q) const {
    const Row& row = rows_[r];
    *a = m_.Foothold(x, m_.foothold_of[row.phase][row.foot_a], row.foot_a);
    *b = m_.Foothold(x, m_.foothold_of[row.phase][row.foot_b], row.foot_b);
    const Vec6& c = zmp_basis_[r];
    *q = Eigen::Vector2d(c.dot(x.segment<6>(m_.ComCol(row.phase, 0, 0))),
                         c.dot(x.segment<6>(m_.ComCol(row.phase, 1, 0))));
  }

  const FootholdsModel& m_;
  std::vector<Row> rows_;
  std::vector<Vec6> zmp_basis_;  ///< B0(t) - h/g B2(t) per row
};

class ReachabilityConstraint : public ConstraintSet {
 public:
  struct Row {
    int phase, foot, step;  ///< step: foothold variable (-1: initial foothold)
    double t;
  };
  ReachabilityConstraint(const FootholdsModel& m, std::vector<Row> rows)
      : ConstraintSet("reachability", static_cast<int>(rows.size())),
        m_(m),
        rows_(std::move(rows)) {}

  void Bounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override {
    lo.setConstant(-kInf);
    hi.setConstant(m_.reach_radius * m_.reach_radius);
  }
  void Evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    for (size_t r = 0; r < rows_.size(); ++r) g[r] = Deviation(x, rows_[r]).squaredNorm();
  }
  void Jacobian(const Eigen::VectorXd& x, JacobianWriter& jac) const override {
    for (size_t r = 0; r < rows_.size(); ++r) {
      const Row& row = rows_[r];
      const Eigen::Vector2d v = Deviation(x, row);
      const Vec6 b = m_.Basis(row.phase, row.t, 0);
      const int ri = static_cast<int>(r);
      for (int axis = 0; axis < 2; ++axis) {
        for (int k = 0; k < 6; ++k) jac.Add(ri, m_.ComCol(row.phase, axis, k), -2 * v[axis] * b[k]);
      }
      const int col = m_.FootholdCol(row.step);
      if (col >= 0) {
        jac.Add(ri, col, 2 * v.x());
        jac.Add(ri, col + 1, 2 * v.y());
      }
    }
  }

 private:
  Eigen::Vector2d Deviation(const Eigen::VectorXd& x, const Row& row) const {
    return m_.Foothold(x, row.step, row.foot) - m_.Com(x, row.phase, row.t, 0) -
           m_.nominal[row.foot];
  }

  const FootholdsModel& m_;
  std::vector<Row> rows_;
};

class AccelerationCost : public CostTerm {
 public:
  explicit AccelerationCost(const FootholdsModel& m) : CostTerm("com_acceleration"), m_(m) {
    // Q_j = int_0^T_j b(t) b(t)^T dt with b = Basis(j, t, 2), by 4-point Gauss-Legendre
    // (exact: the integrand has degree 6). With the model's basis Q_j = diag(0, 0, 1, 1, 1, 1).
    static const double kNodes[4] = {-0.8611363115940526, -0.3399810435848563,
                                     0.3399810435848563, 0.8611363115940526};
    static const double kWeights[4] = {0.3478548451374538, 0.6521451548625461,
                                       0.6521451548625461, 0.3478548451374538};
    for (int j = 0; j < m.n_phases(); ++j) {
      const double duration = m.plan.phases[j].duration;
      Eigen::Matrix<double, 6, 6> q = Eigen::Matrix<double, 6, 6>::Zero();
      for (int g = 0; g < 4; ++g) {
        const Vec6 acc = m.Basis(j, 0.5 * duration * (kNodes[g] + 1), 2);
        q += 0.5 * duration * kWeights[g] * acc * acc.transpose();
      }
      q_.push_back(q);
    }
  }
  double Value(const Eigen::VectorXd& x) const override {
    double j = 0;
    for (int p = 0; p < m_.n_phases(); ++p)
      for (int axis = 0; axis < 2; ++axis) {
        const auto a = x.segment<6>(m_.ComCol(p, axis, 0));
        j += a.dot(q_[p] * a);
      }
    return j;
  }
  void AddGradient(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> grad) const override {
    for (int p = 0; p < m_.n_phases(); ++p)
      for (int axis = 0; axis < 2; ++axis) {
        const int c = m_.ComCol(p, axis, 0);
        grad.segment<6>(c) += 2.0 * q_[p] * x.segment<6>(c);
      }
  }

 private:
  const FootholdsModel& m_;
  std::vector<Eigen::Matrix<double, 6, 6>> q_;
};

}  // namespace

std::unique_ptr<ConstraintSet> MakeComInitialConstraint(const FootholdsModel& m,
                                                        const Eigen::Vector2d& pos,
                                                        const Eigen::Vector2d& vel) {
  std::vector<LinearConstraint::Row> rows;
  for (int order = 0; order < 2; ++order)
    for (int axis = 0; axis < 2; ++axis) {
      LinearConstraint::Row row;
      AddComTerm(m, 0, axis, 0.0, order, 1.0, &row);
      row.lo = row.hi = order == 0 ? pos[axis] : vel[axis];
      rows.push_back(row);
    }
  return std::make_unique<LinearConstraint>("com_initial", rows);
}

std::unique_ptr<ConstraintSet> MakeComContinuityConstraint(const FootholdsModel& m) {
  std::vector<LinearConstraint::Row> rows;
  for (int j = 0; j + 1 < m.n_phases(); ++j)
    for (int order = 0; order < 2; ++order)
      for (int axis = 0; axis < 2; ++axis) {
        LinearConstraint::Row row;
        AddComTerm(m, j, axis, m.plan.phases[j].duration, order, 1.0, &row);
        AddComTerm(m, j + 1, axis, 0.0, order, -1.0, &row);
        rows.push_back(row);
      }
  return std::make_unique<LinearConstraint>("com_continuity", rows);
}

std::unique_ptr<ConstraintSet> MakeComFinalConstraint(const FootholdsModel& m,
                                                      const Eigen::Vector2d& pos,
                                                      const Eigen::Vector2d& vel, bool x_free,
                                                      bool y_free) {
  const int last = m.n_phases() - 1;
  const double t = m.plan.phases[last].duration;
  std::vector<LinearConstraint::Row> rows;
  for (int order = 0; order < 2; ++order)
    for (int axis = 0; axis < 2; ++axis) {
      if (order == 0 && (axis == 0 ? x_free : y_free)) continue;
      LinearConstraint::Row row;
      AddComTerm(m, last, axis, t, order, 1.0, &row);
      row.lo = row.hi = order == 0 ? pos[axis] : vel[axis];
      rows.push_back(row);
    }
  return std::make_unique<LinearConstraint>("com_final", rows);
}

std::unique_ptr<ConstraintSet> MakeZmpSupportConstraint(const FootholdsModel& m, double dt) {
  std::vector<ZmpSupportConstraint::Row> rows;
  for (const Instant& in : PhaseInstants(m.plan, dt, true)) {
    const std::vector<int>& order = m.support_order[in.phase];
    for (size_t e = 0; e < order.size(); ++e) {
      rows.push_back({in.phase, order[e], order[(e + 1) % order.size()], in.t});
    }
  }
  return std::make_unique<ZmpSupportConstraint>(m, rows);
}

std::unique_ptr<ConstraintSet> MakeReachabilityConstraint(const FootholdsModel& m, double dt) {
  std::vector<ReachabilityConstraint::Row> rows;
  for (const Instant& in : PhaseInstants(m.plan, dt, false)) {
    for (int i = 0; i < m.n_feet; ++i) {
      if (i == m.plan.phases[in.phase].swing_foot) continue;
      rows.push_back({in.phase, i, m.foothold_of[in.phase][i], in.t});
    }
    // The foot that lifts off at the end of this phase, at its lift-off (the other feet are
    // checked at the start of the next phase, with the same CoM by continuity).
    const int next = in.phase + 1;
    const double duration = m.plan.phases[in.phase].duration;
    const bool last_instant = in.t + duration / std::ceil(duration / dt - 1e-9) > duration - 1e-9;
    if (last_instant && next < m.n_phases()) {
      const int lifting = m.plan.phases[next].swing_foot;
      rows.push_back({in.phase, lifting, m.foothold_of[in.phase][lifting], duration});
    }
  }
  const int last = m.n_phases() - 1;
  for (int i = 0; i < m.n_feet; ++i) {
    rows.push_back({last, i, m.foothold_final[i], m.plan.phases[last].duration});
  }
  return std::make_unique<ReachabilityConstraint>(m, rows);
}

std::unique_ptr<CostTerm> MakeAccelerationCost(const FootholdsModel& m) {
  return std::make_unique<AccelerationCost>(m);
}

}  // namespace towr
