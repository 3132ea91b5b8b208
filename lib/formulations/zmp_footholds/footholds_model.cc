#include "formulations/zmp_footholds/footholds_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "formulations/zmp_footholds/support_polygon.h"

namespace towr {

FootholdsModel::FootholdsModel(StepPlan step_plan, std::vector<Eigen::Vector2d> initial,
                               std::vector<Eigen::Vector2d> nominal_xy, double h, double m,
                               double radius)
    : plan(std::move(step_plan)),
      n_feet(static_cast<int>(initial.size())),
      height(h),
      margin(m),
      reach_radius(radius),
      initial_feet(std::move(initial)),
      nominal(std::move(nominal_xy)) {
  com_offset = 0;
  foothold_offset = n_com_variables();
  std::vector<int> current(n_feet, -1);
  for (int j = 0; j < n_phases(); ++j) {
    foothold_of.push_back(current);
    const int swing = plan.phases[j].swing_foot;
    std::vector<int> stance;
    std::vector<Eigen::Vector2d> points;
    for (int i = 0; i < n_feet; ++i) {
      if (i == swing) continue;
      stance.push_back(i);
      points.push_back(initial_feet[i]);
    }
    std::vector<int> order;
    for (int k : ConvexHullCcw(points)) order.push_back(stance[k]);
    if (order.size() < 3) {
      throw std::invalid_argument("the stance feet of phase " + std::to_string(j) +
                                  " span no support area (fewer than 3 feet off a line)");
    }
    support_order.push_back(order);
    if (swing >= 0) current[swing] = j - 1;  // phase j is step j - 1
  }
  foothold_final = current;

  // Acceleration Gram matrix of the powers tau^k, tau = t/T, k = 2..5:
  // G_kl = int_0^T (tau^k)'' (tau^l)'' dt = k(k-1) l(l-1) / ((k+l-3) T^3) = L L^T; the basis
  // phi_k = sum_l (L^-T)_lk tau^l then has int phi_k'' phi_l'' dt = delta_kl.
  for (const auto& phase : plan.phases) {
    Eigen::Matrix4d gram;
    for (int k = 2; k < 6; ++k)
      for (int l = 2; l < 6; ++l) {
        gram(k - 2, l - 2) =
            k * (k - 1) * l * (l - 1) / ((k + l - 3) * std::pow(phase.duration, 3));
      }
    const Eigen::Matrix4d lower = gram.llt().matrixL();
    Eigen::Matrix<double, 6, 6> t = Eigen::Matrix<double, 6, 6>::Zero();
    t(0, 0) = 1;
    t(1, 1) = 1;
    t.block<4, 4>(2, 2) = lower.transpose().inverse();
    to_monomial.push_back(t);
  }
}

Eigen::Vector2d FootholdsModel::Foothold(const Eigen::VectorXd& x, int step, int foot) const {
  if (step < 0) return initial_feet[foot];
  const int c = FootholdCol(step);
  return Eigen::Vector2d(x[c], x[c + 1]);
}

Eigen::Matrix<double, 6, 1> FootholdsModel::Basis(int phase, double t, int order) const {
  const double duration = plan.phases[phase].duration;
  const double tau = t / duration;
  Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
  for (int k = order; k < 6; ++k) {
    double factor = 1;
    for (int m = 0; m < order; ++m) factor *= k - m;
    b[k] = factor * std::pow(tau, k - order) / std::pow(duration, order);
  }
  return to_monomial[phase].transpose() * b;
}

Eigen::Vector2d FootholdsModel::Com(const Eigen::VectorXd& x, int phase, double t,
                                    int order) const {
  const Eigen::Matrix<double, 6, 1> b = Basis(phase, t, order);
  return Eigen::Vector2d(b.dot(x.segment<6>(ComCol(phase, 0, 0))),
                         b.dot(x.segment<6>(ComCol(phase, 1, 0))));
}

Eigen::Vector2d FootholdsModel::Zmp(const Eigen::VectorXd& x, int phase, double t) const {
  return Com(x, phase, t, 0) - height / gravity * Com(x, phase, t, 2);
}

int FootholdsModel::PhaseAt(double t, double* local) const {
  int j = 0;
  while (j + 1 < n_phases() && t >= plan.phases[j + 1].t_start) ++j;
  *local = std::clamp(t - plan.phases[j].t_start, 0.0, plan.phases[j].duration);
  return j;
}

std::vector<Instant> PhaseInstants(const StepPlan& plan, double dt, bool with_end) {
  std::vector<Instant> out;
  for (int j = 0; j < static_cast<int>(plan.phases.size()); ++j) {
    const double duration = plan.phases[j].duration;
    const int n = std::max(1, static_cast<int>(std::ceil(duration / dt - 1e-9)));
    for (int k = 0; k <= (with_end ? n : n - 1); ++k) out.push_back({j, duration * k / n});
  }
  return out;
}

}  // namespace towr
