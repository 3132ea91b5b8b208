#pragma once
// Constraint sets and the cost of the zmp_vertex formulation (thesis 4.3). Each evaluates the
// shared ZmpModel at fixed instants chosen at construction; Jacobians are analytic and emit
// the same (row, col) sequence at every x.
#include <memory>
#include <vector>

#include "formulations/zmp_vertex/zmp_model.h"
#include "nlp/nlp.h"

namespace towr {

using ZmpModelPtr = std::shared_ptr<const ZmpModel>;

/// Position and velocity continuity of the CoM spline at the n-1 junctions (4.10):
/// r_k(T_p) - r_{k+1}(0) = 0 and r'_k(T_p) - r'_{k+1}(0) = 0, x and y [m], [m/s].
class ComContinuityConstraint : public ConstraintSet {
 public:
  explicit ComContinuityConstraint(ZmpModelPtr model);
  void Bounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override;
  void Evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const override;
  void Jacobian(const Eigen::VectorXd& x, JacobianWriter& jac) const override;

 private:
  ZmpModelPtr m_;
};

/// Goal state (4.2e): r_d(T) = goal_d for every non-free d in {x, y} [m], r'(T) = goal
/// velocity [m/s].
class ComGoalConstraint : public ConstraintSet {
 public:
  ComGoalConstraint(ZmpModelPtr model, const Eigen::Vector2d& pos, const Eigen::Vector2d& vel,
                    std::vector<int> pos_dims);
  void Bounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override;
  void Evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const override;
  void Jacobian(const Eigen::VectorXd& x, JacobianWriter& jac) const override;

 private:
  ZmpModelPtr m_;
  Eigen::Vector2d pos_, vel_;
  std::vector<int> pos_dims_;
};

/// LIPM dynamics (4.1, 4.12, A.13) at the start, middle and end of every CoM polynomial:
/// g(t) = r''(t) - (g/h) (r(t) - p_c(t)) = 0 [m/s^2], x and y. At a polynomial end the loads
/// of the node ending there are used, at a start those of the node starting there.
class LipmDynamicsConstraint : public ConstraintSet {
 public:
  explicit LipmDynamicsConstraint(ZmpModelPtr model);
  void Bounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override;
  void Evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const override;
  void Jacobian(const Eigen::VectorXd& x, JacobianWriter& jac) const override;

  struct Point {
    double t, tau;  ///< [s] global and polynomial-local time
    int poly, node;
    std::vector<ZmpModel::FootBlend> blend;  ///< per foot
  };
  const std::vector<Point>& points() const { return points_; }

 private:
  ZmpModelPtr m_;
  std::vector<Point> points_;
};

/// Friction of the LIPM's ground force f = m (g/h (r - p_c), g) (not in the thesis; added so
/// plans respect the terrain's friction pyramid): -mu h <= r_d(t) - p_c,d(t) <= mu h [m], x and
/// y, at the start, middle and end of every load node. Every foot carries a share of the same
/// force direction, so each foot's pyramid holds as well.
class LipmFrictionConstraint : public ConstraintSet {
 public:
  LipmFrictionConstraint(ZmpModelPtr model, double mu);
  void Bounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override;
  void Evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const override;
  void Jacobian(const Eigen::VectorXd& x, JacobianWriter& jac) const override;

 private:
  using Point = LipmDynamicsConstraint::Point;
  ZmpModelPtr m_;
  double bound_;
  std::vector<Point> points_;
};

/// Range of motion (4.15) of every foot, sampled every dt and at T:
/// -r_xy <= p_f(t) - r(t) - p_nom,f <= r_xy [m] (base yaw is zero in this formulation).
class ZmpRangeOfMotionConstraint : public ConstraintSet {
 public:
  ZmpRangeOfMotionConstraint(ZmpModelPtr model, const RobotModel& robot, double dt);
  void Bounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override;
  void Evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const override;
  void Jacobian(const Eigen::VectorXd& x, JacobianWriter& jac) const override;

 private:
  struct Row {
    int foot, dim, poly;
    double tau;
    ZmpModel::FootBlend blend;
    double lo, hi;
  };
  ZmpModelPtr m_;
  std::vector<Row> rows_;
};

/// Unit total load (4.19a): sum_f sum_v lambda_{i,f,v} = 1 for every node i. The bounds
/// 0 <= lambda <= c_f (4.19b) are variable bounds.
class LoadSumConstraint : public ConstraintSet {
 public:
  explicit LoadSumConstraint(ZmpModelPtr model);
  void Bounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override;
  void Evaluate(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) const override;
  void Jacobian(const Eigen::VectorXd& x, JacobianWriter& jac) const override;

 private:
  ZmpModelPtr m_;
};

/// Robustness cost (4.20, 4.21): J = w sum_i sum_{f,v} (lambda_{i,f,v} - lambda*_{i,f})^2.
class RobustnessCost : public CostTerm {
 public:
  RobustnessCost(ZmpModelPtr model, double weight);
  double Value(const Eigen::VectorXd& x) const override;
  void AddGradient(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> grad) const override;

 private:
  ZmpModelPtr m_;
  double weight_;
};

}  // namespace towr
