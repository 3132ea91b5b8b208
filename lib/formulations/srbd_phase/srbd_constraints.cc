#include "formulations/srbd_phase/srbd_constraints.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "math/euler_zyx.h"
#include "splines/hermite.h"

namespace towr {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr const char* kAxis[3] = {"x", "y", "z"};

/// "t = 0.925 s" (times of the initial schedule: with optimized timing they may have moved).
std::string TimeLabel(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "t = %.3f s", t);
  return buf;
}
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// ---------------------------------------------------------------------------------------
class DynamicsConstraint : public ConstraintSet {
 public:
  /// |residual| <= band per row (0: equality).
  DynamicsConstraint(const SrbdModel& m, std::vector<double> times,
                     Eigen::Matrix<double, 6, 1> band = Eigen::Matrix<double, 6, 1>::Zero(),
                     std::string name = "dynamics")
      : ConstraintSet(std::move(name), 6 * static_cast<int>(times.size())),
        m_(m), times_(times), band_(band) {
    for (double t : times_) {
      pat_lin_.push_back(m_.base_lin.PossibleNodes(t));
      pat_ang_.push_back(m_.base_ang.PossibleNodes(t));
      std::vector<std::vector<int>> pm, pf;
      for (int i = 0; i < m_.num_feet(); ++i) {
        pm.push_back(m_.motion[i].PossibleNodes(t));
        pf.push_back(m_.force[i].PossibleNodes(t));
      }
      pat_motion_.push_back(pm);
      pat_force_.push_back(pf);
    }
  }

  void Bounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override {
    for (size_t k = 0; k < times_.size(); ++k) {
      lo.segment<6>(6 * k) = -band_;
      hi.segment<6>(6 * k) = band_;
    }
  }

  std::string RowLabel(int row) const override {
    const int d = row % 6;
    return TimeLabel(times_[row / 6]) + (d < 3 ? ", linear " : ", angular ") + kAxis[d % 3] +
           (d < 3 ? " [m/s^2]" : " [N m]");
  }

  void Evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    Data d = MakeData();
    for (size_t k = 0; k < times_.size(); ++k) {
      Compute(x, times_[k], d, false);
      g.segment<3>(6 * k) = d.g_lin;
      g.segment<3>(6 * k + 3) = d.g_ang;
    }
  }

  void Jacobian(const Eigen::VectorXd& x, JacobianWriter& jac) const override {
    Data d = MakeData();
    const int nf = m_.num_feet();
    const double inv_m = 1.0 / m_.robot.mass;
    for (size_t k = 0; k < times_.size(); ++k) {
      Compute(x, times_[k], d, true);
      for (int r = 0; r < 3; ++r) {
        const int row = 6 * k + r;
        const Vec3 unit = Vec3::Unit(r);
        const Vec3 wf = -inv_m * unit;
        const unsigned only_r = 1u << r;
        m_.base_lin.EmitRow(jac, row, d.lin, pat_lin_[k], nullptr, nullptr, &unit, only_r);
        for (int i = 0; i < nf; ++i)
          m_.force[i].EmitRow(jac, row, d.frc[i], pat_force_[k][i], &wf, nullptr, nullptr,
                              only_r);
      }
      for (int r = 0; r < 3; ++r) {
        const int row = 6 * k + 3 + r;
        const Vec3 w_r = d.J_r.row(r).transpose();
        const Vec3 w_e = d.J_e.row(r).transpose();
        const Vec3 w_de = d.J_de.row(r).transpose();
        const Vec3 w_dde = d.J_dde.row(r).transpose();
        m_.base_lin.EmitRow(jac, row, d.lin, pat_lin_[k], &w_r, nullptr, nullptr);
        m_.base_ang.EmitRow(jac, row, d.ang, pat_ang_[k], &w_e, &w_de, &w_dde);
        for (int i = 0; i < nf; ++i) {
          const Vec3 w_p = d.J_p[i].row(r).transpose();
          const Vec3 w_f = d.J_f[i].row(r).transpose();
          // Rows of skew matrices are zero on the diagonal.
          const unsigned not_r = 7u & ~(1u << r);
          m_.motion[i].EmitRow(jac, row, d.mot[i], pat_motion_[k][i], &w_p, nullptr, nullptr,
                               not_r);
          m_.force[i].EmitRow(jac, row, d.frc[i], pat_force_[k][i], &w_f, nullptr, nullptr,
                              not_r);
        }
      }
    }
  }

 private:
  struct Data {
    PhaseSpline::Eval lin, ang;
    std::vector<PhaseSpline::Eval> mot, frc;
    Vec3 g_lin, g_ang;
    Mat3 J_r, J_e, J_de, J_dde;
    std::vector<Mat3> J_p, J_f;
  };

  Data MakeData() const {
    Data d;
    d.lin = m_.base_lin.MakeEval();
    d.ang = m_.base_ang.MakeEval();
    for (int i = 0; i < m_.num_feet(); ++i) {
      d.mot.push_back(m_.motion[i].MakeEval());
      d.frc.push_back(m_.force[i].MakeEval());
    }
    d.J_p.resize(m_.num_feet());
    d.J_f.resize(m_.num_feet());
    return d;
  }

  void Compute(const Eigen::VectorXd& x, double t, Data& d, bool with_jac) const {
    m_.base_lin.Evaluate(x, t, d.lin);
    m_.base_ang.Evaluate(x, t, d.ang);
    const Vec3& r = d.lin.value[0];
    const Vec3& e = d.ang.value[0];
    const Vec3& de = d.ang.value[1];
    const Vec3& dde = d.ang.value[2];
    Vec3 f_sum = Vec3::Zero(), tau = Vec3::Zero();
    for (int i = 0; i < m_.num_feet(); ++i) {
      m_.motion[i].Evaluate(x, t, d.mot[i]);
      m_.force[i].Evaluate(x, t, d.frc[i]);
      const Vec3& p = d.mot[i].value[0];
      const Vec3& f = d.frc[i].value[0];
      f_sum += f;
      tau += (p - r).cross(f);
    }
    const double mass = m_.robot.mass;
    d.g_lin = d.lin.value[2] + Vec3(0, 0, kGravity) - f_sum / mass;

    const EulerZyx eu(e);
    const Mat3& I_B = m_.robot.inertia_B;
    const Mat3 I_W = eu.R * I_B * eu.R.transpose();
    const Vec3 w = eu.Omega(de);
    const Vec3 dw = eu.OmegaDot(de, dde);
    const Vec3 L = I_W * w;
    d.g_ang = I_W * dw + w.cross(L) - tau;
    if (!with_jac) return;

    d.J_r.setZero();
    for (int i = 0; i < m_.num_feet(); ++i) {
      const Vec3& p = d.mot[i].value[0];
      const Vec3& f = d.frc[i].value[0];
      d.J_r -= Skew(f);
      d.J_p[i] = Skew(f);
      d.J_f[i] = -Skew(p - r);
    }
    const Mat3 dw_de = eu.DOmegaDe(de);
    const Mat3 ddw_de = eu.DOmegaDotDe(de, dde);
    for (int k = 0; k < 3; ++k) {
      const Mat3 dI = eu.dR[k] * I_B * eu.R.transpose() + eu.R * I_B * eu.dR[k].transpose();
      const Vec3 dwk = dw_de.col(k);
      d.J_e.col(k) = dI * dw + I_W * ddw_de.col(k) + dwk.cross(L) + w.cross(dI * w + I_W * dwk);
    }
    const Mat3 cross_w = Skew(w) * I_W - Skew(L);
    d.J_de = I_W * eu.DOmegaDotDde(de) + cross_w * eu.M;
    d.J_dde = I_W * eu.M;
  }

  const SrbdModel& m_;
  std::vector<double> times_;
  Eigen::Matrix<double, 6, 1> band_;
  std::vector<std::vector<int>> pat_lin_, pat_ang_;
  std::vector<std::vector<std::vector<int>>> pat_motion_, pat_force_;
};

// ---------------------------------------------------------------------------------------
class BaseAccelerationContinuity : public ConstraintSet {
 public:
  explicit BaseAccelerationContinuity(const SrbdModel& m)
      : ConstraintSet("base_acceleration_continuity",
                      6 * (static_cast<int>(m.base_lin.segments().size()) - 1)),
        m_(m) {
    // All base pieces share one fixed duration: the junction weights are constants.
    const auto& seg = m.base_lin.segments().front();
    const double T = m.base_lin.phases().front().duration / seg.count;
    const HermiteWeights hl = ComputeHermiteWeights(T, T);
    const HermiteWeights hr = ComputeHermiteWeights(0, T);
    for (int q = 0; q < 4; ++q) {
      wl_[q] = hl.w[2][q];
      wr_[q] = hr.w[2][q];
    }
  }

  void Bounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override {
    lo.setZero();
    hi.setZero();
  }

  void Evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    const int n = static_cast<int>(m_.base_lin.segments().size()) - 1;
    const PhaseSpline* sp[2] = {&m_.base_lin, &m_.base_ang};
    const double* wl = wl_;
    const double* wr = wr_;
    for (int j = 0; j < n; ++j) {
      for (int b = 0; b < 2; ++b) {
        const Vec3 a_left = wl[0] * sp[b]->NodePos(x, j) + wl[1] * sp[b]->NodeVel(x, j) +
                            wl[2] * sp[b]->NodePos(x, j + 1) + wl[3] * sp[b]->NodeVel(x, j + 1);
        const Vec3 a_right = wr[0] * sp[b]->NodePos(x, j + 1) + wr[1] * sp[b]->NodeVel(x, j + 1) +
                             wr[2] * sp[b]->NodePos(x, j + 2) + wr[3] * sp[b]->NodeVel(x, j + 2);
        g.segment<3>(6 * j + 3 * b) = a_left - a_right;
      }
    }
  }

  void Jacobian(const Eigen::VectorXd&, JacobianWriter& jac) const override {
    const int n = static_cast<int>(m_.base_lin.segments().size()) - 1;
    const PhaseSpline* sp[2] = {&m_.base_lin, &m_.base_ang};
    // Coefficients for nodes j, j+1, j+2 (pos, vel).
    const double cp[3] = {wl_[0], wl_[2] - wr_[0], -wr_[2]};
    const double cv[3] = {wl_[1], wl_[3] - wr_[1], -wr_[3]};
    for (int j = 0; j < n; ++j) {
      for (int b = 0; b < 2; ++b) {
        for (int d = 0; d < 3; ++d) {
          const int row = 6 * j + 3 * b + d;
          for (int q = 0; q < 3; ++q) {
            const auto& node = sp[b]->nodes()[j + q];
            jac.Add(row, node.pos_var + d, cp[q]);
            jac.Add(row, node.vel_var + d, cv[q]);
          }
        }
      }
    }
  }

 private:
  double wl_[4], wr_[4];  ///< acceleration weights at the end / start of a piece
  const SrbdModel& m_;
};

// ---------------------------------------------------------------------------------------
/// Range of motion (5.1) of one foot at one time per instant: 3 rows.
struct RomInstant {
  double t;
  int foot;
};

class RangeOfMotionConstraint : public ConstraintSet {
 public:
  RangeOfMotionConstraint(const SrbdModel& m, std::string name, std::vector<RomInstant> instants)
      : ConstraintSet(std::move(name), 3 * static_cast<int>(instants.size())),
        m_(m), instants_(std::move(instants)) {
    for (const RomInstant& in : instants_) {
      pat_lin_.push_back(m_.base_lin.PossibleNodes(in.t));
      pat_ang_.push_back(m_.base_ang.PossibleNodes(in.t));
      pat_motion_.push_back(m_.motion[in.foot].PossibleNodes(in.t));
    }
  }

  void Bounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override {
    for (size_t k = 0; k < instants_.size(); ++k) {
      const FootModel& foot = m_.robot.feet[instants_[k].foot];
      lo.segment<3>(3 * k) = -foot.range_of_motion;
      hi.segment<3>(3 * k) = foot.range_of_motion;
    }
  }

  std::string RowLabel(int row) const override {
    const RomInstant& in = instants_[row / 3];
    return TimeLabel(in.t) + ", foot " + m_.robot.feet[in.foot].name + ", " + kAxis[row % 3] +
           " in the base frame [m]";
  }

  void Evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    auto lin = m_.base_lin.MakeEval(), ang = m_.base_ang.MakeEval();
    std::vector<PhaseSpline::Eval> mot;
    for (int i = 0; i < m_.num_feet(); ++i) mot.push_back(m_.motion[i].MakeEval());
    double t_base = std::numeric_limits<double>::quiet_NaN();
    EulerZyx eu(Vec3::Zero());
    for (size_t k = 0; k < instants_.size(); ++k) {
      const RomInstant& in = instants_[k];
      if (in.t != t_base) EvaluateBase(x, in.t, lin, ang, eu, t_base);
      m_.motion[in.foot].Evaluate(x, in.t, mot[in.foot]);
      g.segment<3>(3 * k) = eu.R.transpose() * (mot[in.foot].value[0] - lin.value[0]) -
                            m_.robot.feet[in.foot].nominal_B;
    }
  }

  void Jacobian(const Eigen::VectorXd& x, JacobianWriter& jac) const override {
    auto lin = m_.base_lin.MakeEval(), ang = m_.base_ang.MakeEval();
    std::vector<PhaseSpline::Eval> mot;
    for (int i = 0; i < m_.num_feet(); ++i) mot.push_back(m_.motion[i].MakeEval());
    double t_base = std::numeric_limits<double>::quiet_NaN();
    EulerZyx eu(Vec3::Zero());
    for (size_t k = 0; k < instants_.size(); ++k) {
      const RomInstant& in = instants_[k];
      if (in.t != t_base) EvaluateBase(x, in.t, lin, ang, eu, t_base);
      PhaseSpline::Eval& foot = mot[in.foot];
      m_.motion[in.foot].Evaluate(x, in.t, foot);
      const Vec3 rel = foot.value[0] - lin.value[0];
      Mat3 J_e;
      for (int c = 0; c < 3; ++c) J_e.col(c) = eu.dR[c].transpose() * rel;
      for (int d = 0; d < 3; ++d) {
        const int row = 3 * static_cast<int>(k) + d;
        const Vec3 w_p = eu.R.col(d);
        const Vec3 w_r = -w_p;
        const Vec3 w_e = J_e.row(d).transpose();
        m_.base_lin.EmitRow(jac, row, lin, pat_lin_[k], &w_r, nullptr, nullptr);
        m_.base_ang.EmitRow(jac, row, ang, pat_ang_[k], &w_e, nullptr, nullptr);
        m_.motion[in.foot].EmitRow(jac, row, foot, pat_motion_[k], &w_p, nullptr, nullptr);
      }
    }
  }

 private:
  /// The base at time t (instants of one time are consecutive: evaluated once per time).
  void EvaluateBase(const Eigen::VectorXd& x, double t, PhaseSpline::Eval& lin,
                    PhaseSpline::Eval& ang, EulerZyx& eu, double& t_base) const {
    m_.base_lin.Evaluate(x, t, lin);
    m_.base_ang.Evaluate(x, t, ang);
    eu = EulerZyx(ang.value[0]);
    t_base = t;
  }

  const SrbdModel& m_;
  std::vector<RomInstant> instants_;
  std::vector<std::vector<int>> pat_lin_, pat_ang_, pat_motion_;
};

// ---------------------------------------------------------------------------------------
/// Rows on single motion nodes: stance nodes on the terrain, swing nodes above it.
class TerrainConstraint : public ConstraintSet {
 public:
  explicit TerrainConstraint(const SrbdModel& m) : ConstraintSet("terrain", 0), m_(m) {
    for (int i = 0; i < m.num_feet(); ++i)
      for (int n = 0; n < m.motion[i].num_nodes(); ++n)
        rows_.push_back({i, n, m.motion[i].NodeIsConstant(n),
                         n > 0 && n + 1 < m.motion[i].num_nodes()});
    set_rows(static_cast<int>(rows_.size()));
  }

  void Bounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override {
    for (size_t r = 0; r < rows_.size(); ++r) {
      lo[r] = 0;
      hi[r] = rows_[r].stance ? 0 : kInf;
    }
  }

  std::string RowLabel(int row) const override {
    const Row& r = rows_[row];
    return "foot " + m_.robot.feet[r.foot].name + ", " + (r.stance ? "stance" : "swing") +
           " node " + std::to_string(r.node) + " [m]";
  }

  void Evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    for (size_t r = 0; r < rows_.size(); ++r) {
      const Vec3 p = m_.motion[rows_[r].foot].NodePos(x, rows_[r].node);
      g[r] = p.z() - Ground(r).Height(p.x(), p.y());
    }
  }

  void Jacobian(const Eigen::VectorXd& x, JacobianWriter& jac) const override {
    for (size_t r = 0; r < rows_.size(); ++r) {
      const auto& spline = m_.motion[rows_[r].foot];
      const Vec3 p = spline.NodePos(x, rows_[r].node);
      const Eigen::Vector2d grad = Ground(r).Gradient(p.x(), p.y());
      const int v = spline.nodes()[rows_[r].node].pos_var;
      jac.Add(r, v, -grad.x());
      jac.Add(r, v + 1, -grad.y());
      jac.Add(r, v + 2, 1.0);
    }
  }

 private:
  struct Row {
    int foot, node;
    bool stance;
    bool inner;  ///< not the first or last node (those may be fixed by the task)
  };
  /// Stance feet stand on the terrain; inner swing nodes stay above the swing envelope.
  const Terrain& Ground(size_t r) const {
    return rows_[r].stance || !rows_[r].inner ? m_.terrain : m_.SwingTerrain();
  }
  const SrbdModel& m_;
  std::vector<Row> rows_;
};

// ---------------------------------------------------------------------------------------
class SwingClearanceConstraint : public ConstraintSet {
 public:
  SwingClearanceConstraint(const SrbdModel& m, int samples, double clearance,
                           const std::vector<PiecePoint>& extra)
      : ConstraintSet("swing_clearance", 0), m_(m), clearance_(clearance) {
    for (int i = 0; i < m.num_feet(); ++i) {
      const auto& segs = m.motion[i].segments();
      for (int s = 0; s < static_cast<int>(segs.size()); ++s) {
        if (segs[s].constant) continue;
        for (int j = 1; j <= samples; ++j)
          rows_.push_back({i, s, static_cast<double>(j) / (samples + 1)});
      }
    }
    for (const PiecePoint& q : extra) {
      if (q.foot < 0 || q.foot >= m.num_feet() || q.segment < 0 ||
          q.segment >= static_cast<int>(m.motion[q.foot].segments().size()) ||
          m.motion[q.foot].segments()[q.segment].constant)
        throw std::invalid_argument("swing_clearance: extra point not on a swing piece");
      rows_.push_back({q.foot, q.segment, std::clamp(q.fraction, 0.0, 1.0)});
    }
    set_rows(static_cast<int>(rows_.size()));
  }

  void Bounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override {
    lo.setConstant(clearance_);
    hi.setConstant(kInf);
  }

  std::string RowLabel(int row) const override {
    const Row& r = rows_[row];
    char buf[96];
    std::snprintf(buf, sizeof buf, "foot %s, swing piece %d at %.2f of it [m]",
                  m_.robot.feet[r.foot].name.c_str(), r.segment, r.fraction);
    return buf;
  }

  void Evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    PhaseSpline::PieceEval e;
    for (size_t r = 0; r < rows_.size(); ++r) {
      m_.motion[rows_[r].foot].EvaluatePiece(x, rows_[r].segment, rows_[r].fraction, e);
      const Vec3& p = e.value[0];
      g[r] = p.z() - m_.SwingTerrain().Height(p.x(), p.y());
    }
  }

  void Jacobian(const Eigen::VectorXd& x, JacobianWriter& jac) const override {
    PhaseSpline::PieceEval e;
    for (size_t r = 0; r < rows_.size(); ++r) {
      const Row& row = rows_[r];
      const auto& spline = m_.motion[row.foot];
      spline.EvaluatePiece(x, row.segment, row.fraction, e);
      const Eigen::Vector2d grad = m_.SwingTerrain().Gradient(e.value[0].x(), e.value[0].y());
      spline.EmitPieceRow(jac, r, row.segment, e, 0, Vec3(-grad.x(), -grad.y(), 1.0));
    }
  }

 private:
  struct Row {
    int foot, segment;
    double fraction;
  };

  const SrbdModel& m_;
  double clearance_;
  std::vector<Row> rows_;
};

// ---------------------------------------------------------------------------------------
/// A Bezier control point b_i (i = 0..3) of one piece of a phase spline at x: its value, its
/// derivative w.r.t. the piece's duration T, its weights over the piece's (x0, v0, x1, v1),
/// and dT / d(timing variable m). Rows on control points (forces, swing clearance) keep the
/// whole cubic piece inside a convex set.
struct BezierPoint {
  Vec3 value, d_value_dT;
  double c[4];
  std::vector<double> d_T;
};

/// Evaluates control points of one spline after another at one x (the phase durations are
/// computed once per spline; callers group their points by spline).
class BezierPoints {
 public:
  void Evaluate(const PhaseSpline& spline, const Eigen::VectorXd& x, int segment, int bezier,
                BezierPoint& pt) {
    if (spline_ != &spline) {
      spline.Durations(x, dur_);
      spline_ = &spline;
    }
    const auto& seg = spline.segments()[segment];
    pt.d_T.resize(spline.num_timing_vars());
    d_t0_.resize(spline.num_timing_vars());
    double t0, T;
    spline.SegmentTiming(dur_, segment, t0, T, d_t0_.data(), pt.d_T.data());
    const BezierWeights bw = ComputeBezierWeights(T);
    const Vec3 q[4] = {spline.NodePos(x, seg.node0), spline.NodeVel(x, seg.node0),
                       spline.NodePos(x, seg.node1), spline.NodeVel(x, seg.node1)};
    pt.value.setZero();
    pt.d_value_dT.setZero();
    for (int j = 0; j < 4; ++j) {
      pt.c[j] = bw.c[bezier][j];
      pt.value += bw.c[bezier][j] * q[j];
      pt.d_value_dT += bw.dT[bezier][j] * q[j];
    }
  }

 private:
  const PhaseSpline* spline_ = nullptr;
  std::vector<double> dur_, d_t0_;
};

/// Jacobian entries of a . b for control point pt of `segment` (a fixed direction): the
/// piece's node positions and velocities (EmitBezierNodes), then the spline's timing
/// variables (EmitBezierTiming); a row may write its own entries between the two.
void EmitBezierNodes(JacobianWriter& jac, int row, const PhaseSpline& spline, int segment,
                     const BezierPoint& pt, const Vec3& a) {
  const auto& seg = spline.segments()[segment];
  const int nodes[2] = {seg.node0, seg.node1};
  for (int q = 0; q < 2; ++q) {
    const auto& node = spline.nodes()[nodes[q]];
    if (node.pos_var >= 0)
      for (int d = 0; d < 3; ++d) jac.Add(row, node.pos_var + d, a[d] * pt.c[2 * q]);
    if (node.vel_var >= 0)
      for (int d = 0; d < 3; ++d) jac.Add(row, node.vel_var + d, a[d] * pt.c[2 * q + 1]);
  }
}

void EmitBezierTiming(JacobianWriter& jac, int row, const PhaseSpline& spline,
                      const BezierPoint& pt, const Vec3& a) {
  for (int m = 0; m < spline.num_timing_vars(); ++m)
    jac.Add(row, spline.timing_vars()[m], a.dot(pt.d_value_dT) * pt.d_T[m]);
}

// ---------------------------------------------------------------------------------------
class SwingHullConstraint : public ConstraintSet {
 public:
  explicit SwingHullConstraint(const SrbdModel& m) : ConstraintSet("swing_clearance_hull", 0), m_(m) {
    for (int i = 0; i < m.num_feet(); ++i) {
      const auto& spline = m.motion[i];
      const auto& segs = spline.segments();
      for (int s = 0; s < static_cast<int>(segs.size()); ++s) {
        if (segs[s].constant) continue;
        // b1 and b2 belong to the piece's end nodes; at a stance node (lift-off, touch-down)
        // the velocity is zero and the control point is the foothold itself, which stands on
        // the terrain by its own row.
        if (!spline.NodeIsConstant(segs[s].node0)) points_.push_back({i, s, 1});
        if (!spline.NodeIsConstant(segs[s].node1)) points_.push_back({i, s, 2});
      }
    }
    set_rows(static_cast<int>(points_.size()));
  }

  void Bounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override {
    lo.setZero();
    hi.setConstant(kInf);
  }

  std::string RowLabel(int row) const override {
    const PointRef& pt = points_[row];
    return "foot " + m_.robot.feet[pt.foot].name + ", swing piece " + std::to_string(pt.segment) +
           " Bezier point " + std::to_string(pt.bezier) + " [m]";
  }

  void Evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    BezierPoints eval;
    BezierPoint pt;
    for (size_t r = 0; r < points_.size(); ++r) {
      const PointRef& ref = points_[r];
      eval.Evaluate(m_.motion[ref.foot], x, ref.segment, ref.bezier, pt);
      g[r] = pt.value.z() - m_.SwingTerrain().Height(pt.value.x(), pt.value.y());
    }
  }

  void Jacobian(const Eigen::VectorXd& x, JacobianWriter& jac) const override {
    BezierPoints eval;
    BezierPoint pt;
    for (size_t r = 0; r < points_.size(); ++r) {
      const PointRef& ref = points_[r];
      eval.Evaluate(m_.motion[ref.foot], x, ref.segment, ref.bezier, pt);
      const Eigen::Vector2d grad = m_.SwingTerrain().Gradient(pt.value.x(), pt.value.y());
      const Vec3 a(-grad.x(), -grad.y(), 1.0);  // d g / d b
      EmitBezierNodes(jac, static_cast<int>(r), m_.motion[ref.foot], ref.segment, pt, a);
      EmitBezierTiming(jac, static_cast<int>(r), m_.motion[ref.foot], pt, a);
    }
  }

 private:
  struct PointRef {
    int foot, segment, bezier;
  };

  const SrbdModel& m_;
  std::vector<PointRef> points_;
};

// ---------------------------------------------------------------------------------------
class SwingEndsConstraint : public ConstraintSet {
 public:
  explicit SwingEndsConstraint(const SrbdModel& m) : ConstraintSet("swing_ends", 0), m_(m) {
    for (int i = 0; i < m.num_feet(); ++i) {
      const auto& spline = m.motion[i];
      const auto& segs = spline.segments();
      for (int s = 0; s < static_cast<int>(segs.size()); ++s) {
        if (segs[s].constant) continue;
        // First piece of a swing after a stance: lift-off; last piece before one: touch-down.
        if (segs[s].index == 0 && spline.NodeIsConstant(segs[s].node0))
          rows_.push_back({i, s, segs[s].node0, false});
        if (segs[s].index == segs[s].count - 1 && spline.NodeIsConstant(segs[s].node1))
          rows_.push_back({i, s, segs[s].node1, true});
      }
    }
    set_rows(static_cast<int>(rows_.size()));
  }

  void Bounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override {
    lo.setZero();
    hi.setConstant(kInf);
  }

  void Evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    PhaseSpline::PieceEval e;
    for (size_t r = 0; r < rows_.size(); ++r) {
      const Row& row = rows_[r];
      const auto& spline = m_.motion[row.foot];
      spline.EvaluatePiece(x, row.segment, row.touchdown ? 1.0 : 0.0, e);
      const Vec3 p = spline.NodePos(x, row.stance_node);
      g[r] = m_.terrain.Normal(p.x(), p.y()).dot(e.value[2]);
    }
  }

  void Jacobian(const Eigen::VectorXd& x, JacobianWriter& jac) const override {
    PhaseSpline::PieceEval e;
    for (size_t r = 0; r < rows_.size(); ++r) {
      const Row& row = rows_[r];
      const auto& spline = m_.motion[row.foot];
      spline.EvaluatePiece(x, row.segment, row.touchdown ? 1.0 : 0.0, e);
      const Vec3 p = spline.NodePos(x, row.stance_node);
      // The normal moves with the stance foot (x, y).
      const Eigen::Vector2d dn = m_.terrain.NormalJacobian(p.x(), p.y()).transpose() * e.value[2];
      spline.EmitPieceRow(jac, r, row.segment, e, 2, m_.terrain.Normal(p.x(), p.y()),
                          row.stance_node, Vec3(dn.x(), dn.y(), 0.0));
    }
  }

 private:
  struct Row {
    int foot, segment, stance_node;
    bool touchdown;
  };

  const SrbdModel& m_;
  std::vector<Row> rows_;
};

// ---------------------------------------------------------------------------------------
class ForceConstraint : public ConstraintSet {
 public:
  explicit ForceConstraint(const SrbdModel& m) : ConstraintSet("force", 0), m_(m) {
    for (int i = 0; i < m.num_feet(); ++i) {
      const auto& spline = m.force[i];
      const auto& segs = spline.segments();
      for (int s = 0; s < static_cast<int>(segs.size()); ++s) {
        if (segs[s].constant) continue;
        const int stance_node = m.StanceNode(i, segs[s].phase);
        const bool last = segs[s].index == segs[s].count - 1;
        for (int b = 0; b < 4; ++b) {
          if (b == 0 && spline.nodes()[segs[s].node0].pos_var < 0) continue;
          if (b == 3 && (!last || spline.nodes()[segs[s].node1].pos_var < 0)) continue;
          points_.push_back({i, s, b, stance_node});
        }
      }
    }
    set_rows(5 * static_cast<int>(points_.size()));
  }

  std::string RowLabel(int row) const override {
    static const char* kRow[5] = {"normal force", "+t1 friction", "-t1 friction", "+t2 friction",
                                  "-t2 friction"};
    const PointRef& pt = points_[row / 5];
    const auto& seg = m_.force[pt.foot].segments()[pt.segment];
    return "foot " + m_.robot.feet[pt.foot].name + ", stance phase " + std::to_string(seg.phase) +
           ", force piece " + std::to_string(seg.index) + " Bezier point " +
           std::to_string(pt.bezier) + ", " + kRow[row % 5] + " [N]";
  }

  void Bounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override {
    for (size_t k = 0; k < points_.size(); ++k) {
      lo[5 * k] = 0;
      hi[5 * k] = m_.robot.max_normal_force;
      for (int j = 1; j < 5; ++j) {
        lo[5 * k + j] = -kInf;
        hi[5 * k + j] = 0;
      }
    }
  }

  void Evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    BezierPoints eval;
    Point pt;
    for (size_t k = 0; k < points_.size(); ++k) {
      Compute(x, points_[k], eval, pt);
      const Vec3& f = pt.b.value;
      const double mu = m_.terrain.friction();
      const double fn = f.dot(pt.n);
      g[5 * k] = fn;
      g[5 * k + 1] = f.dot(pt.t1) - mu * fn;
      g[5 * k + 2] = -f.dot(pt.t1) - mu * fn;
      g[5 * k + 3] = f.dot(pt.t2) - mu * fn;
      g[5 * k + 4] = -f.dot(pt.t2) - mu * fn;
    }
  }

  void Jacobian(const Eigen::VectorXd& x, JacobianWriter& jac) const override {
    const double mu = m_.terrain.friction();
    BezierPoints eval;
    Point pt;
    for (size_t k = 0; k < points_.size(); ++k) {
      const PointRef& ref = points_[k];
      Compute(x, ref, eval, pt);
      const auto& spline = m_.force[ref.foot];
      const Vec3 p = m_.motion[ref.foot].NodePos(x, ref.stance_node);
      const auto Jn = m_.terrain.NormalJacobian(p.x(), p.y());
      const auto Jt1 = m_.terrain.TangentXJacobian(p.x(), p.y());
      const auto Jt2 = m_.terrain.TangentYJacobian(p.x(), p.y());
      // Row directions a_r (g_r = a_r . f) and their derivatives w.r.t. foot x, y.
      Vec3 a[5] = {pt.n, pt.t1 - mu * pt.n, -pt.t1 - mu * pt.n, pt.t2 - mu * pt.n,
                   -pt.t2 - mu * pt.n};
      Eigen::Matrix<double, 3, 2> da[5] = {Jn, Jt1 - mu * Jn, -Jt1 - mu * Jn, Jt2 - mu * Jn,
                                          -Jt2 - mu * Jn};
      const int foot_var = m_.motion[ref.foot].nodes()[ref.stance_node].pos_var;
      for (int r = 0; r < 5; ++r) {
        const int row = 5 * k + r;
        EmitBezierNodes(jac, row, spline, ref.segment, pt.b, a[r]);
        const Eigen::Vector2d dxy = da[r].transpose() * pt.b.value;
        jac.Add(row, foot_var, dxy.x());
        jac.Add(row, foot_var + 1, dxy.y());
        EmitBezierTiming(jac, row, spline, pt.b, a[r]);
      }
    }
  }

 private:
  struct PointRef {
    int foot, segment, bezier, stance_node;
  };
  struct Point {
    BezierPoint b;  ///< the force control point
    Vec3 n, t1, t2;  ///< the terrain's frame under the stance foot
  };

  void Compute(const Eigen::VectorXd& x, const PointRef& ref, BezierPoints& eval,
               Point& pt) const {
    eval.Evaluate(m_.force[ref.foot], x, ref.segment, ref.bezier, pt.b);
    const Vec3 p = m_.motion[ref.foot].NodePos(x, ref.stance_node);
    pt.n = m_.terrain.Normal(p.x(), p.y());
    pt.t1 = m_.terrain.TangentX(p.x(), p.y());
    pt.t2 = m_.terrain.TangentY(p.x(), p.y());
  }

  const SrbdModel& m_;
  std::vector<PointRef> points_;
};

// ---------------------------------------------------------------------------------------
class SwingConstraint : public ConstraintSet {
 public:
  explicit SwingConstraint(const SrbdModel& m) : ConstraintSet("swing", 0), m_(m) {
    for (int i = 0; i < m.num_feet(); ++i) {
      const auto& spline = m.motion[i];
      for (int k = 0; k < spline.num_phases(); ++k) {
        if (spline.phases()[k].constant) continue;
        const int s0 = spline.PhaseFirstSegment(k);
        const int n = spline.phases()[k].polys;
        const int a = spline.segments()[s0].node0, b = spline.segments()[s0 + n - 1].node1;
        if (!spline.NodeIsConstant(a) || !spline.NodeIsConstant(b)) continue;
        for (int j = 1; j < n; ++j) rows_.push_back({i, k, a, b, a + j, double(j) / n});
      }
    }
    set_rows(4 * static_cast<int>(rows_.size()));
  }

  void Bounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override {
    lo.setZero();
    hi.setZero();
  }

  void Evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    std::vector<double> dur;
    for (size_t r = 0; r < rows_.size(); ++r) {
      const Row& row = rows_[r];
      const auto& spline = m_.motion[row.foot];
      spline.Durations(x, dur);
      const double d = std::max(dur[row.phase], 1e-3);
      const Vec3 A = spline.NodePos(x, row.a), B = spline.NodePos(x, row.b);
      const Vec3 P = spline.NodePos(x, row.mid), V = spline.NodeVel(x, row.mid);
      const Vec3 gp = P - (A + row.frac * (B - A));
      const Vec3 gv = V - (B - A) / d;
      g.segment<2>(4 * r) = gp.head<2>();
      g.segment<2>(4 * r + 2) = gv.head<2>();
    }
  }

  void Jacobian(const Eigen::VectorXd& x, JacobianWriter& jac) const override {
    std::vector<double> dur;
    for (size_t r = 0; r < rows_.size(); ++r) {
      const Row& row = rows_[r];
      const auto& spline = m_.motion[row.foot];
      spline.Durations(x, dur);
      const double d = std::max(dur[row.phase], 1e-3);
      const Vec3 A = spline.NodePos(x, row.a), B = spline.NodePos(x, row.b);
      const int va = spline.nodes()[row.a].pos_var, vb = spline.nodes()[row.b].pos_var;
      const int vp = spline.nodes()[row.mid].pos_var, vv = spline.nodes()[row.mid].vel_var;
      for (int c = 0; c < 2; ++c) {
        const int rp = 4 * r + c, rv = 4 * r + 2 + c;
        jac.Add(rp, vp + c, 1.0);
        jac.Add(rp, va + c, -(1 - row.frac));
        jac.Add(rp, vb + c, -row.frac);
        jac.Add(rv, vv + c, 1.0);
        jac.Add(rv, va + c, 1.0 / d);
        jac.Add(rv, vb + c, -1.0 / d);
        for (int m = 0; m < spline.num_timing_vars(); ++m)
          jac.Add(rv, spline.timing_vars()[m],
                  (B[c] - A[c]) / (d * d) * spline.DurationDerivative(row.phase, m));
      }
    }
  }

 private:
  struct Row {
    int foot, phase, a, b, mid;
    double frac;
  };
  const SrbdModel& m_;
  std::vector<Row> rows_;
};

// ---------------------------------------------------------------------------------------
/// Duration bounds of every phase of every foot with optimized timing: lo <= t_{k+1} - t_k
/// <= hi (t_0 = 0, t_K = T), one row per phase.
class PhaseDurationConstraint : public ConstraintSet {
 public:
  explicit PhaseDurationConstraint(const SrbdModel& m) : ConstraintSet("phase_durations", 0), m_(m) {
    int rows = 0;
    for (int i = 0; i < m.num_feet(); ++i) {
      const int nv = m.motion[i].num_timing_vars();
      if (nv > 0) rows += nv + 1;
    }
    set_rows(rows);
  }

  void Bounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override {
    const auto& b = m_.problem.gait.phase_duration_bounds;
    int row = 0;
    for (int i = 0; i < m_.num_feet(); ++i) {
      const int nv = m_.motion[i].num_timing_vars();
      if (nv == 0) continue;
      for (int k = 0; k <= nv; ++k, ++row) {
        // g = t_{k+1} - t_k without the constants: t_0 = 0 (k = 0), t_K = T (k = nv).
        const double shift = (k == nv) ? m_.horizon : 0.0;
        lo[row] = b[0] - shift;
        hi[row] = b[1] - shift;
      }
    }
  }

  void Evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    int row = 0;
    for (int i = 0; i < m_.num_feet(); ++i) {
      const auto& v = m_.motion[i].timing_vars();
      const int nv = static_cast<int>(v.size());
      if (nv == 0) continue;
      for (int k = 0; k <= nv; ++k, ++row)
        g[row] = (k < nv ? x[v[k]] : 0.0) - (k > 0 ? x[v[k - 1]] : 0.0);
    }
  }

  void Jacobian(const Eigen::VectorXd&, JacobianWriter& jac) const override {
    int row = 0;
    for (int i = 0; i < m_.num_feet(); ++i) {
      const auto& v = m_.motion[i].timing_vars();
      const int nv = static_cast<int>(v.size());
      if (nv == 0) continue;
      for (int k = 0; k <= nv; ++k, ++row) {
        if (k < nv) jac.Add(row, v[k], 1.0);
        if (k > 0) jac.Add(row, v[k - 1], -1.0);
      }
    }
  }

 private:
  const SrbdModel& m_;
};

/// A run of consecutive values above a tolerance: its first, largest and last index.
struct Run {
  int first, best, last;
};

/// The runs of `v` whose values exceed `tol`.
std::vector<Run> RunsAbove(const std::vector<double>& v, double tol) {
  std::vector<Run> runs;
  for (int k = 0; k < static_cast<int>(v.size()); ++k) {
    if (v[k] <= tol) continue;
    const bool extends = !runs.empty() && runs.back().last == k - 1;
    if (!extends) {
      runs.push_back({k, k, k});
      continue;
    }
    Run& r = runs.back();
    r.last = k;
    if (v[k] > v[r.best]) r.best = k;
  }
  return runs;
}

}  // namespace

std::unique_ptr<ConstraintSet> MakeDynamicsConstraint(const SrbdModel& m,
                                                      const std::vector<double>& times) {
  return std::make_unique<DynamicsConstraint>(m, times);
}
std::unique_ptr<ConstraintSet> MakeDynamicsBandConstraint(const SrbdModel& m,
                                                          const std::vector<double>& times,
                                                          double lin_band, double ang_band) {
  Eigen::Matrix<double, 6, 1> band;
  band.head<3>().setConstant(lin_band);
  band.tail<3>() = ang_band * m.robot.inertia_B.diagonal();
  return std::make_unique<DynamicsConstraint>(m, times, band, "dynamics_between");
}
std::unique_ptr<ConstraintSet> MakeBaseAccelerationContinuity(const SrbdModel& m) {
  return std::make_unique<BaseAccelerationContinuity>(m);
}
std::unique_ptr<ConstraintSet> MakeRangeOfMotionConstraint(const SrbdModel& m,
                                                           const std::vector<double>& times) {
  std::vector<RomInstant> instants;
  for (double t : times)
    for (int i = 0; i < m.num_feet(); ++i) instants.push_back({t, i});
  return std::make_unique<RangeOfMotionConstraint>(m, "range_of_motion", std::move(instants));
}

std::unique_ptr<ConstraintSet> MakeSwingRangeOfMotionConstraint(
    const SrbdModel& m, int samples, const std::vector<std::pair<double, int>>& extra) {
  std::vector<RomInstant> instants;
  for (const auto& [t, foot] : extra) instants.push_back({t, foot});
  for (int i = 0; i < m.num_feet(); ++i) {
    const PhaseSpline& spline = m.motion[i];
    const auto& durations = m.schedule[i].durations;
    double start = 0;
    for (int k = 0; k < spline.num_phases(); ++k) {
      const double d = durations[k];
      if (!spline.phases()[k].constant) {
        // Every piece at 1/(samples+1) .. samples/(samples+1), and the inner nodes.
        const int n = spline.phases()[k].polys * (samples + 1);
        for (int j = 1; j < n; ++j) instants.push_back({start + d * j / n, i});
      }
      start += d;
    }
  }
  return std::make_unique<RangeOfMotionConstraint>(m, "swing_range_of_motion",
                                                   std::move(instants));
}
std::vector<double> TimeGrid(double horizon, double dt) {
  std::vector<double> t;
  const int n = static_cast<int>(std::floor(horizon / dt + 1e-9));
  for (int k = 0; k <= n; ++k) t.push_back(k * dt);
  if (horizon - t.back() > 1e-9) t.push_back(horizon);
  return t;
}

std::vector<std::pair<double, int>> RangeOfMotionExcess(const SrbdModel& m,
                                                        const Eigen::VectorXd& x, double dt,
                                                        double tol, double* max_excess) {
  const std::vector<double> grid = TimeGrid(m.horizon, dt);
  const int n = static_cast<int>(grid.size());
  std::vector<RomInstant> instants;
  for (int i = 0; i < m.num_feet(); ++i)
    for (double t : grid) instants.push_back({t, i});
  const RangeOfMotionConstraint rom(m, "range_of_motion", instants);
  Eigen::VectorXd g(rom.rows()), lo(rom.rows()), hi(rom.rows());
  rom.Evaluate(x, g);
  rom.Bounds(lo, hi);
  const Eigen::VectorXd row_excess = (lo - g).cwiseMax(g - hi);
  std::vector<std::pair<double, int>> cuts;
  double largest = 0;
  std::vector<double> excess(n);
  for (int i = 0; i < m.num_feet(); ++i) {
    for (int k = 0; k < n; ++k) excess[k] = row_excess.segment<3>(3 * (i * n + k)).maxCoeff();
    largest = std::max(largest, *std::max_element(excess.begin(), excess.end()));
    for (const Run& run : RunsAbove(excess, tol)) cuts.emplace_back(grid[run.best], i);
  }
  if (max_excess) *max_excess = largest;
  return cuts;
}

std::vector<PiecePoint> ClearanceExcess(const SrbdModel& m, const Eigen::VectorXd& x, double tol,
                                        int per_piece, double* deepest) {
  std::vector<PiecePoint> cuts;
  double worst = 0;
  PhaseSpline::PieceEval e;
  std::vector<double> depth(per_piece + 1);
  // Rows at the first and last point of a run too: a row at the deepest point alone lets
  // the swing cut into the terrain right next to it in the next solve. The piece's end
  // nodes have terrain rows already, so no row goes closer to them than one scan step.
  const double inner = 1.0 / per_piece;
  for (int i = 0; i < m.num_feet(); ++i) {
    const auto& segs = m.motion[i].segments();
    for (int s = 0; s < static_cast<int>(segs.size()); ++s) {
      if (segs[s].constant) continue;
      for (int j = 0; j <= per_piece; ++j) {
        m.motion[i].EvaluatePiece(x, s, static_cast<double>(j) / per_piece, e);
        const Vec3& p = e.value[0];
        depth[j] = m.terrain.Height(p.x(), p.y()) - p.z();
        worst = std::max(worst, depth[j]);
      }
      for (const Run& run : RunsAbove(depth, tol))
        for (int j : {run.first, run.best, run.last}) {
          const double f = std::clamp(static_cast<double>(j) / per_piece, inner, 1.0 - inner);
          if (std::find(cuts.begin(), cuts.end(), PiecePoint{i, s, f}) == cuts.end())
            cuts.push_back({i, s, f});
        }
    }
  }
  if (deepest) *deepest = worst;
  return cuts;
}

std::vector<double> DynamicsExcess(const SrbdModel& m, const Eigen::VectorXd& x,
                                   const std::vector<double>& times, double lin_limit,
                                   double ang_limit, const std::vector<double>& taken) {
  constexpr int kInner = 5;
  std::vector<double> probe;
  for (size_t k = 0; k + 1 < times.size(); ++k)
    for (int j = 1; j <= kInner; ++j)
      probe.push_back(times[k] + (times[k + 1] - times[k]) * j / (kInner + 1));
  const DynamicsConstraint dyn(m, probe);
  Eigen::VectorXd g(dyn.rows());
  dyn.Evaluate(x, g);
  // Angular residual as an acceleration, as the check measures it: I_W^-1 g_ang with
  // I_W^-1 = R I_B^-1 R^T, i.e. |I_B^-1 R^T g_ang|.
  const Mat3 inv_inertia = m.robot.inertia_B.inverse();
  PhaseSpline::Eval ang_eval = m.base_ang.MakeEval();
  auto is_taken = [&](double t) {
    for (double u : taken)
      if (std::abs(u - t) <= 1e-9) return true;
    return false;
  };
  std::vector<double> cuts;
  for (size_t k = 0; k + 1 < times.size(); ++k) {
    double lin = 0, ang = 0;
    double worst = -1;  // largest residual relative to the limits of an inner point not taken
    int worst_j = -1;
    for (int j = 0; j < kInner; ++j) {
      const int r = 6 * static_cast<int>(k * kInner + j);
      m.base_ang.Evaluate(x, probe[k * kInner + j], ang_eval);
      const Mat3 R = EulerZyx(ang_eval.value[0]).R;
      const double lin_j = g.segment<3>(r).squaredNorm();
      const double ang_j = (inv_inertia * (R.transpose() * g.segment<3>(r + 3))).squaredNorm();
      lin += lin_j / kInner;
      ang += ang_j / kInner;
      const double rel = std::max(std::sqrt(lin_j) / lin_limit, std::sqrt(ang_j) / ang_limit);
      if (rel > worst && !is_taken(probe[k * kInner + j])) {
        worst = rel;
        worst_j = j;
      }
    }
    if (std::sqrt(lin) <= lin_limit && std::sqrt(ang) <= ang_limit) continue;
    const double mid = 0.5 * (times[k] + times[k + 1]);
    if (!is_taken(mid))
      cuts.push_back(mid);
    else if (worst_j >= 0)
      cuts.push_back(probe[k * kInner + worst_j]);
  }
  return cuts;
}

std::unique_ptr<ConstraintSet> MakeTerrainConstraint(const SrbdModel& m) {
  return std::make_unique<TerrainConstraint>(m);
}
std::unique_ptr<ConstraintSet> MakeSwingHullConstraint(const SrbdModel& m) {
  return std::make_unique<SwingHullConstraint>(m);
}

std::unique_ptr<ConstraintSet> MakeSwingClearanceConstraint(
    const SrbdModel& m, int samples, double clearance, const std::vector<PiecePoint>& extra) {
  return std::make_unique<SwingClearanceConstraint>(m, samples, clearance, extra);
}
std::unique_ptr<ConstraintSet> MakeSwingEndsConstraint(const SrbdModel& m) {
  return std::make_unique<SwingEndsConstraint>(m);
}
std::unique_ptr<ConstraintSet> MakeForceConstraint(const SrbdModel& m) {
  return std::make_unique<ForceConstraint>(m);
}
std::unique_ptr<ConstraintSet> MakeSwingConstraint(const SrbdModel& m) {
  return std::make_unique<SwingConstraint>(m);
}
std::unique_ptr<ConstraintSet> MakePhaseDurationConstraint(const SrbdModel& m) {
  return std::make_unique<PhaseDurationConstraint>(m);
}

}  // namespace towr
