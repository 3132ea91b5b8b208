#include "formulations/srbd_phase/srbd_model.h"

#include <cmath>

namespace towr {
namespace {

PhaseSpline MakeBaseSpline(double horizon, double poly_duration) {
  const int n = std::max(1, static_cast<int>(std::ceil(horizon / poly_duration - 1e-9)));
  return PhaseSpline({{horizon, false, n}}, horizon);
}

PhaseSpline MakeFootSpline(const FootPhases& fp, double horizon, bool motion, int polys) {
  std::vector<PhaseSpline::Phase> phases;
  bool contact = fp.contact_at_start;
  for (double d : fp.durations) {
    const bool constant = motion ? contact : !contact;
    phases.push_back({d, constant, constant ? 1 : polys});
    contact = !contact;
  }
  return PhaseSpline(phases, horizon);
}

}  // namespace

SrbdModel::SrbdModel(const Problem& p, const Terrain& t, ContactSchedule s)
    : problem(p),
      terrain(t),
      robot(p.robot),
      schedule(std::move(s)),
      horizon(p.duration),
      base_lin(MakeBaseSpline(p.duration, p.discretization.base_poly_duration)),
      base_ang(MakeBaseSpline(p.duration, p.discretization.base_poly_duration)) {
  for (const auto& fp : schedule) {
    motion.push_back(MakeFootSpline(fp, horizon, true, p.discretization.polys_per_swing));
    force.push_back(MakeFootSpline(fp, horizon, false, p.discretization.polys_per_stance_force));
  }
}

bool SrbdModel::IsStance(int foot, int k) const {
  return schedule[foot].IsStance(k);
}

int SrbdModel::StanceNode(int foot, int k) const {
  return motion[foot].segments()[motion[foot].PhaseFirstSegment(k)].node0;
}

}  // namespace towr
