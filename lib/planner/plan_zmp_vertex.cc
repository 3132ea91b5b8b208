// Formulation zmp_vertex (thesis ch. 4): vertex-based ZMP with the LIPM on flat ground.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "formulations/zmp_vertex/zmp_vertex.h"
#include "planner/formulation_plans.h"
#include "problem/input_error.h"

namespace towr {
namespace {

void Reject(const Problem& p, const std::string& key, const std::string& what) {
  throw InputError(p.source_file, 0, 0, key, "zmp_vertex: " + what);
}

std::string Str(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

void CheckZmpVertex(const Problem& p) {
  if (p.terrain.type != TerrainType::kFlat)
    Reject(p, "terrain", "the LIPM keeps the CoM at a constant height above flat ground; "
                         "terrain must be 'flat', got '" + TerrainTypeName(p.terrain.type) + "'");
  if (p.gait.optimize_timing)
    Reject(p, "gait.optimize_timing",
           "the contact schedule is fixed in this formulation; set optimize_timing: false");
  const BaseState& b0 = p.initial.base;
  if (b0.rpy.norm() > 0 || b0.ang_vel.norm() > 0)
    Reject(p, "initial.base", "the body orientation is fixed at zero; rpy and ang_vel must be 0");
  if (b0.lin_vel.z() != 0)
    Reject(p, "initial.base.lin_vel", "the CoM height is constant; the z velocity must be 0");
  const BaseState& bT = p.goal.base;
  for (int i = 0; i < 3; ++i) {
    static const char* kAngles[] = {"roll", "pitch", "yaw"};
    if (bT.rpy[i] != 0 && !p.goal.IsFree(kAngles[i]))
      Reject(p, "goal.base.rpy", "the body orientation is fixed at zero; goal angles must be 0");
  }
  if (bT.ang_vel.norm() > 0 || bT.lin_vel.z() != 0)
    Reject(p, "goal.base", "goal ang_vel and z velocity must be 0 (LIPM)");
  if (!p.goal.IsFree("z") &&
      (bT.z_nominal != b0.z_nominal || (!bT.z_nominal && bT.pos.z() != b0.pos.z())))
    Reject(p, "goal.base.pos", "the CoM height is constant; the goal z must equal the initial z "
                               "(or be 'nominal' like it, or free)");
  if (p.zmp_vertex.poly_duration > p.duration)
    Reject(p, "zmp_vertex.poly_duration",
           "must be <= duration = " + Str(p.duration) + " s, got " + Str(p.zmp_vertex.poly_duration));
  if (!p.initial.feet_nominal) {
    for (size_t f = 0; f < p.initial.feet.size(); ++f)
      if (std::abs(p.initial.feet[f].z() - p.terrain.height) > 1e-6)
        Reject(p, "initial.feet", "foot " + p.robot.feet[f].name +
                                      " must start on the ground (z = " + Str(p.terrain.height) +
                                      "), got z = " + Str(p.initial.feet[f].z()));
  }
  const ContactSchedule schedule = ResolveSchedule(p);
  // Every foot starts and ends in contact; some foot is in contact at every instant (the CoP
  // must exist: the LIPM has no flight phase).
  std::vector<std::pair<double, int>> events;  // (time, +1 touchdown / -1 lift-off)
  for (size_t f = 0; f < schedule.size(); ++f) {
    const FootPhases& ph = schedule[f];
    if (!ph.contact_at_start || ph.durations.size() % 2 == 0)
      Reject(p, "gait", "foot " + p.robot.feet[f].name +
                            " must start and end in contact (the first foothold is the initial "
                            "foot position, the CoP needs a support at T)");
    double t = 0;
    for (size_t k = 0; k + 1 < ph.durations.size(); ++k) {
      t += ph.durations[k];
      events.push_back({t, k % 2 == 0 ? -1 : +1});
    }
  }
  // At equal times touchdowns first: a switch at one instant is not a flight.
  std::sort(events.begin(), events.end(), [](const auto& a, const auto& b) {
    return a.first < b.first - 1e-9 || (std::abs(a.first - b.first) <= 1e-9 && a.second > b.second);
  });
  int in_contact = static_cast<int>(schedule.size());
  for (const auto& e : events) {
    in_contact += e.second;
    if (in_contact == 0)
      Reject(p, "gait", "no foot is in contact at t = " + Str(e.first) +
                            " s (a flight phase); the LIPM/ZMP model needs a support at every "
                            "instant: use a gait without flight (e.g. explicit gait.phases)");
  }
}

PlanResult PlanZmpVertex(const Problem& input, const ProgressCallback& progress) {
  CheckZmpVertex(input);
  PlanResult result;
  result.problem = input;
  Problem& p = result.problem;
  const std::unique_ptr<Terrain> terrain = MakeTerrain(p.terrain);
  ResolveNominal(p, *terrain);
  const ContactSchedule schedule = ResolveSchedule(p);


  ZmpVertexFormulation formulation(p, schedule, ZmpVertexFormulation::Options{});
  result.solver = SolveTask(formulation.nlp(), SolverOptionsFor(p), progress, p, "",
                            result.summary.solves);
  FinishPlan(result, formulation.nlp(), *terrain,
             [&](const Eigen::VectorXd& x, double dt) { return formulation.Sample(x, dt); });
  return result;
}

}  // namespace towr
