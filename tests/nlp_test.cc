// The NLP container and the Ipopt adapter.
#include <gtest/gtest.h>
#include <unistd.h>
#if defined(__GLIBC__)
#include <malloc.h>
#if __GLIBC_PREREQ(2, 33) && !defined(__SANITIZE_ADDRESS__)
#define TOWR_TEST_GLIBC_HEAP 1  // mallinfo2, and glibc's own allocator
#endif
#endif

#include <algorithm>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <vector>

#include "nlp/nlp.h"
#include "nlp/solver.h"

namespace towr {
namespace {

/// g(x) = 2 x0 + x1 - x0^3 / 10; the x0 derivative is emitted either as one entry or split into
/// two duplicate entries.
class CubicConstraint : public ConstraintSet {
 public:
  explicit CubicConstraint(bool split) : ConstraintSet("cubic", 1), split_(split) {}
  void Bounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override {
    lo[0] = hi[0] = 2.0;
  }
  void Evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    g[0] = 2 * x[0] + x[1] - x[0] * x[0] * x[0] / 10;
  }
  void Jacobian(const Eigen::VectorXd& x, JacobianWriter& jac) const override {
    const double d0 = 2 - 0.3 * x[0] * x[0];
    if (split_) {
      jac.Add(0, 0, 0.5 * d0);
      jac.Add(0, 1, 1.0);
      jac.Add(0, 0, 0.5 * d0);  // duplicate: must be added to the first
    } else {
      jac.Add(0, 0, d0);
      jac.Add(0, 1, 1.0);
    }
  }

 private:
  bool split_;
};

std::vector<double> SolveAndRecord(bool split, SolverResult& r) {
  Nlp nlp;
  VariableSet v;
  v.name = "v";
  v.initial = Eigen::Vector2d(-2, 0);
  v.lower = Eigen::Vector2d(-10, 0);  // x1 fixed at 0
  v.upper = Eigen::Vector2d(10, 0);
  nlp.AddVariables(v);
  nlp.AddConstraint(std::make_unique<CubicConstraint>(split));
  nlp.Finalize();
  std::vector<double> violation;
  SolverOptions opt;
  opt.max_iter = 50;
  r = SolveNlp(nlp, opt, [&](const IterationInfo& info) {
    violation.push_back(info.constraint_violation);
  });
  return violation;
}

TEST(Nlp, DuplicateJacobianEntriesAreSummedBySolver) {
  SolverResult merged, split;
  const std::vector<double> a = SolveAndRecord(false, merged);
  const std::vector<double> b = SolveAndRecord(true, split);
  EXPECT_TRUE(merged.converged) << merged.status;
  EXPECT_TRUE(split.converged) << split.status;
  // Same derivative, so the same iterates: Ipopt must add the duplicate entries.
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) EXPECT_NEAR(a[k], b[k], 1e-12 * (1 + a[k])) << k;
  EXPECT_NEAR(split.x[0], merged.x[0], 1e-9);
}

// Once a solve has run, a block larger than glibc's largest mmap threshold (32 MB) comes from
// the heap, not from a new mapping: MUMPS allocates such a workspace at every factorization,
// and fresh mappings cost a page fault and a zeroed page for every page it touches
// (KeepFreedMemoryForReuse in lib/nlp/solver_ipopt.cc). Not under AddressSanitizer, which
// replaces glibc's allocator.
TEST(Nlp, AfterASolveLargeBlocksComeFromTheHeapNotFromNewMappings) {
#if defined(TOWR_TEST_GLIBC_HEAP)
  SolverResult r;
  SolveAndRecord(false, r);
  ASSERT_TRUE(r.converged) << r.status;
  constexpr size_t kBytes = size_t{64} << 20;
  const size_t mapped_before = mallinfo2().hblkhd;
  char* volatile block = static_cast<char*>(std::malloc(kBytes));
  ASSERT_NE(block, nullptr);
  block[0] = 1;
  block[kBytes - 1] = 1;
  const size_t mapped = mallinfo2().hblkhd;
  std::free(block);
  EXPECT_EQ(mapped, mapped_before) << "a 64 MB block was mapped with mmap";
#else
  GTEST_SKIP() << "glibc's allocator only";
#endif
}

/// x0 + x1 = 1 and 0.5 <= x0^2 + x1^2 <= 4 (one row each).
class DiskLineConstraint : public ConstraintSet {
 public:
  DiskLineConstraint() : ConstraintSet("disk_line", 2) {}
  void Bounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override {
    lo[0] = hi[0] = 1.0;
    lo[1] = 0.5;
    hi[1] = 4.0;
  }
  void Evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    g[0] = x[0] + x[1];
    g[1] = x[0] * x[0] + x[1] * x[1];
  }
  void Jacobian(const Eigen::VectorXd& x, JacobianWriter& jac) const override {
    jac.Add(0, 0, 1.0);
    jac.Add(0, 1, 1.0);
    jac.Add(1, 0, 2 * x[0]);
    jac.Add(1, 1, 2 * x[1]);
  }
};

class SquareCost : public CostTerm {
 public:
  SquareCost() : CostTerm("square") {}
  double Value(const Eigen::VectorXd& x) const override { return x.squaredNorm(); }
  void AddGradient(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> grad) const override {
    grad += 2 * x;
  }
};

SolverResult SolveDiskLine(int feasible_iterations, bool with_cost, Nlp& nlp,
                           int give_up_iteration = 0, double give_up_violation = 0,
                           std::vector<double>* violations = nullptr,
                           double give_up_cpu_time = 0) {
  VariableSet v;
  v.name = "v";
  v.initial = Eigen::Vector2d(3, 2);  // outside the disk, off the line
  v.lower = Eigen::Vector2d(-10, -10);
  v.upper = Eigen::Vector2d(10, 10);
  nlp.AddVariables(v);
  nlp.AddConstraint(std::make_unique<DiskLineConstraint>());
  if (with_cost) nlp.AddCost(std::make_unique<SquareCost>());
  nlp.Finalize();
  SolverOptions opt;
  opt.max_iter = 100;
  opt.feasible_iterations = feasible_iterations;
  opt.give_up_iteration = give_up_iteration;
  opt.give_up_violation = give_up_violation;
  opt.give_up_cpu_time = give_up_cpu_time;
  ProgressCallback record;
  if (violations)
    record = [violations](const IterationInfo& i) {
      violations->push_back(i.constraint_violation);
    };
  else if (give_up_cpu_time > 0)
    // At least one tick of the CPU clock passes before the rule is checked (it is checked
    // after the progress callback), however fast the machine.
    record = [](const IterationInfo&) {
      const std::clock_t start = std::clock();
      while (std::clock() == start) {
      }
    };
  return SolveNlp(nlp, opt, record);
}

// A feasibility problem (no costs) with feasible_iterations = 1 ends at its first feasible
// iterate, before Ipopt's own convergence; with a cost the option changes nothing.
TEST(Nlp, FeasibilityProblemEndsAfterFeasibleIterations) {
  Nlp plain_nlp, stop_nlp;
  const SolverResult plain = SolveDiskLine(0, false, plain_nlp);
  const SolverResult stop = SolveDiskLine(1, false, stop_nlp);
  EXPECT_EQ(plain.status, "Solve_Succeeded");
  EXPECT_EQ(stop.status, "Solved_To_Acceptable_Level");
  EXPECT_TRUE(stop.converged);
  EXPECT_LE(stop.max_violation, 1e-4);
  EXPECT_LT(stop.iterations, plain.iterations);
  EXPECT_NEAR(stop.x[0] + stop.x[1], 1.0, 1e-4);
  EXPECT_LE(stop.x.squaredNorm(), 4.0 + 1e-4);
  EXPECT_GE(stop.x.squaredNorm(), 0.5 - 1e-4);

  Nlp cost_nlp, cost_stop_nlp;
  const SolverResult cost = SolveDiskLine(0, true, cost_nlp);
  const SolverResult cost_stop = SolveDiskLine(1, true, cost_stop_nlp);
  EXPECT_EQ(cost_stop.status, "Solve_Succeeded");
  EXPECT_EQ(cost_stop.iterations, cost.iterations);
  EXPECT_NEAR((cost_stop.x - cost.x).norm(), 0.0, 1e-12);
  EXPECT_NEAR(cost.x.squaredNorm(), 0.5, 1e-3);  // the point of the line nearest the origin
}

// give_up_iteration ends a solve whose violation (the progress column) has not once come
// down to give_up_violation by then; a solve that got there earlier, or is still short of
// that iteration, is not touched.
TEST(Nlp, SolveGivesUpWhenNotFeasibleByTheGivenIteration) {
  Nlp plain_nlp, late_nlp, kept_nlp, cut_nlp;
  std::vector<double> v;  // the plain solve's violation per iteration (0, 1, ...)
  const SolverResult plain = SolveDiskLine(0, false, plain_nlp, 0, 0, &v);
  ASSERT_TRUE(plain.converged);
  ASSERT_GT(plain.iterations, 4);
  ASSERT_EQ(v.size(), static_cast<size_t>(plain.iterations + 1));
  // The rule's iteration is after convergence: nothing changes.
  const SolverResult late = SolveDiskLine(0, false, late_nlp, plain.iterations + 5, 0.0);
  EXPECT_EQ(late.status, plain.status);
  EXPECT_EQ(late.iterations, plain.iterations);
  // The least value so far counts, not the one at the rule's iteration: this solve's
  // violation rises again at iteration 2, and with the rule at 2 and the threshold at
  // iteration 1's value it is not given up.
  ASSERT_GT(v[2], v[1]);
  ASSERT_LT(v[1], v[0]);
  const SolverResult kept = SolveDiskLine(0, false, kept_nlp, 2, v[1]);
  EXPECT_EQ(kept.status, plain.status);
  EXPECT_EQ(kept.iterations, plain.iterations);
  // Never down to a threshold below every value up to iteration 4: given up there.
  const double below = 0.5 * *std::min_element(v.begin(), v.begin() + 5);
  const SolverResult cut = SolveDiskLine(0, false, cut_nlp, 4, below);
  EXPECT_EQ(cut.status, kStatusGivenUp);
  EXPECT_FALSE(cut.converged);
  EXPECT_EQ(cut.iterations, 4);
}

// give_up_cpu_time applies the same rule once the solve has used that much CPU time: with a
// time every iteration exceeds, a solve whose violation never came down to the threshold
// ends at its first iteration; one that got there (the threshold at the starting point's
// violation) is not touched, and neither is one that never gets there but converges long
// before the time (1000 s).
TEST(Nlp, SolveGivesUpWhenNotFeasibleWithinTheGivenCpuTime) {
  Nlp plain_nlp, cut_nlp, kept_nlp, early_nlp;
  std::vector<double> v;
  const SolverResult plain = SolveDiskLine(0, false, plain_nlp, 0, 0, &v);
  ASSERT_TRUE(plain.converged);
  ASSERT_GT(plain.iterations, 1);
  ASSERT_GT(v[0], 0.0);
  const SolverResult cut = SolveDiskLine(0, false, cut_nlp, 0, 0.5 * v[0], nullptr, 1e-12);
  EXPECT_EQ(cut.status, kStatusGivenUp);
  EXPECT_FALSE(cut.converged);
  EXPECT_EQ(cut.iterations, 0);
  const SolverResult kept = SolveDiskLine(0, false, kept_nlp, 0, v[0], nullptr, 1e-12);
  EXPECT_EQ(kept.status, plain.status);
  EXPECT_EQ(kept.iterations, plain.iterations);
  const SolverResult early = SolveDiskLine(0, false, early_nlp, 0, 0.0, nullptr, 1e3);
  EXPECT_EQ(early.status, plain.status);
  EXPECT_EQ(early.iterations, plain.iterations);
}

TEST(Nlp, OptionsComeFromTheProblemNotFromAStrayIpoptOpt) {
  // Ipopt reads ./ipopt.opt unless told otherwise; a file there must not change the solve.
  namespace fs = std::filesystem;
  const fs::path here = fs::current_path();
  const fs::path dir = fs::temp_directory_path() / ("towr_nlp_opt_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "ipopt.opt") << "max_iter 0\n";
  std::ofstream(dir / "experiment.opt") << "max_iter 0\n";
  fs::current_path(dir);
  SolverResult r;
  SolveAndRecord(false, r);
  EXPECT_TRUE(r.converged) << r.status;
  EXPECT_GT(r.iterations, 0);
  // ... but TOWR_IPOPT_OPTION_FILE names one on purpose (experiments), and a missing one is an
  // error, not silently ignored.
  setenv("TOWR_IPOPT_OPTION_FILE", (dir / "experiment.opt").c_str(), 1);
  SolveAndRecord(false, r);
  EXPECT_EQ(r.status, "Maximum_Iterations_Exceeded");
  setenv("TOWR_IPOPT_OPTION_FILE", (dir / "missing.opt").c_str(), 1);
  EXPECT_THROW(SolveAndRecord(false, r), std::invalid_argument);
  // A directory (Ipopt 3.11's reader would loop forever on it) and an unknown option are
  // errors too; an empty value means unset.
  setenv("TOWR_IPOPT_OPTION_FILE", dir.c_str(), 1);
  EXPECT_THROW(SolveAndRecord(false, r), std::invalid_argument);
  std::ofstream(dir / "bogus.opt") << "no_such_ipopt_option 3\n";
  setenv("TOWR_IPOPT_OPTION_FILE", (dir / "bogus.opt").c_str(), 1);
  EXPECT_THROW(SolveAndRecord(false, r), std::invalid_argument);
  setenv("TOWR_IPOPT_OPTION_FILE", "", 1);
  SolveAndRecord(false, r);
  EXPECT_TRUE(r.converged) << r.status;
  unsetenv("TOWR_IPOPT_OPTION_FILE");
  fs::current_path(here);
  fs::remove_all(dir);
}

/// Two rows with bounds [0, 1] and [-1, 1] on x0 and x1, and a label per row.
class BoxRows : public ConstraintSet {
 public:
  BoxRows() : ConstraintSet("box", 2) {}
  void Bounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override {
    lo << 0, -1;
    hi << 1, 1;
  }
  void Evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const override {
    g = x.head<2>();
  }
  void Jacobian(const Eigen::VectorXd&, JacobianWriter& jac) const override {
    jac.Add(0, 0, 1.0);
    jac.Add(1, 1, 1.0);
  }
  std::string RowLabel(int row) const override { return row == 0 ? "first" : "second"; }
};

TEST(Nlp, MostViolatedRowNamesSetRowAndAmount) {
  Nlp nlp;
  VariableSet v;
  v.name = "v";
  v.initial = Eigen::Vector2d(0, 0);
  v.lower = Eigen::Vector2d::Constant(-10);
  v.upper = Eigen::Vector2d::Constant(10);
  nlp.AddVariables(v);
  nlp.AddConstraint(std::make_unique<CubicConstraint>(false));  // 2 x0 + x1 - x0^3/10 = 2
  nlp.AddConstraint(std::make_unique<BoxRows>());               // x0 in [0, 1], x1 in [-1, 1]
  nlp.Finalize();
  // (1, -4): the cubic row is -2.1 (off by 4.1), the box's second row off by 3.
  Nlp::WorstRow w = nlp.MostViolatedRow(Eigen::Vector2d(1, -4));
  EXPECT_EQ(w.set, "cubic");
  EXPECT_EQ(w.label, "row 0");  // the default label
  EXPECT_NEAR(w.violation, 4.1, 1e-12);
  // (0, 2): the cubic row holds exactly, the box's second row is off by 1.
  w = nlp.MostViolatedRow(Eigen::Vector2d(0, 2));
  EXPECT_EQ(w.set, "box");
  EXPECT_EQ(w.label, "second");
  EXPECT_NEAR(w.violation, 1.0, 1e-12);
  // (0.5, 1): the cubic row is 1.9875 (off by 0.0125), the box holds.
  w = nlp.MostViolatedRow(Eigen::Vector2d(0.5, 1));
  EXPECT_EQ(w.set, "cubic");
  EXPECT_NEAR(w.violation, 0.0125, 1e-12);
  // (1, 0.1): every row holds (up to rounding).
  w = nlp.MostViolatedRow(Eigen::Vector2d(1, 0.1));
  EXPECT_LT(w.violation, 1e-15) << w.set;
}

/// Two variables in [-1, 1] starting at `initial`, one cubic row.
void MakeBoxNlp(Nlp& nlp, const Eigen::Vector2d& initial) {
  VariableSet v;
  v.name = "v";
  v.initial = initial;
  v.lower = Eigen::Vector2d(-1, -1);
  v.upper = Eigen::Vector2d(1, 1);
  nlp.AddVariables(v);
  nlp.AddConstraint(std::make_unique<CubicConstraint>(false));
  nlp.Finalize();
}

TEST(Nlp, SetInitialGuessClipsToBounds) {
  Nlp nlp;
  MakeBoxNlp(nlp, Eigen::Vector2d(0, 0));
  nlp.SetInitialGuess(Eigen::Vector2d(5, -0.5));
  EXPECT_EQ(nlp.InitialGuess(), Eigen::Vector2d(1, -0.5));
}

TEST(Nlp, SetVariableBoundsClipsTheGuessAndRejectsBadInput) {
  Nlp nlp;
  MakeBoxNlp(nlp, Eigen::Vector2d(0.5, 0.5));
  nlp.SetVariableBounds(1, 0.7, 2.0);
  Eigen::VectorXd lo, hi;
  nlp.VariableBounds(lo, hi);
  EXPECT_EQ(lo, Eigen::Vector2d(-1, 0.7));
  EXPECT_EQ(hi, Eigen::Vector2d(1, 2.0));
  EXPECT_EQ(nlp.InitialGuess(), Eigen::Vector2d(0.5, 0.7));  // clipped into the new bounds
  nlp.SetInitialGuess(Eigen::Vector2d(0, 3));
  EXPECT_EQ(nlp.InitialGuess(), Eigen::Vector2d(0, 2.0));
  EXPECT_THROW(nlp.SetVariableBounds(2, 0, 1), std::logic_error);
  EXPECT_THROW(nlp.SetVariableBounds(0, 1, 0), std::logic_error);
}

}  // namespace
}  // namespace towr
