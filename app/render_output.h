#pragma once
// Rendering a result directory from the CLI (render and solve): frames, video, plots, and the
// report lines. Shared by cmd_render.cc and cmd_solve.cc.
#include <iosfwd>
#include <string>

#include "output/trajectory.h"
#include "problem/problem.h"
#include "render/render_motion.h"

namespace towr::app {

struct RenderRequest {
  bool frames = true;
  bool video = true;
  bool plots = true;
  int width = 960;
  int height = 540;
  double fps = 30;
  CameraView view = CameraView::kThreeQuarter;
  int msaa_samples = 1;     ///< 4: anti-aliased (slower)
  bool draw_only = false;   ///< benchmark: draw every frame, write nothing
  std::string status_note;  ///< shown on the frames (e.g. not converged)
  bool progress = false;    ///< a "rendering k/n" line on stderr (terminal)
};

/// Renders into `dir` and prints what was written (and warnings) to `out`/stderr. Returns
/// kExitOk, or kExitInternal if rendering failed (the message is printed). Missing ffmpeg or
/// gnuplot are warnings, not failures.
int RenderOutputs(const std::string& dir, const Problem& problem, const Trajectory& trajectory,
                  const RenderRequest& request, std::ostream& out, bool quiet);

/// "NOT CONVERGED (status)" / "converged, but FAILED the physics check" / "" from a summary.
std::string StatusNote(bool converged, const std::string& status, bool verify_passed);

}  // namespace towr::app
