#pragma once
#include <vector>

#include <Eigen/Dense>

#include "nlp/nlp.h"

namespace towr {

/// A 3D spline of phases (thesis 5.4.2): each phase is either held constant (one node) or
/// made of `polys` cubic Hermite pieces of equal duration. Neighbouring phases share their
/// boundary node, so value and derivative are continuous. Phase timing is fixed or made of
/// decision variables ("phase-based"): the K-1 switch times t_1 < ... < t_{K-1} between the
/// K phases are variables (t_0 = 0, t_K = T fixed), duration k is t_{k+1} - t_k, so every
/// spline ends exactly at T. Each switch time has bounds (a window around its initial value,
/// kept by the solver as variable bounds) from which the sparsity pattern is computed.
/// The base motion is the special case of one phase of uniform pieces.
///
/// Each node holds a position and a derivative 3-vector; each is either a block of 3
/// consecutive decision variables (global index of the first) or fixed at zero (-1).
class PhaseSpline {
 public:
  struct Phase {
    double duration;  ///< [s] initial / fixed duration
    bool constant;    ///< held constant (stance foot, swing force)
    int polys;        ///< cubic pieces if not constant
  };
  struct Node {
    int pos_var = -1;  ///< first of 3 variables, or -1 = fixed 0
    int vel_var = -1;
  };
  struct Segment {
    int phase;
    int index;  ///< index in phase
    int count;  ///< pieces in phase
    int node0, node1;
    bool constant;
  };

  /// Scratch and result of one evaluation at time t (model vs data: reuse one per caller).
  struct Eval {
    int segment = 0;
    Eigen::Vector3d value[3];  ///< position, velocity, acceleration
    double w[3][4] = {};       ///< weights of (x0, v0, x1, v1) for each derivative order
    Eigen::Matrix<double, 3, Eigen::Dynamic> d_dur[3];  ///< d value[k] / d timing vars
  };

  PhaseSpline(std::vector<Phase> phases, double horizon);

  int num_phases() const { return static_cast<int>(phases_.size()); }
  int num_nodes() const { return static_cast<int>(nodes_.size()); }
  const std::vector<Phase>& phases() const { return phases_; }
  const std::vector<Segment>& segments() const { return segments_; }
  std::vector<Node>& nodes() { return nodes_; }
  const std::vector<Node>& nodes() const { return nodes_; }
  /// True if node n belongs to a constant phase.
  bool NodeIsConstant(int n) const { return node_constant_[n]; }
  /// First segment of each phase.
  int PhaseFirstSegment(int k) const { return phase_first_segment_[k]; }
  double horizon() const { return horizon_; }

  /// Makes the K-1 switch times decision variables (global indices `vars`, size K-1); var m
  /// is t_{m+1}, and lower[m] <= t_{m+1} <= upper[m] are its bounds (used for the pattern).
  /// with bounds [lo, hi] used to compute the sparsity pattern.
  void SetTimingVariables(std::vector<int> vars, std::vector<double> lower,
                          std::vector<double> upper);
  const std::vector<int>& timing_vars() const { return dur_vars_; }
  int num_timing_vars() const { return static_cast<int>(dur_vars_.size()); }

  /// Phase durations at x.
  void Durations(const Eigen::VectorXd& x, std::vector<double>& d) const;
  /// d (duration of phase k) / d (timing variable m = t_{m+1}): +1 (m = k), -1 (m = k-1), 0.
  double DurationDerivative(int k, int m) const;
  /// Start time [s] and duration [s] of segment s at x, and their derivatives w.r.t. the
  /// duration variables (d_t0 and d_T sized num_timing_vars()).
  void SegmentTiming(const std::vector<double>& durations, int s, double& t0, double& T,
                     double* d_t0, double* d_T) const;

  /// Evaluates at time t (clamped to [0, T]). `eval` must come from MakeEval().
  void Evaluate(const Eigen::VectorXd& x, double t, Eval& eval) const;
  Eval MakeEval() const;
  /// Value and derivative of node n at x.
  Eigen::Vector3d NodePos(const Eigen::VectorXd& x, int n) const;
  Eigen::Vector3d NodeVel(const Eigen::VectorXd& x, int n) const;

  /// One cubic piece evaluated at the local time tau = fraction * T (T its duration), so the
  /// point moves with the piece when durations change.
  struct PieceEval {
    Eigen::Vector3d value[3];  ///< position, velocity, acceleration at tau
    double w[3][4] = {};       ///< weights of (x0, v0, x1, v1) for each derivative order
    Eigen::Vector3d d_T[3];    ///< total derivative of value[k] w.r.t. T (tau = fraction T)
    std::vector<double> T_dur; ///< dT / d duration variable m
  };
  /// Evaluates non-constant segment s at `fraction` in [0, 1].
  void EvaluatePiece(const Eigen::VectorXd& x, int s, double fraction, PieceEval& e) const;
  /// Emits one Jacobian row d/dx of dir . value[order] of a PieceEval; `extra_node` gets
  /// `extra_pos` added to its position entries (e.g. a normal that moves with a node).
  void EmitPieceRow(JacobianWriter& jac, int row, int s, const PieceEval& e, int order,
                    const Eigen::Vector3d& dir, int extra_node = -1,
                    const Eigen::Vector3d& extra_pos = Eigen::Vector3d::Zero()) const;

  /// Nodes that may influence the value at time t for any durations within the bounds.
  std::vector<int> PossibleNodes(double t) const;

  /// Emits one Jacobian row: d/dx of sum_k w[k] . value_k(t), for all nodes in `pattern`
  /// (from PossibleNodes) and all duration variables; a null w[k] is skipped.
  /// `dims` is a bit mask of the dimensions whose weights may be non-zero (structure):
  /// entries of the other dimensions are not emitted.
  void EmitRow(JacobianWriter& jac, int row, const Eval& eval, const std::vector<int>& pattern,
               const Eigen::Vector3d* w0, const Eigen::Vector3d* w1, const Eigen::Vector3d* w2,
               unsigned dims = 7u) const;

 private:
  std::vector<Phase> phases_;
  std::vector<Segment> segments_;
  std::vector<Node> nodes_;
  std::vector<bool> node_constant_;
  std::vector<int> phase_first_segment_;
  std::vector<int> dur_vars_;
  std::vector<double> t_lo_, t_hi_;  ///< bounds of the switch times t_1 .. t_{K-1}
  double horizon_;
};

}  // namespace towr
