// Cubic Hermite weights, the phase-based spline and the Euler-angle kinematics.
#include <random>

#include <gtest/gtest.h>

#include "math/euler_zyx.h"
#include "splines/hermite.h"
#include "splines/phase_spline.h"

namespace towr {
namespace {

double Cubic(const double q[4], double tau, double T, int order) {
  const HermiteWeights h = ComputeHermiteWeights(tau, T);
  double v = 0;
  for (int j = 0; j < 4; ++j) v += h.w[order][j] * q[j];
  return v;
}

TEST(Hermite, InterpolatesEndValuesAndDerivatives) {
  const double q[4] = {0.3, -1.2, 2.0, 0.7};  // x0, v0, x1, v1
  const double T = 0.37;
  EXPECT_NEAR(Cubic(q, 0, T, 0), q[0], 1e-12);
  EXPECT_NEAR(Cubic(q, 0, T, 1), q[1], 1e-12);
  EXPECT_NEAR(Cubic(q, T, T, 0), q[2], 1e-12);
  EXPECT_NEAR(Cubic(q, T, T, 1), q[3], 1e-12);
}

TEST(Hermite, DerivativeOrdersAreConsistent) {
  const double q[4] = {0.3, -1.2, 2.0, 0.7};
  const double T = 0.37, h = 1e-6;
  for (double tau : {0.01, 0.1, 0.2, 0.33}) {
    for (int o = 0; o < 3; ++o) {
      const double fd = (Cubic(q, tau + h, T, o) - Cubic(q, tau - h, T, o)) / (2 * h);
      EXPECT_NEAR(Cubic(q, tau, T, o + 1), fd, 1e-6) << "order " << o << " tau " << tau;
    }
  }
}

TEST(Hermite, DurationDerivativeMatchesFiniteDifferences) {
  const double q[4] = {0.3, -1.2, 2.0, 0.7};
  const double T = 0.37, h = 1e-7;
  for (double tau : {0.0, 0.05, 0.2, 0.36}) {
    const HermiteWeights w = ComputeHermiteWeights(tau, T);
    for (int o = 0; o < 4; ++o) {
      double analytic = 0;
      for (int j = 0; j < 4; ++j) analytic += w.dT[o][j] * q[j];
      const double fd = (Cubic(q, tau, T + h, o) - Cubic(q, tau, T - h, o)) / (2 * h);
      EXPECT_NEAR(analytic, fd, 1e-5 * std::max(1.0, std::abs(fd))) << "order " << o;
    }
  }
}

TEST(Hermite, BezierControlPointsBoundTheCubic) {
  // A cubic lies in the convex hull of its control points: min/max over samples inside.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int trial = 0; trial < 50; ++trial) {
    const double q[4] = {u(rng), u(rng), u(rng), u(rng)};
    const double T = 0.2 + 0.1 * (trial % 5);
    const BezierWeights b = ComputeBezierWeights(T);
    double lo = 1e9, hi = -1e9;
    for (int i = 0; i < 4; ++i) {
      double c = 0;
      for (int j = 0; j < 4; ++j) c += b.c[i][j] * q[j];
      lo = std::min(lo, c);
      hi = std::max(hi, c);
    }
    for (int k = 0; k <= 100; ++k) {
      const double v = Cubic(q, T * k / 100, T, 0);
      EXPECT_GE(v, lo - 1e-12);
      EXPECT_LE(v, hi + 1e-12);
    }
  }
}

/// Stance (constant) 0.3 s, swing of 2 pieces 0.4 s, stance 0.5 s; node variables 0..
PhaseSpline MakeFootSpline(Eigen::VectorXd& x, bool timing) {
  PhaseSpline s({{0.3, true, 1}, {0.4, false, 2}, {0.5, true, 1}}, 1.2);
  int v = 0;
  for (int n = 0; n < s.num_nodes(); ++n) {
    s.nodes()[n].pos_var = v;
    v += 3;
    if (!s.NodeIsConstant(n)) {
      s.nodes()[n].vel_var = v;
      v += 3;
    }
  }
  if (timing) {
    s.SetTimingVariables({v, v + 1}, {0.1, 0.2}, {1.0, 1.1});
    v += 2;
  }
  x.resize(v);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < v; ++i) x[i] = u(rng);
  if (timing) {  // switch times: durations 0.3, 0.4, 0.5
    x[v - 2] = 0.3;
    x[v - 1] = 0.7;
  }
  return s;
}

TEST(PhaseSpline, ConstantPhasesHoldAndJunctionsAreContinuous) {
  Eigen::VectorXd x;
  const PhaseSpline s = MakeFootSpline(x, false);
  EXPECT_EQ(s.num_nodes(), 3);  // stance node, inner swing node, stance node
  auto e = s.MakeEval();
  s.Evaluate(x, 0.1, e);
  EXPECT_TRUE(e.value[0].isApprox(s.NodePos(x, 0)));
  EXPECT_TRUE(e.value[1].isZero());
  s.Evaluate(x, 1.0, e);
  EXPECT_TRUE(e.value[0].isApprox(s.NodePos(x, 2)));
  // Continuity of value and derivative at the swing's inner junction (t = 0.5).
  auto a = s.MakeEval(), b = s.MakeEval();
  s.Evaluate(x, 0.5 - 1e-9, a);
  s.Evaluate(x, 0.5 + 1e-9, b);
  EXPECT_LT((a.value[0] - b.value[0]).norm(), 1e-6);
  EXPECT_LT((a.value[1] - b.value[1]).norm(), 1e-6);
  // The swing starts at the first stance position with zero velocity.
  s.Evaluate(x, 0.3 + 1e-9, a);
  EXPECT_LT((a.value[0] - s.NodePos(x, 0)).norm(), 1e-6);
  EXPECT_LT(a.value[1].norm(), 1e-5);
}

TEST(PhaseSpline, DurationJacobianMatchesFiniteDifferences) {
  Eigen::VectorXd x;
  const PhaseSpline s = MakeFootSpline(x, true);
  auto e = s.MakeEval(), ep = s.MakeEval(), em = s.MakeEval();
  const double h = 1e-7;
  for (double t : {0.35, 0.45, 0.55, 0.65}) {
    s.Evaluate(x, t, e);
    for (int m = 0; m < s.num_timing_vars(); ++m) {
      Eigen::VectorXd xp = x, xm = x;
      xp[s.timing_vars()[m]] += h;
      xm[s.timing_vars()[m]] -= h;
      s.Evaluate(xp, t, ep);
      s.Evaluate(xm, t, em);
      for (int o = 0; o < 3; ++o) {
        const Eigen::Vector3d fd = (ep.value[o] - em.value[o]) / (2 * h);
        EXPECT_LT((e.d_dur[o].col(m) - fd).norm(), 1e-4 * std::max(1.0, fd.norm()))
            << "t " << t << " order " << o << " duration " << m;
      }
    }
  }
}

TEST(PhaseSpline, LastPhaseEndsAtTheHorizon) {
  Eigen::VectorXd x;
  const PhaseSpline s = MakeFootSpline(x, true);
  std::vector<double> d;
  s.Durations(x, d);
  EXPECT_NEAR(d[0] + d[1] + d[2], 1.2, 1e-12);
  EXPECT_NEAR(d[0], 0.3, 1e-12);
  EXPECT_NEAR(d[1], 0.4, 1e-12);
  // Variables are the switch times t_1, t_2: d0 = t1, d1 = t2 - t1, d2 = T - t2.
  EXPECT_DOUBLE_EQ(s.DurationDerivative(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(s.DurationDerivative(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(s.DurationDerivative(1, 0), -1.0);
  EXPECT_DOUBLE_EQ(s.DurationDerivative(1, 1), 1.0);
  EXPECT_DOUBLE_EQ(s.DurationDerivative(2, 0), 0.0);
  EXPECT_DOUBLE_EQ(s.DurationDerivative(2, 1), -1.0);
}

TEST(PhaseSpline, PossibleNodesCoverTheActiveSegment) {
  Eigen::VectorXd x;
  const PhaseSpline s = MakeFootSpline(x, true);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> t1(0.1, 1.0), t2(0.2, 1.1), tt(0.0, 1.2);
  auto e = s.MakeEval();
  for (int k = 0; k < 200; ++k) {
    // Switch times anywhere within their bounds, even crossing (an infeasible iterate).
    x[s.timing_vars()[0]] = t1(rng);
    x[s.timing_vars()[1]] = t2(rng);
    const double t = tt(rng);
    s.Evaluate(x, t, e);
    const auto nodes = s.PossibleNodes(t);
    const auto& seg = s.segments()[e.segment];
    EXPECT_NE(std::find(nodes.begin(), nodes.end(), seg.node0), nodes.end());
    EXPECT_NE(std::find(nodes.begin(), nodes.end(), seg.node1), nodes.end());
  }
}

TEST(EulerZyx, RotationIsRzRyRx) {
  const Eigen::Vector3d e(0.3, -0.4, 1.1);
  const EulerZyx eu(e);
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(e.z(), Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(e.y(), Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(e.x(), Eigen::Vector3d::UnitX()))
                                .matrix();
  EXPECT_TRUE(eu.R.isApprox(R, 1e-12));
}

TEST(EulerZyx, OmegaIsTheWorldAngularVelocityOfR) {
  // [omega]x = dR/dt R^T for e(t) = e0 + de t.
  const Eigen::Vector3d e0(0.3, -0.4, 1.1), de(0.7, -0.2, 0.5);
  const double h = 1e-6;
  const Eigen::Matrix3d dR = (EulerZyx(e0 + h * de).R - EulerZyx(e0 - h * de).R) / (2 * h);
  const Eigen::Matrix3d W = dR * EulerZyx(e0).R.transpose();
  const Eigen::Vector3d w = EulerZyx(e0).Omega(de);
  EXPECT_TRUE(W.isApprox(Skew(w), 1e-6));
}

TEST(EulerZyx, DerivativesMatchFiniteDifferences) {
  const Eigen::Vector3d e(0.3, -0.4, 1.1), de(0.7, -0.2, 0.5), dde(-1.0, 2.0, 0.3);
  const EulerZyx eu(e);
  const double h = 1e-6;
  Eigen::Matrix3d dw_de, ddw_de, ddw_dde;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d ek = h * Eigen::Vector3d::Unit(k);
    const EulerZyx p(e + ek), m(e - ek);
    EXPECT_TRUE(eu.dR[k].isApprox((p.R - m.R) / (2 * h), 1e-6)) << k;
    dw_de.col(k) = (p.Omega(de) - m.Omega(de)) / (2 * h);
    ddw_de.col(k) = (p.OmegaDot(de, dde) - m.OmegaDot(de, dde)) / (2 * h);
    ddw_dde.col(k) = (eu.OmegaDot(de + ek, dde) - eu.OmegaDot(de - ek, dde)) / (2 * h);
  }
  EXPECT_TRUE(eu.DOmegaDe(de).isApprox(dw_de, 1e-6));
  EXPECT_TRUE(eu.DOmegaDotDe(de, dde).isApprox(ddw_de, 1e-6));
  EXPECT_TRUE(eu.DOmegaDotDde(de).isApprox(ddw_dde, 1e-6));
  // And omega' is the time derivative of omega along e(t).
  const Eigen::Vector3d w_fd =
      (EulerZyx(e + h * de + 0.5 * h * h * dde).Omega(de + h * dde) -
       EulerZyx(e - h * de + 0.5 * h * h * dde).Omega(de - h * dde)) / (2 * h);
  EXPECT_LT((eu.OmegaDot(de, dde) - w_fd).norm(), 1e-5);
}

}  // namespace
}  // namespace towr
