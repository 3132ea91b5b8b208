#include "plots/plots.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "output/writers.h"
#include "render/scene.h"
#include "render/subprocess.h"
#include "terrain/terrain.h"

namespace towr {

namespace fs = std::filesystem;

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

const char* kFootColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                             "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};
const char* FootColor(size_t i) { return kFootColors[i % 8]; }

std::string Num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

/// Intervals [t0, t1] of the samples where no foot is in contact (flight phases).
std::vector<std::pair<double, double>> FlightIntervals(const Trajectory& traj) {
  std::vector<std::pair<double, double>> out;
  bool in_flight = false;
  double start = 0;
  for (const auto& s : traj.samples) {
    bool any = false;
    for (const auto& f : s.feet) any = any || f.contact;
    if (!any && !in_flight) {
      in_flight = true;
      start = s.t;
    } else if (any && in_flight) {
      in_flight = false;
      out.emplace_back(start, s.t);
    }
  }
  if (in_flight) out.emplace_back(start, traj.samples.back().t);
  return out;
}

/// Stance intervals per foot: from phases.csv when present, else from the contact flags.
std::vector<std::vector<std::pair<double, double>>> StanceIntervals(const Trajectory& traj,
                                                                    size_t n_feet) {
  std::vector<std::vector<std::pair<double, double>>> out(n_feet);
  if (!traj.phases.empty()) {
    for (const auto& p : traj.phases) {
      if (p.contact && p.foot >= 0 && static_cast<size_t>(p.foot) < n_feet) {
        out[p.foot].emplace_back(p.t_start, p.t_end);
      }
    }
    return out;
  }
  for (size_t i = 0; i < n_feet; ++i) {
    bool in = false;
    double start = 0;
    for (const auto& s : traj.samples) {
      if (s.feet[i].contact && !in) {
        in = true;
        start = s.t;
      } else if (!s.feet[i].contact && in) {
        in = false;
        out[i].emplace_back(start, s.t);
      }
    }
    if (in) out[i].emplace_back(start, traj.samples.back().t);
  }
  return out;
}

std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

/// gnuplot's enhanced-text escaping for names such as "LF" or "gap_biped".
std::string Plain(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '_' || c == '^' || c == '{' || c == '}' || c == '@' || c == '&' || c == '~') {
      out += '\\';
    }
    out += c;
  }
  return out;
}

/// "0xRRGGBB" of a "#rrggbb" colour (gnuplot's `lc rgb variable` reads it as a number).
std::string HexNumber(const char* color) { return std::string("0x") + (color + 1); }

constexpr const char* kAllInContact = "#8c8c8c";  // CoM path while no foot swings
/// Colours of swing sets of more than one foot (trot, pace, bound: a pair swings), after the
/// feet's own colours.
const char* kSetColors[] = {"#ff7f0e", "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#393b79",
                            "#637939", "#843c39"};

bool HasTopDown(const Problem& problem) {
  return problem.formulation == Formulation::kZmpVertex ||
         problem.formulation == Formulation::kZmpFootholds;
}

/// The top-down plot (thesis Fig. 4.5 / 3.5): appends its data blocks to `data` (from index
/// `first_index` on) and its commands to `s`.
void AppendTopDown(const Problem& problem, const Trajectory& traj, int first_index,
                   const std::string& D, const std::string& title_suffix,
                   const std::string& out_file, std::string* data, std::string* s) {
  const size_t n_feet = traj.foot_names.size();
  char buf[96];
  auto row = [&](double x, double y, const std::string& extra = "") {
    std::snprintf(buf, sizeof(buf), "%.7g %.7g", x, y);
    *data += buf + (extra.empty() ? "" : " " + extra) + "\n";
  };
  auto end_index = [&] { *data += "\n\n"; };
  int index = first_index;
  Eigen::Vector2d lo = traj.samples.front().base_pos.head<2>(), hi = lo;
  auto extend = [&](const Eigen::Vector2d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  // The feet that swing, as in thesis Fig. 3.5 / 4.5: "" (all in contact), "LF", "LF+RH".
  // One foot: its colour; several: a colour per set, in the order they first appear.
  struct SwingSet {
    std::string name;
    std::string color;
  };
  std::vector<SwingSet> sets;  // in the order of appearance
  auto swing_of = [&](const TrajectorySample& smp) {
    std::string name, color = kAllInContact;
    int n = 0, foot = -1;
    for (size_t i = 0; i < smp.feet.size(); ++i) {
      if (smp.feet[i].contact) continue;
      name += (n++ ? "+" : "") + traj.foot_names[i];
      foot = static_cast<int>(i);
    }
    size_t k = 0, n_multi = 0;
    for (; k < sets.size() && sets[k].name != name; ++k) {
      if (sets[k].name.find('+') != std::string::npos) ++n_multi;
    }
    if (k == sets.size()) {
      if (n == 1) color = FootColor(foot);
      if (n > 1) color = kSetColors[n_multi % 8];
      sets.push_back({name, color});
    }
    return k;
  };

  // Support polygons: one per run of samples with the same feet in contact at the same places
  // (a swinging foot moving does not change it). A closed outline per sub-block.
  const int idx_poly = index++;
  int n_polygons = 0;
  {
    std::vector<Eigen::Vector2d> last;
    bool first = true;
    for (const auto& smp : traj.samples) {
      const std::vector<Eigen::Vector2d> poly = SupportPolygon(problem.robot.foot_vertices, smp);
      bool same = !first && poly.size() == last.size();
      for (size_t k = 0; same && k < poly.size(); ++k) same = (poly[k] - last[k]).norm() < 1e-4;
      first = false;
      if (same || poly.empty()) continue;
      last = poly;
      const std::string color = HexNumber(sets[swing_of(smp)].color.c_str());
      if (n_polygons++ > 0) *data += "\n";
      for (size_t k = 0; k <= poly.size(); ++k) {
        const Eigen::Vector2d& p = poly[k % poly.size()];
        row(p.x(), p.y(), color);
        extend(p);
      }
    }
    if (n_polygons == 0) row(NAN, NAN, "0");
    end_index();
  }

  // CoM path, one sub-block per run of the same swinging feet (joined at the switch).
  const int idx_com = index++;
  {
    size_t current = static_cast<size_t>(-1);
    const TrajectorySample* prev = nullptr;
    for (const auto& smp : traj.samples) {
      const size_t sw = swing_of(smp);
      if (sw != current) {
        if (prev) {  // close the previous run at this sample, open the next at it too
          row(smp.base_pos.x(), smp.base_pos.y(), HexNumber(sets[current].color.c_str()));
          *data += "\n";
        }
        current = sw;
      }
      row(smp.base_pos.x(), smp.base_pos.y(), HexNumber(sets[current].color.c_str()));
      extend(smp.base_pos.head<2>());
      prev = &smp;
    }
    end_index();
  }

  // CoP every sample; the ZMP (zmp_footholds) every 0.1 s.
  const bool has_cop = traj.samples.front().has_cop;
  const bool has_zmp = traj.samples.front().has_zmp;
  const int idx_cop = index++;
  for (const auto& smp : traj.samples) {
    row(smp.cop.x(), smp.cop.y());
    if (has_cop) extend(smp.cop);
  }
  end_index();
  const int idx_zmp = index++;
  {
    double next = traj.samples.front().t;
    for (const auto& smp : traj.samples) {
      if (smp.t + 1e-9 < next) continue;
      row(smp.zmp.x(), smp.zmp.y());
      next += 0.1;
    }
  }
  end_index();

  // Footholds: the first stance of each foot is its initial foothold, the others are planned.
  const int idx_initial = index++, idx_planned = idx_initial + 1;
  std::string initial, planned;
  std::vector<bool> seen(n_feet, false);
  std::vector<Eigen::Vector2d> initial_xy(n_feet, Eigen::Vector2d::Zero());
  for (const PhaseRecord& ph : traj.phases) {
    if (!ph.contact || ph.foot < 0 || static_cast<size_t>(ph.foot) >= n_feet) continue;
    std::snprintf(buf, sizeof(buf), "%.7g %.7g %s\n", ph.foothold.x(), ph.foothold.y(),
                  HexNumber(FootColor(ph.foot)).c_str());
    extend(ph.foothold.head<2>());
    if (!seen[ph.foot]) {
      seen[ph.foot] = true;
      initial_xy[ph.foot] = ph.foothold.head<2>();
      initial += buf;
    } else {
      planned += buf;
    }
  }
  if (traj.phases.empty()) {  // no phases.csv: the feet at the start
    for (size_t i = 0; i < n_feet; ++i) {
      const Eigen::Vector2d p = traj.samples.front().feet[i].pos.head<2>();
      std::snprintf(buf, sizeof(buf), "%.7g %.7g %s\n", p.x(), p.y(),
                    HexNumber(FootColor(i)).c_str());
      initial += buf;
      seen[i] = true;
      initial_xy[i] = p;
      extend(p);
    }
  }
  *data += (initial.empty() ? "NaN NaN 0\n" : initial) + "\n\n";
  *data += (planned.empty() ? "NaN NaN 0\n" : planned) + "\n\n";

  // Equal scales: ranges with a margin, the picture's height from their aspect.
  const double pad = 0.08 * std::max({hi.x() - lo.x(), hi.y() - lo.y(), 0.2});
  lo -= Eigen::Vector2d(pad, pad);
  hi += Eigen::Vector2d(pad, pad);
  const double aspect = (hi.y() - lo.y()) / (hi.x() - lo.x());
  // About 880 px of plot width (left and right margins), title and x label ~110 px, the key
  // under the plot ~28 px a row of three entries.
  const int key_entries = 5 + (has_zmp ? 1 : 0) + static_cast<int>(sets.size());
  const int key_rows = (key_entries + 2) / 3;
  const int height =
      std::clamp(static_cast<int>(880 * aspect) + 120 + 28 * key_rows + 20, 420, 1400);

  *s += "set terminal pngcairo size 1000," + std::to_string(height) +
        " enhanced font 'DejaVu Sans,11' linewidth 1.4\n";
  *s += "set output " + Quote(out_file) + "\n";
  *s += "unset object\nunset label\nunset multiplot\n";
  *s += "set title 'Top view: CoM, " + std::string(has_zmp ? "ZMP" : "CoP") +
        " and support polygons: " + title_suffix + "'\n";
  *s += "set size ratio -1\nset grid xtics ytics mxtics mytics lc rgb '#d0d0d0' lw 0.8\n";
  *s += "set xrange [" + Num(lo.x()) + ":" + Num(hi.x()) + "]\nset yrange [" + Num(lo.y()) +
        ":" + Num(hi.y()) + "]\n";
  *s += "set xtics auto\nset ytics auto\nset mxtics 2\nset mytics 2\n";
  *s += "set xlabel 'x [m]'\nset ylabel 'y [m]'\n";
  *s += "set key outside bottom center horizontal maxcols 3 box opaque spacing 1.3 width 2\n";
  *s += "set lmargin 9\nset rmargin 3\n";
  for (size_t i = 0; i < n_feet; ++i) {
    if (!seen[i]) continue;
    *s += "set label " + std::to_string(i + 1) + " " + Quote(Plain(traj.foot_names[i])) +
          " at " + Num(initial_xy[i].x()) + "," + Num(initial_xy[i].y()) +
          " offset 1.2,1.0 textcolor rgb '" + FootColor(i) + "' front\n";
  }
  auto idx = [&](int k) { return D + " index " + std::to_string(k); };
  std::vector<std::string> clauses;
  // Many overlapping areas (long walks) get a lighter fill.
  const std::string fill = n_polygons > 16 ? "0.06" : "0.10";
  clauses.push_back(idx(idx_poly) +
                    " using 1:2:3 with filledcurves closed lc rgb variable fs transparent solid " +
                    fill + " noborder notitle");
  clauses.push_back(idx(idx_poly) + " using 1:2:3 with lines lw 1 lc rgb variable notitle");
  clauses.push_back(std::string("NaN with filledcurves lc rgb '") + kAllInContact +
                    "' fs transparent solid 0.25 border lc rgb '" + kAllInContact +
                    "' t 'support polygons (colour: swinging feet)'");
  if (has_cop) {
    clauses.push_back(idx(idx_cop) +
                      " using 1:2 with points pt 7 ps 0.35 lc rgb '#d62728' t 'CoP (every "
                      "sample)'");
  }
  if (has_zmp) {
    clauses.push_back(idx(idx_zmp) +
                      " using 1:2 with points pt 6 ps 1.0 lw 1.2 lc rgb '#7f0000' t 'ZMP of the "
                      "LIPM (every 0.1 s)'");
  }
  clauses.push_back(idx(idx_com) + " using 1:2:3 with lines lw 3 lc rgb variable notitle");
  for (const SwingSet& set : sets) {
    const std::string what =
        set.name.empty() ? "all feet in contact"
                         : Plain(set.name) + (set.name.find('+') == std::string::npos
                                                  ? " swings"
                                                  : " swing");
    clauses.push_back("NaN with lines lw 3 lc rgb '" + set.color + "' t " +
                      Quote("CoM, " + what));
  }
  clauses.push_back(idx(idx_initial) +
                    " using 1:2:3 with points pt 5 ps 1.6 lc rgb variable notitle");
  clauses.push_back(idx(idx_planned) +
                    " using 1:2:3 with points pt 6 ps 2.0 lw 2 lc rgb variable notitle");
  clauses.push_back("NaN with points pt 5 ps 1.6 lc rgb '#444444' t 'initial footholds'");
  clauses.push_back("NaN with points pt 6 ps 2.0 lw 2 lc rgb '#444444' t 'planned footholds'");
  *s += "plot ";
  for (size_t k = 0; k < clauses.size(); ++k) {
    *s += (k ? ", \\\n     " : "") + clauses[k];
  }
  *s += "\n";
  *s += "unset label\nset size noratio\nunset mxtics\nunset mytics\n"
        "unset lmargin\nunset rmargin\n";
}

}  // namespace

std::vector<std::string> PlotNames() {
  return {"gait.png", "base.png", "foot_heights.png", "forces.png", "base_acceleration.png"};
}

std::vector<std::string> PlotNames(const Problem& problem) {
  std::vector<std::string> names = PlotNames();
  if (HasTopDown(problem)) names.push_back("topdown.png");
  return names;
}

PlotScript MakePlotScript(const Problem& problem, const Trajectory& traj,
                          const std::string& data_file, const std::string& out_prefix,
                          const std::string& out_suffix) {
  if (traj.samples.empty()) throw std::invalid_argument("plots: the trajectory has no samples");
  const size_t n_feet = traj.foot_names.size();
  const auto terrain = MakeTerrain(problem.terrain);
  const double m = problem.robot.mass;
  const double t0 = traj.samples.front().t, t1 = traj.samples.back().t;

  // Data: block 0 = samples; block 1 = dynamics nodes (t, planned acc x y z).
  std::string data = "# t base_xyz rpy_deg acc_planned_xyz acc_from_forces_xyz then per foot: "
                     "z terrain_h fx fy fz contact\n";
  char buf[64];
  auto put = [&](double v) {
    std::snprintf(buf, sizeof(buf), " %.7g", v);
    data += buf;
  };
  for (const auto& s : traj.samples) {
    put(s.t);
    for (int k = 0; k < 3; ++k) put(s.base_pos[k]);
    for (int k = 0; k < 3; ++k) put(s.base_rpy[k] * kRadToDeg);
    for (int k = 0; k < 3; ++k) put(s.base_lin_acc[k]);
    Eigen::Vector3d f_sum = Eigen::Vector3d::Zero();
    for (const auto& f : s.feet) f_sum += f.force;
    const Eigen::Vector3d implied = f_sum / m - Eigen::Vector3d(0, 0, kGravity);
    for (int k = 0; k < 3; ++k) put(implied[k]);
    for (const auto& f : s.feet) {
      put(f.pos.z());
      put(terrain->Height(f.pos.x(), f.pos.y()));
      for (int k = 0; k < 3; ++k) put(f.force[k]);
      put(f.contact ? 1 : 0);
    }
    data += "\n";
  }
  data += "\n\n";
  const double dt_dyn = problem.discretization.dt_dynamics;
  if (dt_dyn > 0) {
    for (int k = 0;; ++k) {
      const double t = t0 + k * dt_dyn;
      if (t > t1 + 1e-9) break;
      // nearest sample (the nodes lie on the sample grid for the usual dt values)
      size_t best = 0;
      for (size_t i = 0; i < traj.samples.size(); ++i) {
        if (std::abs(traj.samples[i].t - t) < std::abs(traj.samples[best].t - t)) best = i;
      }
      put(t);
      for (int j = 0; j < 3; ++j) put(traj.samples[best].base_lin_acc[j]);
      data += "\n";
    }
  } else {
    data += " 0 0 0 0\n";
  }

  const auto flights = FlightIntervals(traj);
  const auto stances = StanceIntervals(traj, n_feet);
  const std::string title_suffix = Plain(problem.name) + " ({/:Italic " +
                                   Plain(problem.robot.name) + "} on " +
                                   Plain(TerrainTypeName(problem.terrain.type)) + ")";
  const std::string D = Quote(data_file);
  std::string s;
  auto terminal = [&](int w, int h, const std::string& name) {
    s += "set terminal pngcairo size " + std::to_string(w) + "," + std::to_string(h) +
         " enhanced font 'DejaVu Sans,11' linewidth 1.4\n";
    s += "set output " + Quote(out_prefix + name + out_suffix) + "\n";
  };
  auto shade_flights = [&](const std::string& color) {
    int id = 100;
    for (const auto& f : flights) {
      s += "set object " + std::to_string(id++) + " rect from " + Num(f.first) +
           ", graph 0 to " + Num(f.second) + ", graph 1 behind fc rgb '" + color +
           "' fs solid 1.0 noborder\n";
    }
  };
  auto shade_stance = [&](size_t foot) {
    int id = 200;
    for (const auto& st : stances[foot]) {
      s += "set object " + std::to_string(id++) + " rect from " + Num(st.first) +
           ", graph 0 to " + Num(st.second) + ", graph 1 behind fc rgb '#ececec' fs solid 1.0 "
           "noborder\n";
    }
  };
  auto clear_objects = [&]() { s += "unset object\n"; };
  const int foot_base = 14;  // first per-foot column
  auto col = [&](size_t foot, int k) { return std::to_string(foot_base + 6 * foot + k); };

  s += "set datafile commentschars '#'\n";
  s += "set grid xtics ytics lc rgb '#d0d0d0' lw 0.8\n";
  s += "set border lw 1.0\n";
  s += "set key outside right top box opaque spacing 1.3\n";
  s += "set xrange [" + Num(t0) + ":" + Num(t1) + "]\n";
  s += "set mxtics 2\n";

  // 1. Gait diagram.
  terminal(1000, 120 + 60 * static_cast<int>(n_feet), "gait");
  s += "set title 'Contact schedule (bars: stance; orange: flight phase): " + title_suffix +
       "'\n";
  s += "set xlabel 'time t [s]'\n";
  s += "set yrange [-0.6:" + Num(n_feet - 0.4) + "]\n";
  s += "set ytics (";
  for (size_t i = 0; i < n_feet; ++i) {
    s += (i ? ", " : "") + Quote(Plain(traj.foot_names[i])) + " " +
         std::to_string(n_feet - 1 - i);
  }
  s += ")\nset grid noytics\nunset key\n";
  shade_flights("#fde2c8");
  {
    int id = 1;
    for (size_t i = 0; i < n_feet; ++i) {
      const double y = static_cast<double>(n_feet - 1 - i);
      for (const auto& st : stances[i]) {
        s += "set object " + std::to_string(id++) + " rect from " + Num(st.first) + "," +
             Num(y - 0.32) + " to " + Num(st.second) + "," + Num(y + 0.32) + " fc rgb '" +
             FootColor(i) + "' fs solid 0.85 border lc rgb '#333333'\n";
      }
    }
  }
  s += "plot NaN notitle\n";
  clear_objects();
  s += "set grid xtics ytics\nset key outside right top box opaque spacing 1.3\n"
       "set autoscale y\nset ytics auto\n";

  // 2. Base position and orientation.
  terminal(1000, 700, "base");
  s += "set multiplot layout 2,1 title 'Base motion: " + title_suffix + "'\n";
  s += "set title ''\nunset xlabel\nset ylabel 'position [m]'\n";
  shade_flights("#fdf0e2");
  s += "plot " + D + " index 0 using 1:2 w l lw 2 lc rgb '#1f77b4' t 'x', '' index 0 using 1:3 "
       "w l lw 2 lc rgb '#2ca02c' t 'y', '' index 0 using 1:4 w l lw 2 lc rgb '#d62728' t 'z'\n";
  s += "set xlabel 'time t [s]'\nset ylabel 'orientation [deg]'\n";
  s += "plot " + D + " index 0 using 1:5 w l lw 2 lc rgb '#1f77b4' t 'roll', '' index 0 using "
       "1:6 w l lw 2 lc rgb '#2ca02c' t 'pitch', '' index 0 using 1:7 w l lw 2 lc rgb '#d62728' "
       "t 'yaw'\n";
  s += "unset multiplot\n";
  clear_objects();

  // 3. Foot heights with the terrain under each foot.
  const int panel_h = 190;
  terminal(1000, 90 + panel_h * static_cast<int>(n_feet), "foot_heights");
  s += "set multiplot layout " + std::to_string(n_feet) + ",1 title 'Foot height and terrain "
       "height under the foot (grey: stance): " + title_suffix + "'\n";
  for (size_t i = 0; i < n_feet; ++i) {
    clear_objects();
    shade_stance(i);
    s += (i + 1 == n_feet ? "set xlabel 'time t [s]'\n" : "unset xlabel\n");
    s += "set ylabel " + Quote(Plain(traj.foot_names[i]) + " z [m]") + "\n";
    s += "plot " + D + " index 0 using 1:" + col(i, 0) + " w l lw 2 lc rgb '" + FootColor(i) +
         "' t 'foot', '' index 0 using 1:" + col(i, 1) +
         " w l lw 1.5 dt 2 lc rgb '#444444' t 'terrain'\n";
  }
  s += "unset multiplot\n";
  clear_objects();

  // 4. Contact forces.
  terminal(1000, 90 + panel_h * static_cast<int>(n_feet), "forces");
  s += "set multiplot layout " + std::to_string(n_feet) +
       ",1 title 'Contact forces on the feet, world frame (grey: stance): " + title_suffix + "'\n";
  for (size_t i = 0; i < n_feet; ++i) {
    clear_objects();
    shade_stance(i);
    s += (i + 1 == n_feet ? "set xlabel 'time t [s]'\n" : "unset xlabel\n");
    s += "set ylabel " + Quote(Plain(traj.foot_names[i]) + " force [N]") + "\n";
    s += "plot " + D + " index 0 using 1:" + col(i, 2) +
         " w l lw 1.5 lc rgb '#1f77b4' t 'f_x', '' index 0 using 1:" + col(i, 3) +
         " w l lw 1.5 lc rgb '#2ca02c' t 'f_y', '' index 0 using 1:" + col(i, 4) +
         " w l lw 2 lc rgb '#d62728' t 'f_z'\n";
  }
  s += "unset multiplot\n";
  clear_objects();

  // 5. Planned vs force-implied base linear acceleration (thesis Fig. 5.6), per axis.
  terminal(1000, 800, "base_acceleration");
  s += "set multiplot layout 3,1 title 'Base acceleration, planned vs m^{-1} {/Symbol S} f - g "
       "(dots: dynamics nodes): " + title_suffix + "'\n";
  const char* axes[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    clear_objects();
    shade_flights("#fdf0e2");
    s += (k == 2 ? "set xlabel 'time t [s]'\n" : "unset xlabel\n");
    s += std::string("set ylabel '") + "{/:Italic a}_" + axes[k] + " [m/s^2]'\n";
    s += "plot " + D + " index 0 using 1:" + std::to_string(8 + k) +
         " w l lw 2 lc rgb '#111111' t 'planned', '' index 0 using 1:" + std::to_string(11 + k) +
         " w l lw 1.8 dt 2 lc rgb '#d62728' t 'from forces', '' index 1 using 1:" +
         std::to_string(2 + k) + " w p pt 7 ps 0.6 lc rgb '#d62728' t 'nodes'\n";
  }
  s += "unset multiplot\n";

  // 6. Top view (zmp_vertex, zmp_footholds): thesis Fig. 4.5 / 3.5.
  if (HasTopDown(problem)) {
    data += "\n\n";  // end of index 1
    AppendTopDown(problem, traj, 2, D, title_suffix, out_prefix + "topdown" + out_suffix, &data,
                  &s);
  }
  s += "unset output\n";
  return {data, s};
}

PlotReport WritePlots(const std::string& dir, const Problem& problem, const Trajectory& traj) {
  const auto start = std::chrono::steady_clock::now();
  PlotReport report;
  if (FindProgram("gnuplot").empty()) {
    report.warnings.push_back(
        "the gnuplot program was not found in PATH (Debian package gnuplot-nox): no plots were "
        "written");
    return report;
  }
  const fs::path plots = fs::path(dir) / "plots";
  fs::create_directories(plots);
  const std::string tag = ".tmp." + std::to_string(getpid());
  const fs::path data_file = plots / ("plot_data" + tag + ".dat");
  const fs::path script_file = plots / ("plot" + tag + ".gp");
  const PlotScript ps = MakePlotScript(problem, traj, data_file.string(),
                                       (plots / "").string(), ".png" + tag);
  WriteFileAtomic(data_file.string(), ps.data);
  WriteFileAtomic(script_file.string(), ps.script);
  const ProgramResult r = RunProgram({"gnuplot", script_file.string()});
  fs::remove(data_file);
  fs::remove(script_file);
  std::string problems;
  for (const std::string& name : PlotNames(problem)) {
    const fs::path tmp = plots / (name.substr(0, name.size() - 4) + ".png" + tag);
    std::error_code ec;
    const bool made = r.started && r.exit_code == 0 && fs::is_regular_file(tmp, ec) &&
                      fs::file_size(tmp, ec) > 0;
    if (made) {
      fs::rename(tmp, plots / name);
      report.written.push_back("plots/" + name);
    } else {
      fs::remove(tmp, ec);
      problems += (problems.empty() ? "" : ", ") + name;
    }
  }
  if (!problems.empty()) {
    std::string out = r.output;
    if (out.size() > 600) out = "..." + out.substr(out.size() - 600);
    const std::string how =
        r.started ? "exited with " + std::to_string(r.exit_code) : "did not start";
    report.warnings.push_back("plots not written (" + problems + "): gnuplot " + how +
                              (out.empty() ? "" : ": " + out));
  }
  report.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace towr
