// The only translation unit that includes Ipopt.
// Ipopt 3.11 headers need to be told that <cstddef> exists.
#ifndef HAVE_CSTDDEF
#define HAVE_CSTDDEF
#endif
#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <IpoptConfig.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <ctime>
#include <cmath>
#include <stdexcept>
#include <string>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "nlp/solver.h"

namespace towr {
namespace {

using Ipopt::Index;
using Ipopt::Number;
using Clock = std::chrono::steady_clock;

/// Set by RequestSolverStop (possibly from a signal handler), read at every iteration.
volatile std::sig_atomic_t g_stop_requested = 0;

/// Lets the process keep the memory it frees for reuse (glibc only; once per process).
/// MUMPS allocates its factorization workspace anew at every factorization, tens of MB with
/// Ipopt's `mumps_mem_percent` of 1000, above glibc's largest mmap threshold (32 MB): each
/// iteration therefore mapped fresh pages and the kernel zeroed them on first touch
/// (anymal_block: 329k page faults, 0.56-0.70 s of system time in a 5.5-6.6 s solve). Served
/// from the heap and never trimmed, the same pages are reused (15k page faults, 0.05 s, 8 %
/// more peak memory). Only where memory comes from changes, not a single result. This sets
/// glibc's allocator for the whole process (documented at SolveNlp in solver.h).
void KeepFreedMemoryForReuse() {
#if defined(__GLIBC__)
  static const bool done = [] {
    mallopt(M_MMAP_MAX, 0);                         // every block from the heap, no mmap
    mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());  // never give the top back
    return true;
  }();
  (void)done;
#endif
}

bool AllFinite(const Number* v, Index n) {
  for (Index i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

/// CPU time of this process since `start` [s] (user + system, std::clock).
double CpuSecondsSince(std::clock_t start) {
  return static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
}

/// Ipopt's TNLP view of an Nlp.
class IpoptAdapter : public Ipopt::TNLP {
 public:
  IpoptAdapter(Nlp& nlp, const ProgressCallback& progress, const SolverOptions& options)
      : nlp_(nlp), progress_(progress), start_(Clock::now()),
        give_up_iteration_(options.give_up_iteration),
        give_up_violation_(options.give_up_violation),
        give_up_cpu_time_(options.give_up_cpu_time), cpu_start_(std::clock()) {
    x_.resize(nlp.n_variables());
    g_.resize(nlp.n_constraints());
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = nlp_.n_variables();
    m = nlp_.n_constraints();
    nnz_jac_g = nlp_.n_jacobian_nonzeros();
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    Eigen::VectorXd xl, xu, gl, gu;
    nlp_.VariableBounds(xl, xu);
    nlp_.ConstraintBounds(gl, gu);
    for (Index i = 0; i < n; ++i) {
      x_l[i] = xl[i];
      x_u[i] = xu[i];
    }
    for (Index i = 0; i < m; ++i) {
      g_l[i] = gl[i];
      g_u[i] = gu[i];
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*,
                          Index, bool init_lambda, Number*) override {
    if (init_z || init_lambda) return false;
    if (init_x) {
      const Eigen::VectorXd x0 = nlp_.InitialGuess();
      for (Index i = 0; i < n; ++i) x[i] = x0[i];
    }
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& obj_value) override {
    const auto t0 = Clock::now();
    Load(n, x);
    obj_value = nlp_.Objective(x_);
    eval_s_ += Seconds(t0, Clock::now());
    return std::isfinite(obj_value);
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad_f) override {
    const auto t0 = Clock::now();
    Load(n, x);
    Eigen::Map<Eigen::VectorXd> grad(grad_f, n);
    nlp_.ObjectiveGradient(x_, grad);
    eval_s_ += Seconds(t0, Clock::now());
    return AllFinite(grad_f, n);  // a NaN/Inf is reported to Ipopt, not used
  }

  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    const auto t0 = Clock::now();
    Load(n, x);
    nlp_.Constraints(x_, g_);
    bool finite = true;
    for (Index i = 0; i < m; ++i) {
      g[i] = g_[i];
      finite = finite && std::isfinite(g_[i]);
    }
    eval_s_ += Seconds(t0, Clock::now());
    return finite;
  }

  bool eval_jac_g(Index n, const Number* x, bool, Index, Index nele_jac, Index* i_row,
                  Index* j_col, Number* values) override {
    const auto t0 = Clock::now();
    if (values == nullptr) {
      const auto& rows = nlp_.pattern_rows();
      const auto& cols = nlp_.pattern_cols();
      for (Index k = 0; k < nele_jac; ++k) {
        i_row[k] = rows[k];
        j_col[k] = cols[k];
      }
    } else {
      Load(n, x);
      nlp_.JacobianValues(x_, values);
    }
    eval_s_ += Seconds(t0, Clock::now());
    return values == nullptr || AllFinite(values, nele_jac);
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number obj_value, Number inf_pr,
                             Number, Number, Number, Number, Number, Number, Index,
                             const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = iter;
    if (progress_) {
      IterationInfo info;
      info.iteration = iter;
      info.objective = obj_value;
      info.constraint_violation = inf_pr;
      info.elapsed_s = Seconds(start_, Clock::now());
      progress_(info);
    }
    least_violation_ = std::min(least_violation_, inf_pr);
    const bool late =
        (give_up_iteration_ > 0 && iter >= give_up_iteration_) ||
        (give_up_cpu_time_ > 0 && CpuSecondsSince(cpu_start_) >= give_up_cpu_time_);
    if (late && !(least_violation_ <= give_up_violation_)) given_up_ = true;
    // false: Ipopt stops with User_Requested_Stop
    return g_stop_requested == 0 && !given_up_;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number obj_value,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    final_x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    final_obj_ = obj_value;
  }

  Eigen::VectorXd final_x_;
  double final_obj_ = 0;
  double eval_s_ = 0;
  int iterations_ = 0;
  bool given_up_ = false;

 private:
  void Load(Index n, const Number* x) { x_ = Eigen::Map<const Eigen::VectorXd>(x, n); }

  Nlp& nlp_;
  const ProgressCallback& progress_;
  Clock::time_point start_;
  const int give_up_iteration_;
  const double give_up_violation_;
  const double give_up_cpu_time_;  // [s]
  const std::clock_t cpu_start_;
  double least_violation_ = std::numeric_limits<double>::infinity();
  Eigen::VectorXd x_, g_;
};

std::string StatusName(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "Unknown_Status";
}

}  // namespace

SolverResult SolveNlp(Nlp& nlp, const SolverOptions& options, const ProgressCallback& progress) {
  if (options.hessian != "limited-memory")
    throw std::invalid_argument("solver.hessian: only 'limited-memory' is available so far, got '" +
                                options.hessian + "'");
  if (options.linear_solver != "mumps")
    throw std::invalid_argument("solver.linear_solver: only 'mumps' exists in this Ipopt build");

  KeepFreedMemoryForReuse();
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  auto& o = *app->Options();
  o.SetIntegerValue("print_level", options.print_level);
  o.SetStringValue("sb", "yes");  // no banner
  o.SetStringValue("hessian_approximation", "limited-memory");
  o.SetStringValue("linear_solver", "mumps");
  // No MUMPS scaling of the KKT matrix (Ipopt's default 77 lets MUMPS choose, once, at the
  // analysis). Measured in session 8: MUMPS' factor of anymal_gap's stage-2 KKT matrix holds
  // 1.23M instead of 2.01M doubles, 18-53 % less time per iteration on the timing-optimized
  // tasks, and 43 instead of 40 of the issue-6 sweep's goals pass; under slower BLAS kernels
  // anymal_stairs needs more than its 60 s (docs/formulation-srbd-phase.md, "Linear solver").
  o.SetIntegerValue("mumps_scaling", 0);
  o.SetIntegerValue("max_iter", options.max_iter);
  o.SetNumericValue("max_cpu_time", options.max_cpu_time);
  o.SetNumericValue("tol", options.tol);
  o.SetNumericValue("constr_viol_tol", options.constr_viol_tol);
  o.SetStringValue("jacobian_approximation", "exact");
  if (options.never_monotone_mu)
    o.SetStringValue("adaptive_mu_globalization", "never-monotone-mode");
  if (options.feasible_iterations > 0 && nlp.costs().empty()) {
    // Acceptable = feasible: the same constraint tolerance, no demand on the multipliers or
    // the complementarity (SolverOptions::feasible_iterations; acceptable_obj_change_tol is
    // off by default). Ipopt's restoration phase reads the same options unless "resto."-
    // prefixed ones are set; its own acceptable test (which ends a restoration as a failure)
    // keeps Ipopt's values, read back here before they change, so a restoration that would
    // recover is not cut short.
    const char* relaxed[] = {"acceptable_tol", "acceptable_dual_inf_tol",
                             "acceptable_compl_inf_tol", "acceptable_constr_viol_tol"};
    for (const char* name : relaxed) {
      double value = 0;
      o.GetNumericValue(name, value, "");
      o.SetNumericValue(std::string("resto.") + name, value);
      o.SetNumericValue(name, 1e20);
    }
    int iterations = 0;
    o.GetIntegerValue("acceptable_iter", iterations, "");
    o.SetIntegerValue("resto.acceptable_iter", iterations);
    o.SetIntegerValue("acceptable_iter", options.feasible_iterations);
    o.SetNumericValue("acceptable_constr_viol_tol", options.constr_viol_tol);
  }
  // The options are the problem's only: Ipopt's default of reading ./ipopt.opt would let a
  // stray file in the working directory change the plan, and problem.yaml would not reproduce
  // it. TOWR_IPOPT_OPTION_FILE names an options file for experiments (docs/yaml-reference.md).
  // (Empty = unset. A directory would make Ipopt 3.11's reader loop forever.)
  const char* env = std::getenv("TOWR_IPOPT_OPTION_FILE");
  const std::string file = env ? env : "";
  std::error_code ec;
  if (!file.empty() && (!std::filesystem::is_regular_file(file, ec) || !std::ifstream(file)))
    throw std::invalid_argument("TOWR_IPOPT_OPTION_FILE: '" + file + "' is not a readable file");
  if (app->Initialize(file) != Ipopt::Solve_Succeeded) {
    if (!file.empty())
      throw std::invalid_argument("TOWR_IPOPT_OPTION_FILE: Ipopt rejected the options in '" +
                                  file + "'");
    throw std::runtime_error("Ipopt failed to initialize");
  }
  static bool noted = false;  // once per process: the file is not recorded in the result
  if (!file.empty() && !noted) {
    noted = true;
    std::fprintf(stderr, "note: Ipopt options also read from TOWR_IPOPT_OPTION_FILE=%s (not "
                 "recorded in the result's problem.yaml or summary.json)\n", file.c_str());
  }

  Ipopt::SmartPtr<IpoptAdapter> adapter = new IpoptAdapter(nlp, progress, options);
  const auto t0 = Clock::now();
  const std::clock_t c0 = std::clock();
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(adapter);
  const double cpu_s = CpuSecondsSince(c0);
  const auto t1 = Clock::now();

  SolverResult r;
  r.status = status == Ipopt::User_Requested_Stop && SolverStopRequested()
                 ? std::string(kStatusInterrupted)
             : status == Ipopt::User_Requested_Stop && adapter->given_up_
                 ? std::string(kStatusGivenUp)
                 : StatusName(status);
  r.converged = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  r.iterations = adapter->iterations_;
  r.objective = adapter->final_obj_;
  r.solve_time_s = Seconds(t0, t1);
  r.cpu_time_s = cpu_s;
  r.eval_time_s = adapter->eval_s_;
  r.x = adapter->final_x_.size() == nlp.n_variables() ? adapter->final_x_ : nlp.InitialGuess();
  r.max_violation = nlp.MaxViolation(r.x);
  return r;
}

void RequestSolverStop() { g_stop_requested = 1; }
bool SolverStopRequested() { return g_stop_requested != 0; }
void ClearSolverStop() { g_stop_requested = 0; }

std::string SolverVersion() {
#ifdef IPOPT_VERSION
  return IPOPT_VERSION;
#else
  return "unknown";
#endif
}

}  // namespace towr
