#pragma once
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace towr {

/// Receives the non-zeros of a Jacobian row by row. Constraints must emit the same
/// sequence of (row, col) pairs at every x (the sparsity pattern is fixed once); an entry may
/// be emitted with value 0. Duplicate (row, col) pairs are summed (Ipopt adds duplicate
/// triplets in its products and in the triplet-to-CSR conversion of the KKT matrix; e.g. a
/// foot's motion and force splines share the duration columns of a dynamics row).
class JacobianWriter {
 public:
  enum class Mode { kStructure, kValues };
  /// Structure mode: records (row, col) pairs.
  explicit JacobianWriter(Mode mode) : mode_(mode) {}
  /// Value mode: writes the values in emission order into out[0 .. capacity).
  JacobianWriter(double* out, int capacity) : mode_(Mode::kValues), out_(out), capacity_(capacity) {}
  /// Emits one entry; `row` is relative to the constraint set, `col` a global variable index.
  void Add(int row, int col, double value) {
    if (mode_ == Mode::kStructure) {
      rows_.push_back(row + row_offset_);
      cols_.push_back(col);
      return;
    }
    if (count_ < capacity_) out_[count_] = value;
    ++count_;
  }
  void set_row_offset(int offset) { row_offset_ = offset; }
  const std::vector<int>& rows() const { return rows_; }
  const std::vector<int>& cols() const { return cols_; }
  /// Entries emitted in value mode.
  int count() const { return count_; }

 private:
  Mode mode_;
  int row_offset_ = 0;
  std::vector<int> rows_, cols_;
  double* out_ = nullptr;
  int capacity_ = 0;
  int count_ = 0;
};

/// A named block of decision variables with bounds and an initial guess.
struct VariableSet {
  std::string name;
  int offset = 0;            ///< index of the first variable in the global vector
  Eigen::VectorXd initial;   ///< initial guess
  Eigen::VectorXd lower, upper;
  int size() const { return static_cast<int>(initial.size()); }
};

/// A set of constraint rows lo <= g(x) <= hi. Constants live in the bounds, not in g(x).
class ConstraintSet {
 public:
  ConstraintSet(std::string name, int rows) : name_(std::move(name)), rows_(rows) {}
  virtual ~ConstraintSet() = default;
  const std::string& name() const { return name_; }
  int rows() const { return rows_; }
  /// Fills lo and hi (size rows()).
  virtual void Bounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const = 0;
  /// g(x) (size rows()); x is the full variable vector.
  virtual void Evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const = 0;
  /// Emits dg/dx; same (row, col) sequence at every x.
  virtual void Jacobian(const Eigen::VectorXd& x, JacobianWriter& jac) const = 0;
  /// What row `row` of this set stands for, for messages (e.g. "t = 0.925 s, foot F, y").
  virtual std::string RowLabel(int row) const { return "row " + std::to_string(row); }

 protected:
  void set_rows(int rows) { rows_ = rows; }

 private:
  std::string name_;
  int rows_;
};

/// A cost term J(x) added to the objective.
class CostTerm {
 public:
  explicit CostTerm(std::string name) : name_(std::move(name)) {}
  virtual ~CostTerm() = default;
  const std::string& name() const { return name_; }
  virtual double Value(const Eigen::VectorXd& x) const = 0;
  /// Adds dJ/dx to grad (size n).
  virtual void AddGradient(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> grad) const = 0;

 private:
  std::string name_;
};

/// The NLP: variables, constraints, costs. Structure is fixed after Finalize().
class Nlp {
 public:
  /// Adds a variable set; returns its offset in the global vector.
  int AddVariables(VariableSet set);
  void AddConstraint(std::unique_ptr<ConstraintSet> c) { constraints_.push_back(std::move(c)); }
  void AddCost(std::unique_ptr<CostTerm> c) { costs_.push_back(std::move(c)); }
  /// Computes row offsets and the Jacobian pattern (at the initial guess).
  void Finalize();

  int n_variables() const { return n_vars_; }
  int n_constraints() const { return n_rows_; }
  int n_jacobian_nonzeros() const { return static_cast<int>(pattern_rows_.size()); }
  const std::vector<VariableSet>& variables() const { return variables_; }
  const VariableSet& variable_set(const std::string& name) const;
  const std::vector<std::unique_ptr<ConstraintSet>>& constraints() const { return constraints_; }
  const std::vector<std::unique_ptr<CostTerm>>& costs() const { return costs_; }
  int constraint_offset(int i) const { return row_offsets_[i]; }

  Eigen::VectorXd InitialGuess() const;
  /// Replaces the initial guess (size n_variables(); clipped to the bounds), e.g. to start
  /// from the solution of a related NLP with the same variables.
  void SetInitialGuess(const Eigen::VectorXd& x);
  /// Changes the bounds of global variable `var` (the Jacobian pattern does not depend on
  /// them); the initial guess is clipped to the new bounds.
  void SetVariableBounds(int var, double lo, double hi);
  void VariableBounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const;
  void ConstraintBounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const;
  double Objective(const Eigen::VectorXd& x) const;
  void ObjectiveGradient(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> grad) const;
  void Constraints(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const;
  /// Jacobian values in the order of pattern_rows()/pattern_cols(). Throws std::logic_error
  /// if a constraint emits a different number of entries than at Finalize().
  void JacobianValues(const Eigen::VectorXd& x, double* values) const;
  const std::vector<int>& pattern_rows() const { return pattern_rows_; }
  const std::vector<int>& pattern_cols() const { return pattern_cols_; }
  /// Largest violation of constraint and variable bounds at x.
  double MaxViolation(const Eigen::VectorXd& x) const;
  /// The constraint row violated most at x: its set, the set's label of the row, and by how
  /// much (in the row's own unit). `set` is empty if no row is violated.
  struct WorstRow {
    std::string set, label;
    double violation = 0;
  };
  WorstRow MostViolatedRow(const Eigen::VectorXd& x) const;

 private:
  std::vector<VariableSet> variables_;
  std::vector<std::unique_ptr<ConstraintSet>> constraints_;
  std::vector<std::unique_ptr<CostTerm>> costs_;
  std::vector<int> row_offsets_;
  std::vector<int> pattern_rows_, pattern_cols_;
  int n_vars_ = 0;
  int n_rows_ = 0;
  bool finalized_ = false;
};

}  // namespace towr
