#pragma once
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "nlp/nlp.h"

namespace towr {

/// One entry where the analytic Jacobian and central finite differences disagree.
struct JacobianMismatch {
  std::string constraint;  ///< constraint set name
  int row = 0;             ///< row inside the set
  std::string variable;    ///< variable set name
  int col = 0;             ///< column inside the variable set
  double analytic = 0, numeric = 0, error = 0;
};

/// Compares every constraint set's analytic Jacobian at x with central differences
/// (relative step h_j = step * max(1, |x_j|)). Error = |a - n| / max(1, |a|, |n|), less the
/// rounding noise of the difference quotient (8 eps |g_i| / 2h, relative to the same scale).
/// Returns the mismatches with error > tol (at most max_report of them), worst first.
std::vector<JacobianMismatch> CheckJacobian(const Nlp& nlp, const Eigen::VectorXd& x,
                                            double tol = 1e-6, double step = 1e-6,
                                            int max_report = 20);

/// Same for the cost gradient (constraint = "cost").
std::vector<JacobianMismatch> CheckCostGradient(const Nlp& nlp, const Eigen::VectorXd& x,
                                                double tol = 1e-6, double step = 1e-6);

/// Dense Jacobian at x from the analytic entries (duplicates summed).
Eigen::MatrixXd DenseJacobian(const Nlp& nlp, const Eigen::VectorXd& x);

}  // namespace towr
