// Jacobians of every srbd_phase constraint x robot x terrain against central differences,
// including the phase-duration columns, and the fixed sparsity pattern.
#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "formulations/srbd_phase/srbd_phase.h"
#include "nlp/jacobian_check.h"
#include "test_problems.h"

namespace towr {
namespace {

struct Case {
  std::string robot;
  TerrainType terrain;
  bool timing;
};

std::string CaseName(const ::testing::TestParamInfo<Case>& info) {
  return info.param.robot + "_" + TerrainTypeName(info.param.terrain) +
         (info.param.timing ? "_timing" : "_fixed");
}

/// A random point near the initial guess, inside the variable bounds.
Eigen::VectorXd RandomPoint(const Nlp& nlp, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd x = nlp.InitialGuess(), lo, hi;
  nlp.VariableBounds(lo, hi);
  for (int i = 0; i < x.size(); ++i) {
    if (lo[i] == hi[i]) continue;
    x[i] += 0.05 * u(rng) * std::max(1.0, std::abs(x[i]) * 0.1);
    x[i] = std::clamp(x[i], lo[i] + 1e-3 * (hi[i] - lo[i]), hi[i] - 1e-3 * (hi[i] - lo[i]));
  }
  return x;
}

/// Every optional constraint set on, so all of them are checked, including the rows the
/// planner's check rounds add (extra range-of-motion instants, banded dynamics rows, extra
/// clearance points on foot 0's first swing, pieces 1 and 2 after its first stance).
SrbdPhaseFormulation::Options AllConstraints() {
  SrbdPhaseFormulation::Options o;
  o.swing_clearance = o.swing_shape = o.swing_ends = true;
  o.swing_envelope = SrbdPhaseFormulation::SwingEnvelope::kDilated;
  o.extra_range_of_motion = {{0.37, 0}, {1.13, 0}};
  o.extra_dynamics = {0.0125, 0.8125, 1.5875};
  o.extra_clearance = {{0, 1, 0.37}, {0, 2, 0.81}};
  return o;
}

/// The constraints write the NLP's fixed pattern at x (the pattern is computed once, at the
/// initial guess, and must hold at every iterate).
void ExpectPatternAt(const Nlp& nlp, const Eigen::VectorXd& x) {
  JacobianWriter w(JacobianWriter::Mode::kStructure);
  for (size_t i = 0; i < nlp.constraints().size(); ++i) {
    w.set_row_offset(nlp.constraint_offset(static_cast<int>(i)));
    nlp.constraints()[i]->Jacobian(x, w);
  }
  EXPECT_EQ(w.rows(), nlp.pattern_rows());
  EXPECT_EQ(w.cols(), nlp.pattern_cols());
}

/// The analytic Jacobian matches central differences at x (CheckJacobian, tolerance 1e-6);
/// each mismatch is a failure, prefixed with `what`.
void ExpectJacobianMatches(const Nlp& nlp, const Eigen::VectorXd& x, const std::string& what = "") {
  for (const auto& m : CheckJacobian(nlp, x, 1e-6))
    ADD_FAILURE() << what << m.constraint << " row " << m.row << " / " << m.variable << " col "
                  << m.col << ": analytic " << m.analytic << " numeric " << m.numeric
                  << " error " << m.error;
}

class SrbdJacobianTest : public ::testing::TestWithParam<Case> {};

/// A 1.6 s task of the case's robot walking (hopping) 1.2 m, two steps per foot.
struct TaskSetup {
  explicit TaskSetup(const Case& c)
      : problem(testing::TestProblem(c.robot, c.terrain, 1.6, 1.2,
                                     c.robot == "monoped" ? "hop" : "walk", 2, c.timing)),
        terrain(MakeTerrain(problem.terrain)),
        formulation(std::make_unique<SrbdPhaseFormulation>(problem, *terrain, problem.gait.phases,
                                                           AllConstraints())) {}
  Problem problem;
  std::unique_ptr<Terrain> terrain;
  std::unique_ptr<SrbdPhaseFormulation> formulation;
};

TEST(SrbdJacobianCoverage, AllOptionalConstraintSetsAreChecked) {
  TaskSetup setup({"biped", TerrainType::kFlat, true});
  std::vector<std::string> names;
  for (const auto& c : setup.formulation->nlp().constraints()) names.push_back(c->name());
  for (const char* n : {"dynamics", "base_acceleration_continuity", "range_of_motion", "terrain",
                        "swing_clearance", "swing_ends", "force", "swing", "phase_durations",
                        "swing_range_of_motion", "dynamics_between"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
}

TEST_P(SrbdJacobianTest, MatchesFiniteDifferences) {
  TaskSetup setup(GetParam());
  SrbdPhaseFormulation& f = *setup.formulation;
  for (unsigned seed : {1u, 2u}) {
    ExpectJacobianMatches(f.nlp(), RandomPoint(f.nlp(), seed));
  }
}

TEST_P(SrbdJacobianTest, PatternIdenticalAtTwoPoints) {
  TaskSetup setup(GetParam());
  SrbdPhaseFormulation& f = *setup.formulation;
  for (unsigned seed : {3u, 4u}) {
    ExpectPatternAt(f.nlp(), RandomPoint(f.nlp(), seed));
  }
}

TEST_P(SrbdJacobianTest, EveryRowIsWritten) {
  TaskSetup setup(GetParam());
  SrbdPhaseFormulation& f = *setup.formulation;
  Eigen::VectorXd g = Eigen::VectorXd::Constant(f.nlp().n_constraints(), NAN);
  f.nlp().Constraints(RandomPoint(f.nlp(), 5), g);
  for (int i = 0; i < g.size(); ++i) EXPECT_TRUE(std::isfinite(g[i])) << "row " << i;
  Eigen::VectorXd lo, hi;
  f.nlp().ConstraintBounds(lo, hi);
  for (int i = 0; i < lo.size(); ++i) EXPECT_LE(lo[i], hi[i]) << "row " << i;
}

std::vector<Case> AllCases() {
  std::vector<Case> cases;
  for (const std::string robot : {"monoped", "biped", "hyq"})
    for (TerrainType t : {TerrainType::kFlat, TerrainType::kBlock, TerrainType::kStairs,
                          TerrainType::kGap, TerrainType::kSlope, TerrainType::kChimney,
                          TerrainType::kChimneyLR})
      for (bool timing : {false, true}) cases.push_back({robot, t, timing});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(AllConstraints, SrbdJacobianTest, ::testing::ValuesIn(AllCases()),
                         CaseName);

/// The swing rows against the slope-limited envelope of the planner's stage 2 (the cases
/// above use the dilated one): stairs and the chimney, whose walls are no steeper than the
/// limit and so are the envelope themselves.
TEST(SrbdJacobianSlopeLimitedEnvelope, MatchesFiniteDifferences) {
  for (TerrainType t : {TerrainType::kStairs, TerrainType::kChimney}) {
    const Problem problem = testing::TestProblem("monoped", t, 1.6, 1.2, "hop", 2, true);
    const auto terrain = MakeTerrain(problem.terrain);
    SrbdPhaseFormulation::Options o = AllConstraints();
    o.swing_envelope = SrbdPhaseFormulation::SwingEnvelope::kSlopeLimited;
    o.swing_envelope_slope = 5.0;
    SrbdPhaseFormulation f(problem, *terrain, problem.gait.phases, o);
    ExpectJacobianMatches(f.nlp(), RandomPoint(f.nlp(), 6), TerrainTypeName(t) + ": ");
  }
}

/// The swing rows of flat ground (swing_clearance_hull: the swing pieces' inner Bezier
/// control points), with extra sampled clearance points beside them, on every robot and
/// terrain (the terrain's gradient enters where it is not flat), fixed and optimized timing.
class SrbdJacobianSwingHull : public ::testing::TestWithParam<Case> {};

TEST_P(SrbdJacobianSwingHull, MatchesFiniteDifferencesAndKeepsItsPattern) {
  const Case& c = GetParam();
  const Problem problem = testing::TestProblem(c.robot, c.terrain, 1.6, 1.2,
                                               c.robot == "monoped" ? "hop" : "walk", 2,
                                               c.timing);
  const auto terrain = MakeTerrain(problem.terrain);
  SrbdPhaseFormulation::Options o = AllConstraints();
  o.swing_clearance_hull = true;
  SrbdPhaseFormulation f(problem, *terrain, problem.gait.phases, o);
  std::vector<std::string> names;
  for (const auto& set : f.nlp().constraints()) names.push_back(set->name());
  EXPECT_NE(std::find(names.begin(), names.end(), "swing_clearance_hull"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "swing_clearance"), names.end());
  ExpectJacobianMatches(f.nlp(), RandomPoint(f.nlp(), 7));
  ExpectPatternAt(f.nlp(), RandomPoint(f.nlp(), 8));
}

INSTANTIATE_TEST_SUITE_P(AllConstraints, SrbdJacobianSwingHull, ::testing::ValuesIn(AllCases()),
                         CaseName);

/// The planner's stage 2 and check rounds are built on the stage-1 plan's timing
/// (`Schedule(x)`): the same variables, each switch time's window centred on its value at x,
/// so x is a point of the new NLP that describes the same motion, and the new pattern holds
/// the Jacobian there.
TEST(SrbdReschedule, MovedTimingIsTheCentreOfTheNewWindow) {
  const Problem problem = testing::TestProblem("hyq", TerrainType::kBlock, 1.6, 1.2, "walk", 2,
                                               true);
  const auto terrain = MakeTerrain(problem.terrain);
  SrbdPhaseFormulation a(problem, *terrain, problem.gait.phases, AllConstraints());
  Eigen::VectorXd x = RandomPoint(a.nlp(), 8), lo_a, hi_a;
  a.nlp().VariableBounds(lo_a, hi_a);
  // Every switch time moves 0.12 s later, or half way to its upper bound if that is nearer
  // (a time on its bound can sit on an instant of the rows, where the spline is C1 only).
  constexpr double kShift = 0.12;
  std::vector<int> timing;
  for (const VariableSet& v : a.nlp().variables())
    if (v.name.rfind("switch_times_", 0) == 0)
      for (int k = 0; k < v.size(); ++k) timing.push_back(v.offset + k);
  ASSERT_FALSE(timing.empty());
  for (int i : timing) x[i] += std::min(kShift, 0.5 * (hi_a[i] - x[i]));

  SrbdPhaseFormulation b(problem, *terrain, a.Schedule(x), AllConstraints());
  ASSERT_EQ(b.nlp().n_variables(), a.nlp().n_variables());
  Eigen::VectorXd lo_b, hi_b;
  b.nlp().VariableBounds(lo_b, hi_b);
  const double window = problem.gait.switch_time_window;
  int moved = 0;
  for (int i : timing) {
    EXPECT_LE(lo_b[i], x[i] + 1e-12);
    EXPECT_GE(hi_b[i], x[i] - 1e-12);
    EXPECT_GE(lo_b[i], x[i] - window - 1e-12);
    EXPECT_LE(hi_b[i], x[i] + window + 1e-12);
    if (hi_b[i] > hi_a[i] + 0.5 * kShift) ++moved;  // the window moved with the time
  }
  EXPECT_GT(moved, 0);
  // The other variables keep their bounds.
  for (int i = 0; i < x.size(); ++i) {
    if (std::find(timing.begin(), timing.end(), i) != timing.end()) continue;
    EXPECT_EQ(lo_b[i], lo_a[i]) << i;
    EXPECT_EQ(hi_b[i], hi_a[i]) << i;
  }
  // The same point is the same motion.
  const Trajectory ta = a.Sample(x, 0.01), tb = b.Sample(x, 0.01);
  ASSERT_EQ(ta.samples.size(), tb.samples.size());
  for (size_t k = 0; k < ta.samples.size(); ++k) {
    EXPECT_LT((ta.samples[k].base_pos - tb.samples[k].base_pos).norm(), 1e-12) << k;
    for (size_t f = 0; f < ta.samples[k].feet.size(); ++f) {
      EXPECT_LT((ta.samples[k].feet[f].pos - tb.samples[k].feet[f].pos).norm(), 1e-12);
      EXPECT_LT((ta.samples[k].feet[f].force - tb.samples[k].feet[f].force).norm(), 1e-9);
      EXPECT_EQ(ta.samples[k].feet[f].contact, tb.samples[k].feet[f].contact);
    }
  }
  // The new pattern is the one at x, and the Jacobian there matches finite differences.
  ExpectPatternAt(b.nlp(), x);
  // Near x, not at it: b's swing samples sit on the knots of x's swings, where the spline is
  // only C1 and central differences straddle a jump of the second derivative.
  Eigen::VectorXd near = x;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1e-3, 1e-3);
  for (int i = 0; i < near.size(); ++i)
    if (lo_b[i] < hi_b[i]) near[i] = std::clamp(near[i] + u(rng), lo_b[i], hi_b[i]);
  ExpectJacobianMatches(b.nlp(), near);
}

/// Options::switch_time_window (the planner's later stages: LaterSwitchTimeWindow) narrows
/// every switch time's window about the same schedule time, and with it the phases a row's
/// instant can fall in: fewer Jacobian entries, the same rows and variables, the pattern
/// held and the derivatives right inside the narrower bounds.
TEST(SrbdReschedule, NarrowerWindowNarrowsTheSwitchTimesAndThePattern) {
  const Problem problem = testing::TestProblem("hyq", TerrainType::kBlock, 1.6, 1.2, "walk", 2,
                                               true);
  const auto terrain = MakeTerrain(problem.terrain);
  const double window = 0.5 * problem.gait.switch_time_window;
  SrbdPhaseFormulation::Options half = AllConstraints();
  half.switch_time_window = window;
  SrbdPhaseFormulation a(problem, *terrain, problem.gait.phases, AllConstraints());
  SrbdPhaseFormulation b(problem, *terrain, problem.gait.phases, half);
  ASSERT_EQ(b.nlp().n_variables(), a.nlp().n_variables());
  ASSERT_EQ(b.nlp().n_constraints(), a.nlp().n_constraints());
  EXPECT_LT(b.nlp().n_jacobian_nonzeros(), a.nlp().n_jacobian_nonzeros());
  Eigen::VectorXd lo_a, hi_a, lo_b, hi_b;
  a.nlp().VariableBounds(lo_a, hi_a);
  b.nlp().VariableBounds(lo_b, hi_b);
  const Eigen::VectorXd x0 = a.nlp().InitialGuess();
  int timing = 0, narrower = 0;
  for (const VariableSet& v : a.nlp().variables()) {
    const bool is_timing = v.name.rfind("switch_times_", 0) == 0;
    for (int k = 0; k < v.size(); ++k) {
      const int i = v.offset + k;
      if (!is_timing) {
        EXPECT_EQ(lo_b[i], lo_a[i]) << v.name;
        EXPECT_EQ(hi_b[i], hi_a[i]) << v.name;
        continue;
      }
      ++timing;
      // The duration bounds cut both windows alike, so the narrow one is the wide one cut at
      // x0 -+ window.
      EXPECT_NEAR(lo_b[i], std::max(lo_a[i], x0[i] - window), 1e-12) << v.name << " " << k;
      EXPECT_NEAR(hi_b[i], std::min(hi_a[i], x0[i] + window), 1e-12) << v.name << " " << k;
      EXPECT_LE(lo_b[i], x0[i]);
      EXPECT_GE(hi_b[i], x0[i]);
      if (hi_b[i] - lo_b[i] < hi_a[i] - lo_a[i] - 1e-9) ++narrower;
    }
  }
  ASSERT_GT(timing, 0);
  EXPECT_EQ(narrower, timing);
  const Eigen::VectorXd x = RandomPoint(b.nlp(), 12);
  ExpectPatternAt(b.nlp(), x);
  ExpectJacobianMatches(b.nlp(), x);
}

/// The checker itself must catch a wrong Jacobian.
class WrongConstraint : public ConstraintSet {
 public:
  WrongConstraint() : ConstraintSet("wrong", 1) {}
  void Bounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override {
    lo.setZero();
    hi.setZero();
  }
  void Evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    g[0] = x[0] * x[0] + 3 * x[1];
  }
  void Jacobian(const Eigen::VectorXd& x, JacobianWriter& jac) const override {
    jac.Add(0, 0, x[0]);  // wrong: should be 2 x0
    jac.Add(0, 1, 3.0);
  }
};

TEST(JacobianChecker, CatchesAWrongJacobian) {
  Nlp nlp;
  VariableSet v;
  v.name = "v";
  v.initial = Eigen::Vector2d(1.5, -0.5);
  v.lower = Eigen::Vector2d::Constant(-10);
  v.upper = Eigen::Vector2d::Constant(10);
  nlp.AddVariables(v);
  nlp.AddConstraint(std::make_unique<WrongConstraint>());
  nlp.Finalize();
  const auto bad = CheckJacobian(nlp, nlp.InitialGuess());
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_EQ(bad[0].constraint, "wrong");
  EXPECT_EQ(bad[0].variable, "v");
  EXPECT_EQ(bad[0].col, 0);
  EXPECT_NEAR(bad[0].analytic, 1.5, 1e-12);
  EXPECT_NEAR(bad[0].numeric, 3.0, 1e-6);
}

}  // namespace
}  // namespace towr
