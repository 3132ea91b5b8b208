#include "report.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "commands.h"

namespace towr::app {

namespace {

std::string Fmt(const char* format, double a, double b = 0) {
  char buf[128];
  std::snprintf(buf, sizeof(buf), format, a, b);
  return buf;
}

/// One aligned "name  value  [limit]" row.
void Row(std::ostream& out, const std::string& name, const std::string& value,
         const std::string& limit = "") {
  char buf[256];
  std::snprintf(buf, sizeof(buf), "  %-34s %-30s %s", name.c_str(), value.c_str(),
                limit.empty() ? "(reported)" : ("limit " + limit).c_str());
  out << buf << "\n";
}

}  // namespace

int BadInput(const std::string& message) {
  std::cerr << "error: " << message << "\n";
  return kExitBadInput;
}

std::string DescribeProblem(const Problem& p) {
  const int n = p.robot.NumFeet();
  char duration[32];
  std::snprintf(duration, sizeof(duration), "%g", p.duration);
  return p.name + " (" + FormulationName(p.formulation) + ", robot " + p.robot.name + " with " +
         std::to_string(n) + (n == 1 ? " foot" : " feet") + ", terrain " +
         TerrainTypeName(p.terrain.type) + ", T = " + duration + " s)";
}

void PrintVerifyReport(std::ostream& out, const Problem& problem, const VerifyReport& r) {
  const VerifyLimits& lim = problem.verify;  // the limits VerifyPlan checks against
  const double force_limit = lim.force_violation_rel * problem.robot.mass * kGravity;
  const std::string f_lim = Fmt("%.3g N", force_limit);
  out << "independent check (" << r.n_samples << " samples):\n";
  Row(out, "linear SRBD residual rms / max", Fmt("%.3g / %.3g m/s^2", r.lin_residual_rms,
                                                 r.lin_residual_max),
      Fmt("rms %.3g m/s^2", lim.lin_residual_rms));
  Row(out, "angular SRBD residual rms / max", Fmt("%.3g / %.3g rad/s^2", r.ang_residual_rms,
                                                  r.ang_residual_max),
      Fmt("rms %.3g rad/s^2", lim.ang_residual_rms));
  std::string where;
  if (!r.max_penetration_foot.empty()) {
    where = " (" + r.max_penetration_foot + Fmt(", t = %.4g s)", r.max_penetration_t);
  }
  Row(out, "terrain penetration", Fmt("%.3g m", r.max_penetration) + where,
      Fmt("%.3g m", lim.penetration));
  Row(out, "pulling force in stance", Fmt("%.3g N", r.max_pulling_force), f_lim);
  Row(out, "friction pyramid violation", Fmt("%.3g N", r.max_friction_violation), f_lim);
  Row(out, "normal force above maximum", Fmt("%.3g N", r.max_normal_force_excess), f_lim);
  Row(out, "force in swing", Fmt("%.3g N", r.max_swing_force), f_lim);
  Row(out, "stance foot slip", Fmt("%.3g m", r.max_stance_slip), Fmt("%.3g m", lim.slip));
  Row(out, "stance foot height error", Fmt("%.3g m", r.max_stance_height_error),
      Fmt("%.3g m", lim.stance_height));
  Row(out, "range-of-motion violation", Fmt("%.3g m", r.max_range_of_motion_violation),
      std::isfinite(lim.range_of_motion) ? Fmt("%.3g m", lim.range_of_motion) : "");
  Row(out, "goal position error", Fmt("%.3g m", r.goal_error), Fmt("%.3g m", lim.goal_tolerance));
  Row(out, "angular velocity vs Euler rates", Fmt("%.3g rad/s", r.omega_inconsistency),
      Fmt("%.3g rad/s", lim.omega_consistency));
  Row(out, "accelerations vs velocities", Fmt("%.3g", r.acceleration_inconsistency),
      Fmt("%.3g", lim.acceleration_consistency));
  Row(out, "open-loop simulation drift (pos)", Fmt("%.3g m", r.sim_pos_drift));
  Row(out, "open-loop simulation drift (rot)", Fmt("%.3g rad", r.sim_rot_drift));
  PrintVerifyVerdict(out, "verify:", r);
}

void PrintVerifyVerdict(std::ostream& out, const std::string& label, const VerifyReport& r) {
  out << label << (r.passed ? " PASS" : " FAIL") << "\n";
  if (!r.passed) {
    for (const auto& f : r.failures) out << "  - " << f << "\n";
    if (r.failures.empty()) out << "  - (no reason given)\n";
  }
}

}  // namespace towr::app
