#include "output/trajectory.h"

namespace towr {

std::vector<std::string> TrajectoryColumns(const std::vector<std::string>& foot_names,
                                           bool with_cop, bool with_zmp) {
  std::vector<std::string> cols = {
      "t",       "base_x",   "base_y",   "base_z",   "base_roll", "base_pitch", "base_yaw",
      "base_vx", "base_vy",  "base_vz",  "base_wx",  "base_wy",   "base_wz",    "base_ax",
      "base_ay", "base_az",  "base_wdx", "base_wdy", "base_wdz"};
  static const char* const kFootSuffixes[] = {"_x",  "_y",  "_z",  "_vx", "_vy",
                                              "_vz", "_fx", "_fy", "_fz", "_contact"};
  for (const auto& foot : foot_names) {
    for (const char* suffix : kFootSuffixes) cols.push_back(foot + suffix);
  }
  if (with_cop) {
    cols.push_back("cop_x");
    cols.push_back("cop_y");
  }
  if (with_zmp) {
    cols.push_back("zmp_x");
    cols.push_back("zmp_y");
  }
  return cols;
}

}  // namespace towr
