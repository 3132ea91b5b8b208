#pragma once
#include <memory>

#include "formulations/zmp_footholds/footholds_model.h"
#include "nlp/nlp.h"
#include "output/trajectory.h"
#include "problem/problem.h"

namespace towr {

/// The zmp_footholds formulation (thesis ch. 3): simultaneous foothold and CoM optimization
/// on flat ground at constant height and zero orientation. Builds the NLP for a resolved
/// problem (ResolveNominal and ResolveZmpFootholds applied) and samples a solution.
class ZmpFootholdsFormulation {
 public:
  /// `ground_height` [m]: the height of the flat terrain.
  ZmpFootholdsFormulation(const Problem& problem, double ground_height);

  Nlp& nlp() { return nlp_; }
  const Nlp& nlp() const { return nlp_; }
  const FootholdsModel& model() const { return *model_; }

  /// The plan every dt and at T [s]. Base: CoM xy from the polynomials, z = ground + h, zero
  /// orientation. Feet: stance feet on their footholds; a swinging foot moves on a fixed
  /// profile (xy blended by a quintic smoothstep, z = swing_height 64 s^3 (1-s)^3). ZMP and
  /// CoP columns hold p_c = r - h/g r''. Forces: the total f = (m r''_xy, m g), which acts
  /// at p_c under the LIPM, split over the stance feet by SupportWeights(support polygon,
  /// p_c), so sum f = m (r'' + g e_z) and the moment about the CoM vanishes whenever p_c is
  /// inside the polygon (documented in docs/formulation-zmp-footholds.md).
  Trajectory Sample(const Eigen::VectorXd& x, double dt) const;

 private:
  const Problem& problem_;
  double ground_;
  std::unique_ptr<FootholdsModel> model_;
  Nlp nlp_;
};

/// Replaces `nominal` walking height (robot's nominal standing height) and reach radius
/// (smaller xy half-extent of the robot's range-of-motion box, over all feet) by numbers, and
/// a nominal base z by ground + walking height. Call before ResolveNominal. Idempotent.
void ResolveZmpFootholds(Problem& problem, double ground_height);

}  // namespace towr
