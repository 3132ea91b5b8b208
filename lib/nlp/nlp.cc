#include "nlp/nlp.h"

#include <algorithm>
#include <stdexcept>

namespace towr {

int Nlp::AddVariables(VariableSet set) {
  if (finalized_) throw std::logic_error("Nlp::AddVariables after Finalize");
  if (set.lower.size() != set.size() || set.upper.size() != set.size())
    throw std::logic_error("variable set '" + set.name + "': bounds size mismatch");
  set.offset = n_vars_;
  n_vars_ += set.size();
  variables_.push_back(std::move(set));
  return variables_.back().offset;
}

const VariableSet& Nlp::variable_set(const std::string& name) const {
  for (const auto& v : variables_)
    if (v.name == name) return v;
  throw std::logic_error("no variable set '" + name + "'");
}

void Nlp::Finalize() {
  row_offsets_.clear();
  n_rows_ = 0;
  for (const auto& c : constraints_) {
    row_offsets_.push_back(n_rows_);
    n_rows_ += c->rows();
  }
  JacobianWriter structure(JacobianWriter::Mode::kStructure);
  const Eigen::VectorXd x = InitialGuess();
  for (size_t i = 0; i < constraints_.size(); ++i) {
    structure.set_row_offset(row_offsets_[i]);
    constraints_[i]->Jacobian(x, structure);
  }
  pattern_rows_ = structure.rows();
  pattern_cols_ = structure.cols();
  for (size_t k = 0; k < pattern_rows_.size(); ++k) {
    if (pattern_rows_[k] < 0 || pattern_rows_[k] >= n_rows_ || pattern_cols_[k] < 0 ||
        pattern_cols_[k] >= n_vars_)
      throw std::logic_error("Jacobian entry out of range");
  }
  finalized_ = true;
}

Eigen::VectorXd Nlp::InitialGuess() const {
  Eigen::VectorXd x(n_vars_);
  for (const auto& v : variables_) x.segment(v.offset, v.size()) = v.initial;
  return x;
}

void Nlp::SetInitialGuess(const Eigen::VectorXd& x) {
  if (x.size() != n_vars_) throw std::logic_error("Nlp::SetInitialGuess: size mismatch");
  for (auto& v : variables_)
    v.initial = x.segment(v.offset, v.size()).cwiseMax(v.lower).cwiseMin(v.upper);
}

void Nlp::SetVariableBounds(int var, double lo, double hi) {
  if (!(lo <= hi)) throw std::logic_error("Nlp::SetVariableBounds: lower bound above upper");
  for (auto& v : variables_) {
    if (var < v.offset || var >= v.offset + v.size()) continue;
    const int k = var - v.offset;
    v.lower[k] = lo;
    v.upper[k] = hi;
    v.initial[k] = std::clamp(v.initial[k], lo, hi);
    return;
  }
  throw std::logic_error("Nlp::SetVariableBounds: no variable " + std::to_string(var));
}

void Nlp::VariableBounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const {
  lo.resize(n_vars_);
  hi.resize(n_vars_);
  for (const auto& v : variables_) {
    lo.segment(v.offset, v.size()) = v.lower;
    hi.segment(v.offset, v.size()) = v.upper;
  }
}

void Nlp::ConstraintBounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const {
  lo.resize(n_rows_);
  hi.resize(n_rows_);
  for (size_t i = 0; i < constraints_.size(); ++i) {
    const int r = constraints_[i]->rows();
    constraints_[i]->Bounds(lo.segment(row_offsets_[i], r), hi.segment(row_offsets_[i], r));
  }
}

double Nlp::Objective(const Eigen::VectorXd& x) const {
  double j = 0;
  for (const auto& c : costs_) j += c->Value(x);
  return j;
}

void Nlp::ObjectiveGradient(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> grad) const {
  grad.setZero();
  for (const auto& c : costs_) c->AddGradient(x, grad);
}

void Nlp::Constraints(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const {
  for (size_t i = 0; i < constraints_.size(); ++i) {
    const int r = constraints_[i]->rows();
    constraints_[i]->Evaluate(x, g.segment(row_offsets_[i], r));
  }
}

void Nlp::JacobianValues(const Eigen::VectorXd& x, double* values) const {
  if (!finalized_) throw std::logic_error("Nlp::JacobianValues before Finalize");
  JacobianWriter writer(values, n_jacobian_nonzeros());
  for (const auto& c : constraints_) c->Jacobian(x, writer);
  if (writer.count() != n_jacobian_nonzeros())
    throw std::logic_error("constraint Jacobian changed its number of entries");
}

double Nlp::MaxViolation(const Eigen::VectorXd& x) const {
  Eigen::VectorXd xl, xu;
  VariableBounds(xl, xu);
  double v = MostViolatedRow(x).violation;
  for (int i = 0; i < n_vars_; ++i) v = std::max({v, xl[i] - x[i], x[i] - xu[i]});
  return v;
}

Nlp::WorstRow Nlp::MostViolatedRow(const Eigen::VectorXd& x) const {
  Eigen::VectorXd g(n_rows_), lo, hi;
  Constraints(x, g);
  ConstraintBounds(lo, hi);
  WorstRow worst;
  size_t worst_set = 0;
  int worst_row = -1;
  for (size_t c = 0; c < constraints_.size(); ++c) {
    for (int r = 0; r < constraints_[c]->rows(); ++r) {
      const int i = row_offsets_[c] + r;
      const double v = std::max(lo[i] - g[i], g[i] - hi[i]);
      if (v > worst.violation) {
        worst.violation = v;
        worst_set = c;
        worst_row = r;
      }
    }
  }
  if (worst_row >= 0) {
    worst.set = constraints_[worst_set]->name();
    worst.label = constraints_[worst_set]->RowLabel(worst_row);
  }
  return worst;
}

}  // namespace towr
