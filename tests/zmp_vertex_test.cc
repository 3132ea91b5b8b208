// zmp_vertex (thesis ch. 4): options block of the loader, Jacobians of every constraint and the
// cost, the capture point (4.5) as the solution of the one-point-foot case, and the CoP inside
// the convex hull of the stance feet on the sampled output (an independent geometric check).
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "formulations/zmp_vertex/zmp_vertex.h"
#include "nlp/jacobian_check.h"
#include "nlp/solver.h"
#include "planner/formulation_plans.h"
#include "planner/planner.h"
#include "problem/problem_loader.h"
#include "test_problems.h"

namespace towr {
namespace {

const std::string kProblems = std::string(TOWR_SOURCE_DIR) + "/problems/";

Problem Load(const std::string& yaml) { return LoadProblemFromString(yaml, "z.yaml", ""); }

std::string LoadError(const std::string& yaml) {
  try {
    Load(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// --- options block ----------------------------------------------------------------------------

TEST(ZmpVertexOptions, DefaultsAndValues) {
  const Problem d = Load("formulation: zmp_vertex\n");
  EXPECT_EQ(d.formulation, Formulation::kZmpVertex);
  EXPECT_DOUBLE_EQ(d.zmp_vertex.poly_duration, 0.05);
  EXPECT_DOUBLE_EQ(d.zmp_vertex.cop_dt, 0.02);
  EXPECT_DOUBLE_EQ(d.zmp_vertex.robustness_weight, 1.0);
  EXPECT_DOUBLE_EQ(d.zmp_vertex.swing_height, 0.08);
  EXPECT_DOUBLE_EQ(d.zmp_vertex.max_foot_yaw, 0.5);
  const Problem p = Load(
      "formulation: zmp_vertex\nzmp_vertex: {poly_duration: 0.1, cop_dt: 0.01, "
      "robustness_weight: 0, swing_height: 0.05, max_foot_yaw: 0.2}\n");
  EXPECT_DOUBLE_EQ(p.zmp_vertex.poly_duration, 0.1);
  EXPECT_DOUBLE_EQ(p.zmp_vertex.cop_dt, 0.01);
  EXPECT_DOUBLE_EQ(p.zmp_vertex.robustness_weight, 0.0);
  EXPECT_DOUBLE_EQ(p.zmp_vertex.swing_height, 0.05);
  EXPECT_DOUBLE_EQ(p.zmp_vertex.max_foot_yaw, 0.2);
  // The resolved YAML holds the block and reads back to the same values.
  const Problem q = Load(ProblemToYaml(p));
  EXPECT_DOUBLE_EQ(q.zmp_vertex.poly_duration, 0.1);
  EXPECT_DOUBLE_EQ(q.zmp_vertex.cop_dt, 0.01);
  EXPECT_DOUBLE_EQ(q.zmp_vertex.swing_height, 0.05);
  EXPECT_DOUBLE_EQ(q.zmp_vertex.max_foot_yaw, 0.2);
}

TEST(ZmpVertexOptions, BadValuesNameFileLineColumnAndKey) {
  EXPECT_EQ(LoadError("zmp_vertex: {cop_dt: -0.02}\n"),
            "z.yaml:1:22: zmp_vertex.cop_dt: must be > 0, got -0.02");
  EXPECT_EQ(LoadError("zmp_vertex:\n  poly_duration: 0\n"),
            "z.yaml:2:18: zmp_vertex.poly_duration: must be > 0, got 0");
  EXPECT_NE(LoadError("zmp_vertex: {robustness_weight: -1}\n").find("must be >= 0"),
            std::string::npos);
  EXPECT_NE(LoadError("zmp_vertex: {swing_height: fast}\n").find("expected a number"),
            std::string::npos);
  const std::string typo = LoadError("zmp_vertex: {cop_td: 0.02}\n");
  EXPECT_NE(typo.find("did you mean 'cop_dt'"), std::string::npos) << typo;
}

TEST(ZmpVertexOptions, PlannerRejectsWhatTheLipmCannotDo) {
  auto check_error = [](const std::string& yaml) -> std::string {
    try {
      CheckPlannable(Load(yaml));
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  const std::string base = "formulation: zmp_vertex\nrobot: hyq\nduration: 2\n";
  EXPECT_NE(check_error(base + "gait: {pattern: bound, steps_per_foot: 2}\n").find("flight"),
            std::string::npos);
  EXPECT_NE(check_error(base + "terrain: gap\ngait: {pattern: trot}\n").find("flat"),
            std::string::npos);
  EXPECT_NE(check_error(base + "gait: {pattern: trot, optimize_timing: true}\n")
                .find("gait.optimize_timing"),
            std::string::npos);
  EXPECT_NE(check_error(base + "gait: {pattern: trot}\ninitial: {base: {rpy: [0, 0, 0.3]}}\n")
                .find("initial.base"),
            std::string::npos);
  EXPECT_EQ(check_error(base + "gait: {pattern: trot}\n"), "");
}

// --- Jacobians --------------------------------------------------------------------------------

/// A random point near the initial guess. Fixed variables (swing loads bounded to 0, the
/// initial state) are perturbed too, so that every Jacobian entry is exercised with a
/// non-zero factor (the derivatives hold everywhere, not only inside the bounds).
Eigen::VectorXd RandomPoint(const Nlp& nlp, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd x = nlp.InitialGuess(), lo, hi;
  nlp.VariableBounds(lo, hi);
  for (int i = 0; i < x.size(); ++i) {
    x[i] += 0.1 * u(rng);
    if (lo[i] == hi[i]) continue;
    const double a = std::isfinite(lo[i]) ? lo[i] : -1e9, b = std::isfinite(hi[i]) ? hi[i] : 1e9;
    x[i] = std::clamp(x[i], a + 1e-3 * std::min(1.0, b - a), b - 1e-3 * std::min(1.0, b - a));
  }
  return x;
}

/// hyq trot with point feet, or the biped walking on square feet (yaw variables).
Problem JacobianTask(bool square_feet) {
  Problem p = testing::TestProblem(square_feet ? "biped" : "hyq", TerrainType::kFlat, 1.6, 0.3,
                                   square_feet ? "walk" : "trot", 2, false);
  p.formulation = Formulation::kZmpVertex;
  if (square_feet) p.robot.foot_vertices = {{0.05, 0.04}, {-0.05, 0.04}, {-0.05, -0.04}, {0.05, -0.04}};
  return p;
}

TEST(ZmpVertexJacobian, EveryConstraintAndTheCostMatchFiniteDifferences) {
  for (bool square : {false, true}) {
    const Problem p = JacobianTask(square);
    ZmpVertexFormulation f(p, p.gait.phases, ZmpVertexFormulation::Options{});
    std::vector<std::string> names;
    for (const auto& c : f.nlp().constraints()) names.push_back(c->name());
    for (const char* n :
         {"com_continuity", "lipm_dynamics", "lipm_friction", "range_of_motion", "load_sum",
          "com_goal"})
      EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
    ASSERT_EQ(f.nlp().costs().size(), 1u);
    EXPECT_EQ(f.model().has_yaw(), square);
    for (unsigned seed : {1u, 2u, 3u}) {
      const Eigen::VectorXd x = RandomPoint(f.nlp(), seed);
      for (const auto& m : CheckJacobian(f.nlp(), x, 1e-6))
        ADD_FAILURE() << (square ? "square: " : "point: ") << m.constraint << " row " << m.row
                      << " / " << m.variable << " col " << m.col << ": analytic " << m.analytic
                      << " numeric " << m.numeric;
      for (const auto& m : CheckCostGradient(f.nlp(), x, 1e-6))
        ADD_FAILURE() << "cost / " << m.variable << " col " << m.col << ": analytic "
                      << m.analytic << " numeric " << m.numeric;
    }
  }
}

TEST(ZmpVertexJacobian, EveryRowWrittenAndPatternFixed) {
  for (bool square : {false, true}) {
    const Problem p = JacobianTask(square);
    ZmpVertexFormulation f(p, p.gait.phases, ZmpVertexFormulation::Options{});
    const Eigen::VectorXd x1 = RandomPoint(f.nlp(), 11), x2 = RandomPoint(f.nlp(), 12);
    for (const auto& c : f.nlp().constraints()) {
      Eigen::VectorXd g = Eigen::VectorXd::Constant(c->rows(), std::nan(""));
      Eigen::VectorXd lo = g, hi = g;
      c->Evaluate(x1, g);
      c->Bounds(lo, hi);
      EXPECT_TRUE(g.allFinite()) << c->name();
      EXPECT_FALSE(lo.hasNaN() || hi.hasNaN()) << c->name();
      JacobianWriter s1(JacobianWriter::Mode::kStructure), s2(JacobianWriter::Mode::kStructure);
      c->Jacobian(x1, s1);
      c->Jacobian(x2, s2);
      EXPECT_EQ(s1.rows(), s2.rows()) << c->name();
      EXPECT_EQ(s1.cols(), s2.cols()) << c->name();
    }
  }
}

TEST(ZmpVertexJacobian, CheckerCatchesAWrongDerivative) {
  // The checker is live for this NLP: perturbing the analytic Jacobian values must be noticed.
  const Problem p = JacobianTask(false);
  ZmpVertexFormulation f(p, p.gait.phases, ZmpVertexFormulation::Options{});
  const Eigen::VectorXd x = RandomPoint(f.nlp(), 7);
  Eigen::MatrixXd dense = DenseJacobian(f.nlp(), x);
  Eigen::MatrixXd numeric(dense.rows(), dense.cols());
  Eigen::VectorXd gp(dense.rows()), gm(dense.rows());
  for (int j = 0; j < x.size(); ++j) {
    Eigen::VectorXd xp = x, xm = x;
    const double h = 1e-6 * std::max(1.0, std::abs(x[j]));
    xp[j] += h;
    xm[j] -= h;
    f.nlp().Constraints(xp, gp);
    f.nlp().Constraints(xm, gm);
    numeric.col(j) = (gp - gm) / (2 * h);
  }
  EXPECT_LT((dense - numeric).cwiseAbs().maxCoeff(), 1e-5);
  dense(0, 0) += 1e-3;
  EXPECT_GT((dense - numeric).cwiseAbs().maxCoeff(), 5e-4);
}

// --- capture point ----------------------------------------------------------------------------

TEST(ZmpVertexCapturePoint, OnePointFootUnconstrainedStepsOnTheCapturePoint) {
  // One point foot, one stance over the whole horizon, foothold free, no range of motion, no
  // cost, goal velocity zero and goal position free: the foothold is the CoP held constant, and
  // (4.5) gives r0 + sqrt(h/g) v0 (for a finite horizon T exactly r0 + sqrt(h/g) coth(T
  // sqrt(g/h)) v0, which differs by < 1e-9 m at T = 3 s).
  Problem p = testing::TestProblem("monoped", TerrainType::kFlat, 3.0, 0.0, "stand", 0, false);
  p.formulation = Formulation::kZmpVertex;
  p.initial.base.pos.head<2>() << 0.1, -0.05;
  p.initial.base.lin_vel << 0.4, 0.25, 0;
  p.goal.free = {"x", "y", "z"};
  ZmpVertexFormulation::Options options;
  options.range_of_motion = false;
  options.robustness_cost = false;
  options.fix_initial_footholds = false;
  options.friction = false;
  ZmpVertexFormulation f(p, p.gait.phases, options);
  SolverOptions opt;
  opt.tol = 1e-10;
  opt.constr_viol_tol = 1e-10;
  const SolverResult r = SolveNlp(f.nlp(), opt, nullptr);
  ASSERT_TRUE(r.converged) << r.status;
  const double h = p.initial.base.pos.z();
  const Eigen::Vector2d capture =
      p.initial.base.pos.head<2>() + std::sqrt(h / kGravity) * p.initial.base.lin_vel.head<2>();
  const Eigen::Vector2d foot(r.x[f.model().FootIndex(0, 0, 0)], r.x[f.model().FootIndex(0, 0, 1)]);
  EXPECT_LT((foot - capture).norm(), 1e-3) << foot.transpose() << " vs " << capture.transpose();
  ::testing::Test::RecordProperty("capture_point_error_um",
                                  std::to_string((foot - capture).norm() * 1e6));
  // Sanity of the sampled plan: the CoM comes to rest above the foot.
  const Trajectory traj = f.Sample(r.x, 0.01);
  EXPECT_LT((traj.samples.back().base_pos.head<2>() - foot).norm(), 5e-3);
  EXPECT_LT(traj.samples.back().base_lin_vel.norm(), 1e-6);
}

// --- CoP inside the support area (independent geometry on the sampled output) -----------------

/// Distance [m] from q to the convex hull of pts (0 inside). Monotone-chain hull; degenerate
/// hulls (a point or a segment) handled as such.
double DistanceToHull(std::vector<Eigen::Vector2d> pts, const Eigen::Vector2d& q) {
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  auto seg = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& q) {
    const Eigen::Vector2d ab = b - a;
    const double l2 = ab.squaredNorm();
    const double s = l2 > 0 ? std::clamp((q - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
    return (a + s * ab - q).norm();
  };
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::vector<Eigen::Vector2d> hull;
  for (int pass = 0; pass < 2; ++pass) {
    const size_t start = hull.size();
    for (const auto& p : pts) {
      while (hull.size() >= start + 2 && cross(hull[hull.size() - 2], hull.back(), p) <= 1e-12)
        hull.pop_back();
      hull.push_back(p);
    }
    hull.pop_back();
    std::reverse(pts.begin(), pts.end());
  }
  if (hull.empty()) return (pts.front() - q).norm();
  double inside = true, dist = 1e9;
  for (size_t i = 0; i < hull.size(); ++i) {
    const auto& a = hull[i];
    const auto& b = hull[(i + 1) % hull.size()];
    dist = std::min(dist, seg(a, b, q));
    if (cross(a, b, q) < 0) inside = false;
  }
  return (hull.size() >= 3 && inside) ? 0.0 : dist;
}

TEST(ZmpVertexHull, HullDistanceIsRight) {
  const std::vector<Eigen::Vector2d> sq = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}};
  EXPECT_DOUBLE_EQ(DistanceToHull(sq, {0.3, 0.7}), 0.0);
  EXPECT_NEAR(DistanceToHull(sq, {1.5, 0.5}), 0.5, 1e-12);
  EXPECT_NEAR(DistanceToHull({{0, 0}, {2, 0}}, {1, 0.1}), 0.1, 1e-12);
  EXPECT_NEAR(DistanceToHull({{0, 0}, {2, 0}}, {1, 0}), 0.0, 1e-12);
  EXPECT_NEAR(DistanceToHull({{1, 1}}, {1, 2}), 1.0, 1e-12);
}

/// Largest distance of the sampled CoP from the hull of the vertices of the feet in contact
/// (foot yaw 0: the test problems fix it through max_foot_yaw = 0).
double WorstCopOutside(const Problem& p, const Trajectory& traj) {
  double worst = 0;
  for (const auto& s : traj.samples) {
    EXPECT_TRUE(s.has_cop);
    std::vector<Eigen::Vector2d> pts;
    for (const auto& f : s.feet)
      if (f.contact)
        for (const auto& v : p.robot.foot_vertices) pts.push_back(f.pos.head<2>() + v);
    if (pts.empty()) return 1e9;
    worst = std::max(worst, DistanceToHull(pts, s.cop));
  }
  return worst;
}

TEST(ZmpVertexHull, SolvedCopStaysInsideTheStanceFeet) {
  struct Case {
    std::string file;
    std::vector<std::string> overrides;
  };
  const std::vector<Case> cases = {
      {"zmp_trot_hyq_4steps", {}},
      {"zmp_walk_hyq_4steps", {}},
      {"zmp_biped_walk", {"zmp_vertex.max_foot_yaw=0"}},
  };
  for (const auto& c : cases) {
    const Problem p = LoadProblem(kProblems + c.file + ".yaml", c.overrides);
    const PlanResult r = Plan(p);
    ASSERT_TRUE(r.summary.converged) << c.file << ": " << r.summary.status;
    Problem resolved = r.problem;
    // 1 ms resampling of the plan is what verify sees; the output file is at sample_dt.
    EXPECT_LT(WorstCopOutside(resolved, r.trajectory), 1e-5) << c.file;
    // The forces written are the vertical load share times m g.
    for (const auto& s : r.trajectory.samples) {
      double fz = 0;
      for (const auto& f : s.feet) fz += f.force.z();
      EXPECT_NEAR(fz, p.robot.mass * kGravity, 1e-4 * p.robot.mass * kGravity) << c.file;
    }
  }
}

}  // namespace
}  // namespace towr
