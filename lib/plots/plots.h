#pragma once
// Plots of a solved motion as PNG (SPEC §8 plots/): drawn by gnuplot (pngcairo terminal), run as
// a separate program. The numbers come from the trajectory and the problem only.
#include <string>
#include <vector>

#include "output/trajectory.h"
#include "problem/problem.h"

namespace towr {

struct PlotReport {
  std::vector<std::string> written;   ///< file names in the plots folder
  std::vector<std::string> warnings;  ///< e.g. gnuplot missing: no plots were written
  double seconds = 0;                 ///< [s] wall time
};

/// The plots written, in order (file names in `dir`/plots):
///   gait.png               contact per foot over time (stance bars), flight phases shaded
///   base.png               base position x, y, z [m] and roll, pitch, yaw [deg]
///   foot_heights.png       each foot's height and the terrain height under it
///   forces.png             contact force x, y, z per foot [N]
///   base_acceleration.png  planned base acceleration vs the one the forces imply,
///                          m^-1 sum f - g per axis (thesis Fig. 5.6), dynamics nodes marked
std::vector<std::string> PlotNames();

/// The plots written for `problem`: PlotNames(), and for the formulations zmp_vertex and
/// zmp_footholds also
///   topdown.png            top view (thesis Fig. 4.5 / 3.5): CoM path (zmp_footholds: coloured
///                          by the swinging foot), CoP points (and the ZMP), support polygons,
///                          initial and planned footholds; equal scales in x and y
std::vector<std::string> PlotNames(const Problem& problem);

/// Writes `dir`/plots/*.png, the names of PlotNames(problem) (the folder is created). Each PNG is written under a temporary name
/// and renamed. Without the gnuplot program (Debian package gnuplot-nox) nothing is written and
/// a warning says so. Throws std::runtime_error on file-system errors.
PlotReport WritePlots(const std::string& dir, const Problem& problem, const Trajectory& traj);

/// The gnuplot script and data for the plots (exposed for tests): `data_file` is the name the
/// script reads the data from; `out_prefix` is prepended to every PNG name.
struct PlotScript {
  std::string data;    ///< whitespace-separated columns, one row per trajectory sample
  std::string script;  ///< gnuplot commands
};
PlotScript MakePlotScript(const Problem& problem, const Trajectory& traj,
                          const std::string& data_file, const std::string& out_prefix,
                          const std::string& out_suffix);

}  // namespace towr
