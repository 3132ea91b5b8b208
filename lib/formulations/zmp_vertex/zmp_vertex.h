#pragma once
#include <memory>

#include "formulations/zmp_vertex/zmp_model.h"
#include "nlp/nlp.h"
#include "output/trajectory.h"

namespace towr {

/// The zmp_vertex formulation (thesis ch. 4): builds the NLP for a resolved problem on flat
/// ground (nominal values replaced, see ResolveNominal; checked by CheckZmpVertex) and turns a
/// solution back into a sampled trajectory.
///
/// Variable sets: "com" (quartic coefficients), "feet_<name>" (footholds xy [+ yaw] per
/// stance; the first stance is fixed to the initial foot position), "lambda" (vertex loads).
/// Constraint sets: com_continuity, lipm_dynamics, lipm_friction, range_of_motion, load_sum,
/// com_goal.
/// Cost: robustness (J_lambda). The initial CoM position and velocity are variable bounds.
class ZmpVertexFormulation {
 public:
  struct Options {
    bool range_of_motion = true;        ///< the range-of-motion rows (4.15)
    bool robustness_cost = true;        ///< J_lambda (4.21), weight from the problem
    bool fix_initial_footholds = true;  ///< first stance at the initial foot position
    bool friction = true;               ///< LipmFrictionConstraint with the terrain's mu
  };

  ZmpVertexFormulation(const Problem& problem, const ContactSchedule& schedule, Options options);

  Nlp& nlp() { return nlp_; }
  const Nlp& nlp() const { return nlp_; }
  const ZmpModel& model() const { return *model_; }

  /// Samples the plan every dt (and at T) [s]: base = CoM at constant height, zero angles and
  /// angular rates; feet on their stance/swing curves (vertical swing profile of height
  /// swing_height, picture only); foot force = load share Lambda_f times the LIPM force
  /// m (g/h (r - p_c), g); cop = p_c.
  Trajectory Sample(const Eigen::VectorXd& x, double dt) const;

 private:
  const Problem& problem_;
  Options options_;
  std::shared_ptr<const ZmpModel> model_;
  Nlp nlp_;
};

}  // namespace towr
