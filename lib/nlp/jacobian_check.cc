#include "nlp/jacobian_check.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace towr {
namespace {

void Locate(const Nlp& nlp, int grow, int gcol, JacobianMismatch& m) {
  const auto& cs = nlp.constraints();
  for (size_t i = 0; i < cs.size(); ++i) {
    const int off = nlp.constraint_offset(static_cast<int>(i));
    if (grow >= off && grow < off + cs[i]->rows()) {
      m.constraint = cs[i]->name();
      m.row = grow - off;
    }
  }
  for (const auto& v : nlp.variables())
    if (gcol >= v.offset && gcol < v.offset + v.size()) {
      m.variable = v.name;
      m.col = gcol - v.offset;
    }
}

double Error(double a, double n) {
  return std::abs(a - n) / std::max({1.0, std::abs(a), std::abs(n)});
}

}  // namespace

Eigen::MatrixXd DenseJacobian(const Nlp& nlp, const Eigen::VectorXd& x) {
  std::vector<double> values(nlp.n_jacobian_nonzeros());
  nlp.JacobianValues(x, values.data());
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(nlp.n_constraints(), nlp.n_variables());
  for (size_t k = 0; k < values.size(); ++k)
    J(nlp.pattern_rows()[k], nlp.pattern_cols()[k]) += values[k];
  return J;
}

std::vector<JacobianMismatch> CheckJacobian(const Nlp& nlp, const Eigen::VectorXd& x, double tol,
                                            double step, int max_report) {
  const Eigen::MatrixXd J = DenseJacobian(nlp, x);
  std::vector<JacobianMismatch> out;
  Eigen::VectorXd xp = x, gp(nlp.n_constraints()), gm(nlp.n_constraints());
  for (int j = 0; j < nlp.n_variables(); ++j) {
    const double h = step * std::max(1.0, std::abs(x[j]));
    xp[j] = x[j] + h;
    nlp.Constraints(xp, gp);
    xp[j] = x[j] - h;
    nlp.Constraints(xp, gm);
    xp[j] = x[j];
    for (int i = 0; i < nlp.n_constraints(); ++i) {
      const double num = (gp[i] - gm[i]) / (2 * h);
      // Rounding noise of the difference quotient itself: a few ulps of |g| over 2h.
      const double noise = 8 * std::numeric_limits<double>::epsilon() *
                           std::max(std::abs(gp[i]), std::abs(gm[i])) / (2 * h);
      const double err = Error(J(i, j), num) -
                         noise / std::max({1.0, std::abs(J(i, j)), std::abs(num)});
      if (err > tol) {
        JacobianMismatch m;
        m.analytic = J(i, j);
        m.numeric = num;
        m.error = err;
        Locate(nlp, i, j, m);
        out.push_back(m);
      }
    }
  }
  std::sort(out.begin(), out.end(),
            [](const JacobianMismatch& a, const JacobianMismatch& b) { return a.error > b.error; });
  if (static_cast<int>(out.size()) > max_report) out.resize(max_report);
  return out;
}

std::vector<JacobianMismatch> CheckCostGradient(const Nlp& nlp, const Eigen::VectorXd& x,
                                                double tol, double step) {
  Eigen::VectorXd grad(nlp.n_variables());
  nlp.ObjectiveGradient(x, grad);
  std::vector<JacobianMismatch> out;
  Eigen::VectorXd xp = x;
  for (int j = 0; j < nlp.n_variables(); ++j) {
    const double h = step * std::max(1.0, std::abs(x[j]));
    xp[j] = x[j] + h;
    const double fp = nlp.Objective(xp);
    xp[j] = x[j] - h;
    const double fm = nlp.Objective(xp);
    xp[j] = x[j];
    const double num = (fp - fm) / (2 * h);
    const double err = Error(grad[j], num);
    if (err > tol) {
      JacobianMismatch m;
      m.constraint = "cost";
      m.analytic = grad[j];
      m.numeric = num;
      m.error = err;
      Locate(nlp, 0, j, m);
      m.constraint = "cost";
      out.push_back(m);
    }
  }
  return out;
}

}  // namespace towr
