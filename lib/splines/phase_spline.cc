#include "splines/phase_spline.h"

#include <algorithm>
#include <stdexcept>

#include "splines/hermite.h"

namespace towr {

namespace {
constexpr double kMinSegmentDuration = 1e-4;  // [s] guards divisions in infeasible iterates
}

PhaseSpline::PhaseSpline(std::vector<Phase> phases, double horizon)
    : phases_(std::move(phases)), horizon_(horizon) {
  if (phases_.empty()) throw std::logic_error("PhaseSpline without phases");
  int node = 0;
  node_constant_.push_back(false);
  for (int k = 0; k < num_phases(); ++k) {
    const Phase& p = phases_[k];
    phase_first_segment_.push_back(static_cast<int>(segments_.size()));
    if (p.constant) {
      segments_.push_back({k, 0, 1, node, node, true});
      node_constant_[node] = true;
    } else {
      if (p.polys < 1) throw std::logic_error("PhaseSpline phase with < 1 polynomial");
      for (int j = 0; j < p.polys; ++j) {
        segments_.push_back({k, j, p.polys, node, node + 1, false});
        ++node;
        node_constant_.push_back(false);
      }
    }
  }
  nodes_.resize(node + 1);
}

void PhaseSpline::SetTimingVariables(std::vector<int> vars, std::vector<double> lower,
                                     std::vector<double> upper) {
  const size_t n = static_cast<size_t>(num_phases() - 1);
  if (vars.size() != n || lower.size() != n || upper.size() != n)
    throw std::logic_error("SetTimingVariables: need one switch time per phase but the last");
  dur_vars_ = std::move(vars);
  t_lo_ = std::move(lower);
  t_hi_ = std::move(upper);
}

void PhaseSpline::Durations(const Eigen::VectorXd& x, std::vector<double>& d) const {
  const int K = num_phases();
  d.resize(K);
  if (dur_vars_.empty()) {
    for (int k = 0; k < K; ++k) d[k] = phases_[k].duration;
    return;
  }
  double prev = 0;
  for (int k = 0; k < K - 1; ++k) {
    d[k] = x[dur_vars_[k]] - prev;
    prev = x[dur_vars_[k]];
  }
  d[K - 1] = horizon_ - prev;
}

double PhaseSpline::DurationDerivative(int k, int m) const {
  if (dur_vars_.empty()) return 0;
  return (m == k ? 1.0 : 0.0) - (m == k - 1 ? 1.0 : 0.0);
}

void PhaseSpline::SegmentTiming(const std::vector<double>& d, int s, double& t0, double& T,
                                double* d_t0, double* d_T) const {
  const Segment& seg = segments_[s];
  double start = 0;
  for (int k = 0; k < seg.phase; ++k) start += d[k];
  const double frac = static_cast<double>(seg.index) / seg.count;
  t0 = start + frac * d[seg.phase];
  T = std::max(d[seg.phase] / seg.count, kMinSegmentDuration);
  const int nd = num_timing_vars();
  for (int m = 0; m < nd; ++m) {
    double dt0 = 0;
    for (int k = 0; k < seg.phase; ++k) dt0 += DurationDerivative(k, m);
    const double dk = DurationDerivative(seg.phase, m);
    d_t0[m] = dt0 + frac * dk;
    d_T[m] = dk / seg.count;
  }
}

PhaseSpline::Eval PhaseSpline::MakeEval() const {
  Eval e;
  for (auto& m : e.d_dur) m.setZero(3, num_timing_vars());
  return e;
}

Eigen::Vector3d PhaseSpline::NodePos(const Eigen::VectorXd& x, int n) const {
  const int v = nodes_[n].pos_var;
  return v < 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(x.segment<3>(v));
}

Eigen::Vector3d PhaseSpline::NodeVel(const Eigen::VectorXd& x, int n) const {
  const int v = nodes_[n].vel_var;
  return v < 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(x.segment<3>(v));
}

void PhaseSpline::Evaluate(const Eigen::VectorXd& x, double t, Eval& e) const {
  thread_local std::vector<double> d;
  Durations(x, d);
  const int nd = num_timing_vars();
  // Find the segment containing t (phases first, then the piece inside).
  t = std::clamp(t, 0.0, horizon_);
  int k = 0;
  double start = 0;
  while (k < num_phases() - 1 && t >= start + d[k]) {
    start += d[k];
    ++k;
  }
  const Phase& ph = phases_[k];
  int s = phase_first_segment_[k];
  if (!ph.constant) {
    const double Tp = d[k] / ph.polys;
    int j = Tp > 0 ? static_cast<int>((t - start) / Tp) : 0;
    j = std::clamp(j, 0, ph.polys - 1);
    s += j;
  }
  e.segment = s;
  const Segment& seg = segments_[s];
  for (auto& m : e.d_dur) m.setZero();
  if (seg.constant) {
    const Eigen::Vector3d p = NodePos(x, seg.node0);
    e.value[0] = p;
    e.value[1].setZero();
    e.value[2].setZero();
    for (auto& row : e.w) std::fill(std::begin(row), std::end(row), 0.0);
    e.w[0][0] = 1;
    return;
  }
  double t0, T;
  thread_local std::vector<double> d_t0, d_T;
  d_t0.resize(nd);
  d_T.resize(nd);
  SegmentTiming(d, s, t0, T, d_t0.data(), d_T.data());
  const double tau = std::clamp(t - t0, 0.0, T);
  const HermiteWeights h = ComputeHermiteWeights(tau, T);
  const Eigen::Vector3d q[4] = {NodePos(x, seg.node0), NodeVel(x, seg.node0),
                                NodePos(x, seg.node1), NodeVel(x, seg.node1)};
  Eigen::Vector3d val[4], dval_dT[3];
  for (int o = 0; o < 4; ++o) {
    val[o] = h.w[o][0] * q[0] + h.w[o][1] * q[1] + h.w[o][2] * q[2] + h.w[o][3] * q[3];
    if (o < 3)
      dval_dT[o] = h.dT[o][0] * q[0] + h.dT[o][1] * q[1] + h.dT[o][2] * q[2] + h.dT[o][3] * q[3];
  }
  for (int o = 0; o < 3; ++o) {
    e.value[o] = val[o];
    for (int j = 0; j < 4; ++j) e.w[o][j] = h.w[o][j];
    for (int m = 0; m < nd; ++m)
      e.d_dur[o].col(m) = -val[o + 1] * d_t0[m] + dval_dT[o] * d_T[m];
  }
}

void PhaseSpline::EvaluatePiece(const Eigen::VectorXd& x, int s, double fraction,
                                PieceEval& e) const {
  const Segment& seg = segments_[s];
  thread_local std::vector<double> d, d_t0;
  Durations(x, d);
  const int nd = num_timing_vars();
  d_t0.resize(nd);
  e.T_dur.resize(nd);
  double t0, T;
  SegmentTiming(d, s, t0, T, d_t0.data(), e.T_dur.data());
  const HermiteWeights h = ComputeHermiteWeights(fraction * T, T);
  const Eigen::Vector3d q[4] = {NodePos(x, seg.node0), NodeVel(x, seg.node0),
                                NodePos(x, seg.node1), NodeVel(x, seg.node1)};
  for (int o = 0; o < 3; ++o) {
    e.value[o].setZero();
    e.d_T[o].setZero();
    for (int j = 0; j < 4; ++j) {
      e.w[o][j] = h.w[o][j];
      e.value[o] += h.w[o][j] * q[j];
      e.d_T[o] += (h.dT[o][j] + fraction * h.w[o + 1][j]) * q[j];
    }
  }
}

void PhaseSpline::EmitPieceRow(JacobianWriter& jac, int row, int s, const PieceEval& e,
                               int order, const Eigen::Vector3d& dir, int extra_node,
                               const Eigen::Vector3d& extra_pos) const {
  const Segment& seg = segments_[s];
  const int nodes[2] = {seg.node0, seg.node1};
  for (int q = 0; q < 2; ++q) {
    const Node& node = nodes_[nodes[q]];
    Eigen::Vector3d w_pos = e.w[order][2 * q] * dir;
    if (nodes[q] == extra_node) w_pos += extra_pos;
    if (node.pos_var >= 0)
      for (int d = 0; d < 3; ++d) jac.Add(row, node.pos_var + d, w_pos[d]);
    if (node.vel_var >= 0)
      for (int d = 0; d < 3; ++d) jac.Add(row, node.vel_var + d, e.w[order][2 * q + 1] * dir[d]);
  }
  const double along = dir.dot(e.d_T[order]);
  for (int m = 0; m < num_timing_vars(); ++m) jac.Add(row, dur_vars_[m], along * e.T_dur[m]);
}

std::vector<int> PhaseSpline::PossibleNodes(double t) const {
  t = std::clamp(t, 0.0, horizon_);
  const int K = num_phases();
  std::vector<int> phases_possible;
  if (dur_vars_.empty()) {
    // Fixed timing: exactly the nodes of the segment Evaluate() will use.
    double start = 0;
    int k = 0;
    while (k < K - 1 && t >= start + phases_[k].duration) {
      start += phases_[k].duration;
      ++k;
    }
    int s = phase_first_segment_[k];
    if (!phases_[k].constant) {
      const double Tp = phases_[k].duration / phases_[k].polys;
      s += std::clamp(Tp > 0 ? static_cast<int>((t - start) / Tp) : 0, 0, phases_[k].polys - 1);
    }
    return segments_[s].node0 == segments_[s].node1
               ? std::vector<int>{segments_[s].node0}
               : std::vector<int>{segments_[s].node0, segments_[s].node1};
  } else {
    // Phase k covers [t_k, t_{k+1}) and the solver keeps the switch times inside their
    // bounds, so t can only fall in phase k if lower(t_k) <= t <= upper(t_{k+1}). (Evaluate
    // finds the first k with t < t_{k+1}, having passed t >= t_k: this holds even for an
    // iterate in which switch times cross.) The slack covers Ipopt's bound relaxation.
    const double slack = 1e-6 * horizon_ + 1e-9;
    for (int k = 0; k < K; ++k) {
      const double s_min = (k == 0 ? 0.0 : t_lo_[k - 1]) - slack;
      const double e_max = (k == K - 1 ? horizon_ : t_hi_[k]) + slack;
      if (s_min <= t && t <= e_max) phases_possible.push_back(k);
    }
  }
  std::vector<int> nodes;
  for (int k : phases_possible) {
    const int s0 = phase_first_segment_[k];
    const int count = phases_[k].constant ? 1 : phases_[k].polys;
    for (int s = s0; s < s0 + count; ++s) {
      nodes.push_back(segments_[s].node0);
      nodes.push_back(segments_[s].node1);
    }
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  return nodes;
}

void PhaseSpline::EmitRow(JacobianWriter& jac, int row, const Eval& e,
                          const std::vector<int>& pattern, const Eigen::Vector3d* w0,
                          const Eigen::Vector3d* w1, const Eigen::Vector3d* w2,
                          unsigned dims) const {
  const Segment& seg = segments_[e.segment];
  const Eigen::Vector3d* w[3] = {w0, w1, w2};
  for (int n : pattern) {
    Eigen::Vector3d cp = Eigen::Vector3d::Zero(), cv = Eigen::Vector3d::Zero();
    for (int o = 0; o < 3; ++o) {
      if (!w[o]) continue;
      double sp = 0, sv = 0;
      if (n == seg.node0) {
        sp += e.w[o][0];
        sv += e.w[o][1];
      }
      if (n == seg.node1 && !seg.constant) {
        sp += e.w[o][2];
        sv += e.w[o][3];
      }
      cp += sp * *w[o];
      cv += sv * *w[o];
    }
    const Node& node = nodes_[n];
    if (node.pos_var >= 0)
      for (int d = 0; d < 3; ++d)
        if (dims & (1u << d)) jac.Add(row, node.pos_var + d, cp[d]);
    if (node.vel_var >= 0)
      for (int d = 0; d < 3; ++d)
        if (dims & (1u << d)) jac.Add(row, node.vel_var + d, cv[d]);
  }
  for (int m = 0; m < num_timing_vars(); ++m) {
    double v = 0;
    for (int o = 0; o < 3; ++o)
      if (w[o]) v += w[o]->dot(e.d_dur[o].col(m));
    jac.Add(row, dur_vars_[m], v);
  }
}

}  // namespace towr
