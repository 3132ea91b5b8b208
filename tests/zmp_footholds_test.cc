// Formulation zmp_footholds (thesis ch. 3): phase planner, support-polygon geometry, Jacobians
// of every constraint and the cost, the four Table 3.1 tasks solved end to end with an
// independent geometric check of the ZMP, the task block of the loader, and the zmp columns.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "formulations/zmp_footholds/phase_planner.h"
#include "formulations/zmp_footholds/support_polygon.h"
#include "formulations/zmp_footholds/zmp_footholds.h"
#include "nlp/jacobian_check.h"
#include "output/writers.h"
#include "planner/formulation_plans.h"
#include "planner/planner.h"
#include "problem/input_error.h"
#include "problem/problem_loader.h"

#ifndef TOWR_SOURCE_DIR
#error "TOWR_SOURCE_DIR must point at the repository (set by tests/CMakeLists.txt)"
#endif

namespace towr {
namespace {

const std::string kProblems = std::string(TOWR_SOURCE_DIR) + "/problems/";

Problem LoadTask(const std::string& name) { return LoadProblem(kProblems + name + ".yaml"); }

Problem LoadYaml(const std::string& yaml) {
  return LoadProblemFromString(yaml, "test.yaml", "", {});
}

/// A problem resolved the way PlanZmpFootholds resolves it (flat ground at 0).
Problem Resolved(Problem p) {
  ResolveZmpFootholds(p, 0.0);
  const auto terrain = MakeTerrain(p.terrain);
  ResolveNominal(p, *terrain);
  return p;
}

// ---------------------------------------------------------------------------------------------
// Phase planner.

struct StepCase {
  double goal_x, goal_y;
  int steps;
};

class ZmpFootholdsStepCount : public ::testing::TestWithParam<StepCase> {};

TEST_P(ZmpFootholdsStepCount, FromGoalDistanceAndMaxStepLength) {
  const StepCase& c = GetParam();
  const ZmpFootholdsConfig config;  // max step 0.25 m per cycle, body shift up to 0.1 m
  const StepPlan plan = PlanSteps(config, {2, 0, 3, 1}, Eigen::Vector2d(0, 0),
                                  Eigen::Vector2d(c.goal_x, c.goal_y));
  EXPECT_EQ(plan.n_steps(), c.steps);
  ASSERT_EQ(plan.phases.size(), 1u + c.steps);
  EXPECT_NEAR(plan.horizon, 1.5 + 0.7 * c.steps, 1e-12);
  EXPECT_EQ(plan.phases[0].swing_foot, -1);
  EXPECT_DOUBLE_EQ(plan.phases[0].duration, 1.5);
  for (int s = 0; s < plan.n_steps(); ++s) {
    // Lateral sequence LH -> LF -> RH -> RF (robot order LF, RF, LH, RH).
    EXPECT_EQ(plan.phases[s + 1].swing_foot, (std::vector<int>{2, 0, 3, 1})[s % 4]);
    EXPECT_NEAR(plan.phases[s + 1].t_start, 1.5 + 0.7 * s, 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Goals, ZmpFootholdsStepCount,
    ::testing::Values(StepCase{0, 0, 0},        // Table 3.1 stance
                      StepCase{0.05, 0.05, 0},  // close: only the body shifts
                      StepCase{0.1, 0, 0},      // exactly max_body_shift
                      StepCase{0, 0.15, 4},     // Table 3.1 side
                      StepCase{0.25, 0, 4},     // exactly one max step length
                      StepCase{0.26, 0, 8},
                      StepCase{-0.3, 0, 8},     // Table 3.1 backward
                      StepCase{0.4, -0.2, 8},   // Table 3.1 forward
                      StepCase{1.0, 0, 16}));

TEST(ZmpFootholdsPlanner, TableTasksGetTheThesisStepCountsAndHorizons) {
  const struct {
    const char* name;
    int steps;
    double horizon;
  } cases[] = {{"footholds_stance", 0, 1.5},
               {"footholds_side", 4, 4.3},
               {"footholds_forward", 8, 7.1},
               {"footholds_backward", 8, 7.1}};
  for (const auto& c : cases) {
    const Problem p = LoadTask(c.name);
    EXPECT_NEAR(p.duration, c.horizon, 1e-9) << c.name;  // the loader uses the planner's T
    const ZmpFootholdsFormulation f(Resolved(p), 0.0);
    EXPECT_EQ(f.model().plan.n_steps(), c.steps) << c.name;
    // Thesis Table 3.1 variables: 12 per CoM polynomial + 2 per foothold.
    EXPECT_EQ(f.nlp().n_variables(), 12 * (c.steps + 1) + 2 * c.steps) << c.name;
  }
}

TEST(ZmpFootholdsPlanner, SequenceNamesMustBeRobotFeet) {
  RobotModel robot;
  robot.name = "r";
  robot.feet = {{"A", {0, 0, -0.5}, {0.1, 0.1, 0.1}}};
  ZmpFootholdsConfig config;
  EXPECT_THROW(ResolveStepSequence(config, robot), std::invalid_argument);
  config.step_sequence = {"A"};
  EXPECT_EQ(ResolveStepSequence(config, robot), std::vector<int>{0});
}

// ---------------------------------------------------------------------------------------------
// Support polygon geometry.

TEST(ZmpFootholdsGeometry, HullIsCounterClockwiseWithoutCollinearOrRepeatedPoints) {
  const std::vector<Eigen::Vector2d> pts = {{1, 1}, {0, 0}, {1, 0}, {0.5, 0}, {0, 1},
                                            {0.5, 0.5}, {1, 1}};
  const std::vector<int> hull = ConvexHullCcw(pts);
  ASSERT_EQ(hull.size(), 4u);
  double area2 = 0;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = pts[hull[i]];
    const Eigen::Vector2d& b = pts[hull[(i + 1) % hull.size()]];
    area2 += a.x() * b.y() - b.x() * a.y();
  }
  EXPECT_NEAR(area2, 2.0, 1e-12);  // positive: counter-clockwise, unit square
  EXPECT_LT(ConvexHullCcw({{0, 0}, {1, 1}, {2, 2}}).size(), 3u);  // collinear: no area
}

TEST(ZmpFootholdsGeometry, SignedDistanceIsTheNormalizedLineEquation) {
  // Edge from (0,0) to (2,0): the inside (left) is +y.
  EXPECT_NEAR(SignedEdgeDistance({0, 0}, {2, 0}, {0.3, 0.7}), 0.7, 1e-15);
  EXPECT_NEAR(SignedEdgeDistance({0, 0}, {2, 0}, {5, -0.2}), -0.2, 1e-15);
  EXPECT_NEAR(SignedEdgeDistance({0, 0}, {1, 1}, {0, 1}), std::sqrt(0.5), 1e-15);
}

TEST(ZmpFootholdsGeometry, WeightsReproduceInsidePointsAndProjectOutsideOnes) {
  const std::vector<Eigen::Vector2d> quad = {
      {-0.3, -0.3}, {0.35, -0.28}, {0.3, 0.3}, {-0.32, 0.29}};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.25, 0.25);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector2d q(u(rng), u(rng));
    const Eigen::VectorXd w = SupportWeights(quad, q);
    EXPECT_NEAR(w.sum(), 1.0, 1e-12);
    EXPECT_GE(w.minCoeff(), 0.0);
    Eigen::Vector2d p = Eigen::Vector2d::Zero();
    for (int i = 0; i < 4; ++i) p += w[i] * quad[i];
    EXPECT_LT((p - q).norm(), 1e-12);
  }
  const std::vector<Eigen::Vector2d> tri = {{0, 0}, {1, 0}, {0, 1}};
  const Eigen::VectorXd b = SupportWeights(tri, {0.2, 0.3});  // barycentric
  EXPECT_NEAR(b[0], 0.5, 1e-12);
  EXPECT_NEAR(b[1], 0.2, 1e-12);
  EXPECT_NEAR(b[2], 0.3, 1e-12);
  const Eigen::VectorXd out = SupportWeights(tri, {0.5, -1.0});  // closest point (0.5, 0)
  EXPECT_NEAR(out[0], 0.5, 1e-12);
  EXPECT_NEAR(out[1], 0.5, 1e-12);
  EXPECT_NEAR(out[2], 0.0, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Jacobians and cost.

Eigen::VectorXd RandomPoint(const Nlp& nlp, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd x = nlp.InitialGuess();
  for (int i = 0; i < x.size(); ++i) x[i] += 0.05 * u(rng);
  return x;
}

class ZmpFootholdsJacobian : public ::testing::TestWithParam<std::string> {};

TEST_P(ZmpFootholdsJacobian, EveryConstraintAndTheCostMatchFiniteDifferences) {
  const Problem p = Resolved(LoadTask(GetParam()));
  const ZmpFootholdsFormulation f(p, 0.0);
  std::vector<std::string> names;
  for (const auto& c : f.nlp().constraints()) names.push_back(c->name());
  std::vector<std::string> expected = {"com_initial", "com_final", "zmp_support", "reachability"};
  if (f.model().plan.n_steps() > 0) expected.push_back("com_continuity");
  for (const auto& n : expected) {
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  }
  for (unsigned seed : {1u, 2u, 3u}) {
    const Eigen::VectorXd x = RandomPoint(f.nlp(), seed);
    for (const auto& m : CheckJacobian(f.nlp(), x, 1e-6)) {
      ADD_FAILURE() << m.constraint << " row " << m.row << " / " << m.variable << " col "
                    << m.col << ": analytic " << m.analytic << " numeric " << m.numeric;
    }
    for (const auto& m : CheckCostGradient(f.nlp(), x, 1e-6)) {
      ADD_FAILURE() << "cost / " << m.variable << " col " << m.col << ": analytic "
                    << m.analytic << " numeric " << m.numeric;
    }
  }
}

TEST_P(ZmpFootholdsJacobian, SparsityPatternIsTheSameAtEveryPoint) {
  const Problem p = Resolved(LoadTask(GetParam()));
  const ZmpFootholdsFormulation f(p, 0.0);
  std::vector<double> values(f.nlp().n_jacobian_nonzeros(), std::nan(""));
  for (unsigned seed : {5u, 6u}) {
    // Throws if a constraint emits a different number of entries than at Finalize().
    EXPECT_NO_THROW(f.nlp().JacobianValues(RandomPoint(f.nlp(), seed), values.data()));
    for (double v : values) EXPECT_TRUE(std::isfinite(v));
  }
}

TEST_P(ZmpFootholdsJacobian, CostIsTheIntegralOfTheSquaredAcceleration) {
  const Problem p = Resolved(LoadTask(GetParam()));
  const ZmpFootholdsFormulation f(p, 0.0);
  const Eigen::VectorXd x = RandomPoint(f.nlp(), 9);
  // Independent: Simpson's rule on the sampled CoM acceleration, phase by phase.
  double integral = 0;
  const FootholdsModel& m = f.model();
  for (int j = 0; j < m.n_phases(); ++j) {
    const double duration = m.plan.phases[j].duration;
    const int n = 1000;
    for (int k = 0; k <= n; ++k) {
      const double w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
      integral += w * duration / (3.0 * n) * m.Com(x, j, duration * k / n, 2).squaredNorm();
    }
  }
  EXPECT_NEAR(f.nlp().Objective(x), integral, 1e-9 * std::max(1.0, integral));
}

INSTANTIATE_TEST_SUITE_P(Tasks, ZmpFootholdsJacobian,
                         ::testing::Values("footholds_stance", "footholds_side",
                                           "footholds_forward"));

// ---------------------------------------------------------------------------------------------
// End to end: the four Table 3.1 tasks and an independent check of the ZMP.

/// Support polygon of the feet in contact, from the output only: counter-clockwise by angle
/// around the centroid (the stance feet of a walk are in convex position).
std::vector<Eigen::Vector2d> StancePolygon(const TrajectorySample& s) {
  std::vector<Eigen::Vector2d> pts;
  for (const auto& f : s.feet) {
    if (f.contact) pts.push_back(f.pos.head<2>());
  }
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& p : pts) c += p / pts.size();
  std::sort(pts.begin(), pts.end(), [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return std::atan2(a.y() - c.y(), a.x() - c.x()) < std::atan2(b.y() - c.y(), b.x() - c.x());
  });
  return pts;
}

double DistanceInside(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& q) {
  double best = 1e9;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d e = poly[(i + 1) % poly.size()] - poly[i];
    const Eigen::Vector2d w = q - poly[i];
    best = std::min(best, (e.x() * w.y() - e.y() * w.x()) / e.norm());
  }
  return best;
}

struct SolveCase {
  std::string name;
  int steps;
};

class ZmpFootholdsSolve : public ::testing::TestWithParam<SolveCase> {};

TEST_P(ZmpFootholdsSolve, ConvergesAndKeepsTheZmpInsideTheSupportPolygon) {
  Problem p = LoadTask(GetParam().name);
  // 12.5 ms: every ZMP constraint instant (T0/8, T_step/4 apart) is a sample.
  p.output.sample_dt = 0.0125;
  const PlanResult r = Plan(p);
  ASSERT_TRUE(r.summary.converged) << r.summary.status;
  EXPECT_TRUE(r.verify.passed) << (r.verify.failures.empty() ? "" : r.verify.failures[0]);
  const int n = GetParam().steps;
  EXPECT_EQ(r.summary.n_variables, 12 * (n + 1) + 2 * n);
  EXPECT_EQ(r.summary.formulation, "zmp_footholds");

  const double margin = p.zmp_footholds.margin;
  const double tol = 1e-4;  // Ipopt's constraint tolerance
  const double t0 = p.zmp_footholds.initial_stance_duration;
  const double ts = p.zmp_footholds.step_duration;
  double worst_instant = 1e9, worst_any = 1e9;
  int instants = 0;
  for (const TrajectorySample& s : r.trajectory.samples) {
    ASSERT_TRUE(s.has_zmp);
    // The ZMP column is the LIPM ZMP of the written CoM: r - h/g r''.
    const Eigen::Vector2d zmp = s.base_pos.head<2>() - 0.58 / 9.80665 * s.base_lin_acc.head<2>();
    EXPECT_LT((zmp - s.zmp).norm(), 1e-8) << "t = " << s.t;
    const std::vector<Eigen::Vector2d> poly = StancePolygon(s);
    ASSERT_GE(poly.size(), 3u) << "t = " << s.t;
    const double d = DistanceInside(poly, s.zmp);
    worst_any = std::min(worst_any, d);
    // Constraint instants: k T0/8 in the stance, T0 + (step + k/4) T_step in the steps.
    const double u = s.t < t0 - 1e-9 ? s.t / (t0 / 8) : (s.t - t0) / (ts / 4);
    if (std::abs(u - std::round(u)) < 1e-6) {
      ++instants;
      worst_instant = std::min(worst_instant, d);
      EXPECT_GE(d, margin - tol) << "t = " << s.t;
    }
  }
  EXPECT_EQ(instants, 8 + 4 * n + 1);
  // Between the instants the ZMP is not constrained; it stays well inside (measured: >= 7.6 cm
  // of the 8 cm margin on the four tasks, docs/formulation-zmp-footholds.md).
  EXPECT_GE(worst_any, 0.5 * margin);
  RecordProperty("zmp_min_distance_at_instants", std::to_string(worst_instant));
  RecordProperty("zmp_min_distance_anywhere", std::to_string(worst_any));

  // Goal reached, feet within the reachability disc at every sample (with 1 cm between the
  // 0.3 s instants), footholds of phases.csv on the ground.
  const TrajectorySample& last = r.trajectory.samples.back();
  EXPECT_LT((last.base_pos.head<2>() - p.goal.base.pos.head<2>()).norm(), 1e-4);
  for (const TrajectorySample& s : r.trajectory.samples) {
    for (int i = 0; i < 4; ++i) {
      if (!s.feet[i].contact) continue;
      const Eigen::Vector2d dev = s.feet[i].pos.head<2>() - s.base_pos.head<2>() -
                                  r.problem.robot.feet[i].nominal_B.head<2>();
      EXPECT_LE(dev.norm(), r.problem.zmp_footholds.reach_radius + 0.01) << "t = " << s.t;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(TableTasks, ZmpFootholdsSolve,
                         ::testing::Values(SolveCase{"footholds_stance", 0},
                                           SolveCase{"footholds_side", 4},
                                           SolveCase{"footholds_forward", 8},
                                           SolveCase{"footholds_backward", 8}),
                         [](const auto& info) { return info.param.name; });

TEST(ZmpFootholdsSolve, FootholdsMoveTowardTheGoal) {
  const PlanResult r = Plan(LoadTask("footholds_forward"));
  ASSERT_TRUE(r.summary.converged);
  // One solver run, listed as such in summary.json's `solves`.
  ASSERT_EQ(r.summary.solves.size(), 1u);
  EXPECT_EQ(r.summary.solves[0].stage, "solve");
  EXPECT_EQ(r.summary.solves[0].iterations, r.summary.iterations);
  EXPECT_EQ(r.summary.solves[0].n_jacobian_nonzeros, r.summary.n_jacobian_nonzeros);
  // Every foot ends nearer its nominal place around the goal than where it started.
  for (int i = 0; i < 4; ++i) {
    Eigen::Vector2d last = Eigen::Vector2d::Zero();
    for (const auto& ph : r.trajectory.phases) {
      if (ph.foot == i && ph.contact) last = ph.foothold.head<2>();
    }
    const Eigen::Vector2d target =
        r.problem.goal.base.pos.head<2>() + r.problem.robot.feet[i].nominal_B.head<2>();
    const Eigen::Vector2d start = r.problem.initial.feet[i].head<2>();
    EXPECT_LT((last - target).norm(), (start - target).norm()) << r.problem.robot.feet[i].name;
  }
}

// ---------------------------------------------------------------------------------------------
// Task block of the loader (formulation-specific keys) and CheckZmpFootholds.

const char* const kTask = "formulation: zmp_footholds\nrobot: hyq\n";

TEST(ZmpFootholdsLoader, DefaultsAreTheThesisSettings) {
  const Problem p = LoadYaml(kTask);
  const ZmpFootholdsConfig& c = p.zmp_footholds;
  EXPECT_DOUBLE_EQ(c.initial_stance_duration, 1.5);
  EXPECT_DOUBLE_EQ(c.step_duration, 0.7);
  EXPECT_DOUBLE_EQ(c.margin, 0.08);
  EXPECT_DOUBLE_EQ(c.dt_zmp, 0.2);
  EXPECT_DOUBLE_EQ(c.dt_reachability, 0.3);
  EXPECT_TRUE(c.walking_height_nominal);
  EXPECT_TRUE(c.reach_radius_nominal);
  EXPECT_EQ(c.step_sequence, (std::vector<std::string>{"LH", "LF", "RH", "RF"}));
  const Problem r = Resolved(p);
  EXPECT_DOUBLE_EQ(r.zmp_footholds.walking_height, 0.58);  // HyQ nominal height
  EXPECT_DOUBLE_EQ(r.zmp_footholds.reach_radius, 0.2);     // HyQ range of motion y
  EXPECT_DOUBLE_EQ(p.duration, 1.5);                       // goal at the start: no steps
}

TEST(ZmpFootholdsLoader, ReadsEveryKeyAndRoundTrips) {
  const Problem p = LoadYaml(std::string(kTask) +
                             "goal: {base: {pos: [1.0, 0, nominal]}}\n"
                             "zmp_footholds: {max_step_length: 0.3, max_body_shift: 0.05,\n"
                             "  initial_stance_duration: 1.0, step_duration: 0.5, margin: 0.05,\n"
                             "  dt_zmp: 0.1, dt_reachability: 0.2, reach_radius: 0.18,\n"
                             "  walking_height: 0.55, swing_height: 0.06,\n"
                             "  step_sequence: [lf, RH, RF, LH]}\n");
  const ZmpFootholdsConfig& c = p.zmp_footholds;
  EXPECT_DOUBLE_EQ(c.max_step_length, 0.3);
  EXPECT_DOUBLE_EQ(c.max_body_shift, 0.05);
  EXPECT_DOUBLE_EQ(c.initial_stance_duration, 1.0);
  EXPECT_DOUBLE_EQ(c.step_duration, 0.5);
  EXPECT_DOUBLE_EQ(c.margin, 0.05);
  EXPECT_DOUBLE_EQ(c.dt_zmp, 0.1);
  EXPECT_DOUBLE_EQ(c.dt_reachability, 0.2);
  EXPECT_FALSE(c.reach_radius_nominal);
  EXPECT_DOUBLE_EQ(c.reach_radius, 0.18);
  EXPECT_FALSE(c.walking_height_nominal);
  EXPECT_DOUBLE_EQ(c.walking_height, 0.55);
  EXPECT_DOUBLE_EQ(c.swing_height, 0.06);
  EXPECT_EQ(c.step_sequence, (std::vector<std::string>{"LF", "RH", "RF", "LH"}));
  EXPECT_NEAR(p.duration, 1.0 + 4 * 4 * 0.5, 1e-12);  // ceil(1.0 / 0.3) = 4 cycles

  const Problem q = LoadProblemFromString(ProblemToYaml(p), "resolved.yaml", "", {});
  EXPECT_EQ(ProblemToYaml(q), ProblemToYaml(p));
  EXPECT_DOUBLE_EQ(q.zmp_footholds.reach_radius, 0.18);
  EXPECT_EQ(q.zmp_footholds.step_sequence, c.step_sequence);
}

struct BadKey {
  std::string yaml;   // the zmp_footholds block
  std::string key;    // expected key path
  std::string words;  // expected in the message
  int line, column;
};

class ZmpFootholdsBadInput : public ::testing::TestWithParam<BadKey> {};

TEST_P(ZmpFootholdsBadInput, IsAnInputErrorWithItsLocation) {
  const BadKey& c = GetParam();
  try {
    LoadYaml(std::string(kTask) + c.yaml);
    FAIL() << "no error for " << c.yaml;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "test.yaml");
    EXPECT_EQ(e.key(), c.key);
    EXPECT_NE(e.message().find(c.words), std::string::npos) << e.message();
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_EQ(e.column(), c.column) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Keys, ZmpFootholdsBadInput,
    ::testing::Values(
        BadKey{"zmp_footholds:\n  margin: -0.1\n", "zmp_footholds.margin", ">= 0", 4, 11},
        BadKey{"zmp_footholds:\n  step_duration: 0\n", "zmp_footholds.step_duration", "> 0", 4,
               18},
        BadKey{"zmp_footholds:\n  dt_zmp: fast\n", "zmp_footholds.dt_zmp", "number", 4, 11},
        BadKey{"zmp_footholds:\n  walking_height: high\n", "zmp_footholds.walking_height",
               "'nominal'", 4, 19},
        BadKey{"zmp_footholds:\n  reach_radius: -1\n", "zmp_footholds.reach_radius", "> 0", 4,
               17},
        BadKey{"zmp_footholds:\n  max_step_lenght: 0.3\n", "zmp_footholds.max_step_lenght",
               "did you mean 'max_step_length'", 4, 3},
        BadKey{"zmp_footholds:\n  step_sequence: [LH, XX]\n", "zmp_footholds.step_sequence[1]",
               "XX", 4, 23},
        BadKey{"zmp_footholds:\n  step_sequence: [LH, LH]\n", "zmp_footholds.step_sequence[1]",
               "twice", 4, 23},
        BadKey{"zmp_footholds:\n  step_sequence: LH\n", "zmp_footholds.step_sequence",
               "list of foot names", 4, 18}));

TEST(ZmpFootholdsLoader, BlockIsRejectedForAnotherFormulation) {
  try {
    LoadYaml("robot: hyq\nzmp_footholds: {margin: 0.05}\n");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "zmp_footholds");
    EXPECT_NE(e.message().find("srbd_phase"), std::string::npos) << e.message();
    EXPECT_EQ(e.line(), 2);
  }
}

TEST(ZmpFootholdsCheck, RejectsTasksTheFormulationCannotPlan) {
  const struct {
    std::string yaml;
    std::string key;
  } cases[] = {
      {"formulation: zmp_footholds\nrobot: hyq\nterrain: stairs\n", "terrain"},
      {"formulation: zmp_footholds\nrobot: biped\nzmp_footholds: {step_sequence: [L, R]}\n",
       "robot"},
      {"formulation: zmp_footholds\nrobot: biped\n", "zmp_footholds.step_sequence"},
      {"formulation: zmp_footholds\nrobot: hyq\ngoal: {base: {pos: [0.3, 0, nominal], "
       "rpy: [0, 0, 0.5]}}\n",
       "goal.base.rpy"},
      {"formulation: zmp_footholds\nrobot: hyq\ninitial: {base: {pos: [0, 0, 0.7]}}\n",
       "initial.base.pos"},
      {"formulation: zmp_footholds\nrobot: hyq\ninitial: {base: {lin_vel: [0, 0, 0.1]}}\n",
       "initial.base.lin_vel"},
  };
  for (const auto& c : cases) {
    const Problem p = LoadYaml(c.yaml);
    try {
      CheckPlannable(p);
      ADD_FAILURE() << "accepted: " << c.yaml;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), c.key) << c.yaml << ": " << e.what();
    }
  }
  // Explicit base z equal to the walking height and a free goal yaw are fine.
  EXPECT_NO_THROW(CheckPlannable(LoadYaml(
      "formulation: zmp_footholds\nrobot: hyq\ninitial: {base: {pos: [0, 0, 0.58]}}\n"
      "goal: {base: {pos: [0.3, 0, nominal], rpy: [0, 0, 0.2]}, free: [z, yaw]}\n")));
}

// ---------------------------------------------------------------------------------------------
// Output: zmp columns after the contract columns, read back.

TEST(ZmpFootholdsOutput, ZmpColumnsAreWrittenLastAndReadBack) {
  EXPECT_EQ(TrajectoryColumns({"A"}, true, true).back(), "zmp_y");
  EXPECT_EQ(TrajectoryColumns({"A"}, true, false), TrajectoryColumns({"A"}, true));
  Trajectory traj;
  traj.foot_names = {"A"};
  for (int k = 0; k < 3; ++k) {
    TrajectorySample s;
    s.t = 0.1 * k;
    s.feet.resize(1);
    s.has_cop = s.has_zmp = true;
    s.cop = Eigen::Vector2d(0.1, k);
    s.zmp = Eigen::Vector2d(-0.25, 0.5 * k);
    traj.samples.push_back(s);
  }
  const std::string csv = TrajectoryToCsv(traj);
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_NE(header.find(",cop_x,cop_y,zmp_x,zmp_y"), std::string::npos) << header;
  const Trajectory back = ParseTrajectoryCsv(csv, "t.csv");
  ASSERT_EQ(back.samples.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(back.samples[k].has_zmp);
    EXPECT_EQ(back.samples[k].zmp, traj.samples[k].zmp);
    EXPECT_EQ(back.samples[k].cop, traj.samples[k].cop);
  }
  traj.samples[0].has_zmp = false;  // formulations without a ZMP: no columns
  EXPECT_EQ(TrajectoryToCsv(traj).find("zmp_x"), std::string::npos);
}

}  // namespace
}  // namespace towr
