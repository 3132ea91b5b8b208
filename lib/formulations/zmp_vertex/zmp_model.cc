#include "formulations/zmp_vertex/zmp_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace towr {
namespace {
constexpr double kTimeEps = 1e-9;  // [s] two instants closer than this are the same
}

ZmpModel::ZmpModel(const Problem& p, const ContactSchedule& schedule) {
  n_feet_ = p.robot.NumFeet();
  horizon_ = p.duration;
  mass_ = p.robot.mass;
  vertices_ = p.robot.foot_vertices;
  if (vertices_.empty()) vertices_.push_back(Eigen::Vector2d::Zero());
  for (const auto& v : vertices_) has_yaw_ = has_yaw_ || v.norm() > 0;
  ground_z_ = 0;
  for (const auto& f : p.initial.feet) ground_z_ += f.z() / n_feet_;
  height_ = p.initial.base.pos.z() - ground_z_;
  if (!(height_ > 0)) throw std::logic_error("zmp_vertex: CoM height must be > 0");
  if (static_cast<int>(schedule.size()) != n_feet_)
    throw std::logic_error("zmp_vertex: schedule does not match the feet");

  n_polys_ = std::max(1, static_cast<int>(std::lround(horizon_ / p.zmp_vertex.poly_duration)));
  poly_T_ = horizon_ / n_polys_;

  // Stances per foot; every foot starts and ends in contact (CheckZmpVertex).
  std::vector<double> switches = {0.0, horizon_};
  stances_.resize(n_feet_);
  for (int f = 0; f < n_feet_; ++f) {
    const FootPhases& ph = schedule[f];
    if (!ph.contact_at_start || ph.durations.size() % 2 == 0)
      throw std::logic_error("zmp_vertex: every foot must start and end in contact");
    double t = 0;
    for (size_t k = 0; k < ph.durations.size(); ++k) {
      const double t1 = (k + 1 == ph.durations.size()) ? horizon_ : t + ph.durations[k];
      if (k % 2 == 0) stances_[f].push_back({t, t1});
      if (k + 1 < ph.durations.size()) switches.push_back(t1);
      t = t1;
    }
  }
  std::sort(switches.begin(), switches.end());
  std::vector<double> breaks;
  for (double s : switches)
    if (breaks.empty() || s - breaks.back() > kTimeEps) breaks.push_back(s);
  breaks.back() = horizon_;

  // Lambda nodes: each interval between switches split into pieces of at most cop_dt.
  for (size_t k = 0; k + 1 < breaks.size(); ++k) {
    const double len = breaks[k + 1] - breaks[k];
    const int n = std::max(1, static_cast<int>(std::ceil(len / p.zmp_vertex.cop_dt - 1e-9)));
    for (int j = 0; j < n; ++j) {
      LambdaNode node;
      node.t0 = breaks[k] + len * j / n;
      node.t1 = (j + 1 == n) ? breaks[k + 1] : breaks[k] + len * (j + 1) / n;
      const double mid = 0.5 * (node.t0 + node.t1);
      for (int f = 0; f < n_feet_; ++f) node.contact.push_back(InContact(f, mid));
      nodes_.push_back(node);
    }
  }

  com_offset_ = 0;
  int offset = n_polys_ * 10;
  for (int f = 0; f < n_feet_; ++f) {
    foot_offsets_.push_back(offset);
    offset += static_cast<int>(stances_[f].size()) * vars_per_stance();
  }
  lambda_offset_ = offset;
  n_variables_ = offset + n_nodes() * n_feet_ * n_vertices();
}

bool ZmpModel::InContact(int f, double t) const {
  for (const auto& s : stances_[f])
    if (t >= s.t0 - kTimeEps && t <= s.t1 + kTimeEps) return true;
  return false;
}

double ZmpModel::LambdaStar(int i, int f) const {
  const auto& c = nodes_[i].contact;
  const int n_contact = static_cast<int>(std::count(c.begin(), c.end(), true));
  if (!c[f] || n_contact == 0) return 0.0;
  return 1.0 / (n_contact * n_vertices());
}

int ZmpModel::PolyAt(double t) const {
  const int k = static_cast<int>(std::floor(t / poly_T_ + kTimeEps));
  return std::clamp(k, 0, n_polys_ - 1);
}

int ZmpModel::NodeAt(double t, bool left) const {
  // Nodes are sorted; first node with t1 > t (right) or t1 >= t (left).
  const auto it = std::lower_bound(nodes_.begin(), nodes_.end(), t,
                                   [left](const LambdaNode& n, double time) {
                                     return left ? n.t1 < time - kTimeEps
                                                 : n.t1 <= time + kTimeEps;
                                   });
  if (it == nodes_.end()) return n_nodes() - 1;
  return static_cast<int>(it - nodes_.begin());
}

ZmpModel::FootBlend ZmpModel::Blend(int f, double t) const {
  const auto& st = stances_[f];
  FootBlend b;
  for (size_t s = 0; s < st.size(); ++s) {
    if (t <= st[s].t1 + kTimeEps || s + 1 == st.size()) {
      if (t >= st[s].t0 - kTimeEps || s == 0) {
        b.s_a = b.s_b = static_cast<int>(s);
        return b;
      }
      // Swing from stance s-1 to stance s.
      b.s_a = static_cast<int>(s) - 1;
      b.s_b = static_cast<int>(s);
      b.stance = false;
      b.swing_time = st[s].t0 - st[s - 1].t1;
      b.tau = std::clamp((t - st[s - 1].t1) / b.swing_time, 0.0, 1.0);
      b.b = b.tau * b.tau * (3 - 2 * b.tau);
      b.db = 6 * b.tau * (1 - b.tau) / b.swing_time;
      return b;
    }
  }
  b.s_a = b.s_b = static_cast<int>(st.size()) - 1;
  return b;
}

double ZmpModel::ComBasis(int i, int n, double tau) const {
  const double s = tau / poly_T_;
  if (i < n) return 0.0;
  double factor = 1;  // i (i-1) ... (i-n+1)
  for (int j = 0; j < n; ++j) factor *= (i - j);
  return factor * std::pow(s, i - n) / std::pow(poly_T_, n);
}

void ZmpModel::Com(const Eigen::VectorXd& x, int k, double tau, Eigen::Vector2d* pos,
                   Eigen::Vector2d* vel, Eigen::Vector2d* acc) const {
  const double s = tau / poly_T_, T = poly_T_;
  for (int d = 0; d < 2; ++d) {
    const double* c = x.data() + ComIndex(k, d, 0);
    if (pos) (*pos)[d] = c[0] + s * (c[1] + s * (c[2] + s * (c[3] + s * c[4])));
    if (vel) (*vel)[d] = (c[1] + s * (2 * c[2] + s * (3 * c[3] + s * 4 * c[4]))) / T;
    if (acc) (*acc)[d] = (2 * c[2] + s * (6 * c[3] + s * 12 * c[4])) / (T * T);
  }
}

Eigen::Vector2d ZmpModel::FootXY(const Eigen::VectorXd& x, int f, const FootBlend& b) const {
  const Eigen::Vector2d pa(x[FootIndex(f, b.s_a, 0)], x[FootIndex(f, b.s_a, 1)]);
  const Eigen::Vector2d pb(x[FootIndex(f, b.s_b, 0)], x[FootIndex(f, b.s_b, 1)]);
  return (1 - b.b) * pa + b.b * pb;
}

double ZmpModel::FootYaw(const Eigen::VectorXd& x, int f, const FootBlend& b) const {
  if (!has_yaw_) return 0.0;
  return (1 - b.b) * x[FootIndex(f, b.s_a, 2)] + b.b * x[FootIndex(f, b.s_b, 2)];
}

Eigen::Vector2d ZmpModel::VertexOffset(int v, double alpha) const {
  const double c = std::cos(alpha), s = std::sin(alpha);
  const Eigen::Vector2d& w = vertices_[v];
  return {c * w.x() - s * w.y(), s * w.x() + c * w.y()};
}

Eigen::Vector2d ZmpModel::VertexOffsetDerivative(int v, double alpha) const {
  const double c = std::cos(alpha), s = std::sin(alpha);
  const Eigen::Vector2d& w = vertices_[v];
  return {-s * w.x() - c * w.y(), c * w.x() - s * w.y()};
}

Eigen::Vector2d ZmpModel::Cop(const Eigen::VectorXd& x, double t, int node) const {
  Eigen::Vector2d cop = Eigen::Vector2d::Zero();
  for (int f = 0; f < n_feet_; ++f) {
    const FootBlend b = Blend(f, t);
    const Eigen::Vector2d p = FootXY(x, f, b);
    const double alpha = FootYaw(x, f, b);
    for (int v = 0; v < n_vertices(); ++v)
      cop += x[LambdaIndex(node, f, v)] * (p + VertexOffset(v, alpha));
  }
  return cop;
}

double ZmpModel::FootLoad(const Eigen::VectorXd& x, int node, int f) const {
  double sum = 0;
  for (int v = 0; v < n_vertices(); ++v) sum += x[LambdaIndex(node, f, v)];
  return sum;
}

Eigen::VectorXd ZmpModel::InitialGuess(const Problem& p) const {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n_variables_);
  const Eigen::Vector2d r0 = p.initial.base.pos.head<2>();
  const Eigen::Vector2d v0 = p.initial.base.lin_vel.head<2>();
  // Goal xy; a free goal coordinate is guessed at the capture point r0 + v0 sqrt(h/g) (4.5).
  Eigen::Vector2d goal = p.goal.base.pos.head<2>();
  const Eigen::Vector2d capture = r0 + v0 * std::sqrt(height_ / kGravity);
  if (p.goal.IsFree("x")) goal.x() = capture.x();
  if (p.goal.IsFree("y")) goal.y() = capture.y();
  const Eigen::Vector2d slope = (goal - r0) / horizon_;
  auto line = [&](double t) -> Eigen::Vector2d { return r0 + slope * t; };
  for (int k = 0; k < n_polys_; ++k) {
    const Eigen::Vector2d start = line(k * poly_T_);
    for (int d = 0; d < 2; ++d) {
      x[ComIndex(k, d, 0)] = start[d];
      x[ComIndex(k, d, 1)] = slope[d] * poly_T_;
    }
  }
  for (int f = 0; f < n_feet_; ++f) {
    const Eigen::Vector2d nominal = p.robot.feet[f].nominal_B.head<2>();
    for (size_t s = 0; s < stances_[f].size(); ++s) {
      const Eigen::Vector2d pos =
          s == 0 ? Eigen::Vector2d(p.initial.feet[f].head<2>())
                 : Eigen::Vector2d(line(0.5 * (stances_[f][s].t0 + stances_[f][s].t1)) + nominal);
      x[FootIndex(f, static_cast<int>(s), 0)] = pos.x();
      x[FootIndex(f, static_cast<int>(s), 1)] = pos.y();
    }
  }
  for (int i = 0; i < n_nodes(); ++i)
    for (int f = 0; f < n_feet_; ++f)
      for (int v = 0; v < n_vertices(); ++v) x[LambdaIndex(i, f, v)] = LambdaStar(i, f);
  return x;
}

}  // namespace towr
