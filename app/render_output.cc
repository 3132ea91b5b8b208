#include "render_output.h"

#include <unistd.h>

#include <cstdio>
#include <future>
#include <iostream>

#include "commands.h"
#include "plots/plots.h"

namespace towr::app {

std::string StatusNote(bool converged, const std::string& status, bool verify_passed) {
  if (!converged) return "NOT CONVERGED (" + status + ")";
  if (!verify_passed) return "converged, but FAILED the physics check (see summary.json)";
  return "";
}

int RenderOutputs(const std::string& dir, const Problem& problem, const Trajectory& trajectory,
                  const RenderRequest& request, std::ostream& out, bool quiet) {
  RenderOptions options;
  options.frames = request.frames;
  options.video = request.video;
  options.width = request.width;
  options.height = request.height;
  options.fps = request.fps;
  options.view = request.view;
  options.msaa_samples = request.msaa_samples;
  options.draw_only = request.draw_only;
  options.status_note = request.status_note;
  std::vector<std::string> written, warnings;
  char line[256];
  try {
    // The plots (a gnuplot child process) are made while the frames are drawn.
    std::future<PlotReport> plots;
    if (request.plots && !request.draw_only) {
      plots = std::async(std::launch::async,
                         [&] { return WritePlots(dir, problem, trajectory); });
    }
    if (request.frames || request.video || request.draw_only) {
      const bool show = request.progress && !quiet && isatty(fileno(stderr));
      const RenderReport r = RenderMotion(
          dir, problem, trajectory, options,
          show ? std::function<void(int, int)>([](int k, int n) {
            std::fprintf(stderr, "\rrendering frame %d/%d", k, n);
            if (k == n) std::fprintf(stderr, "\r\033[K");
            std::fflush(stderr);
          })
               : nullptr);
      written.insert(written.end(), r.written.begin(), r.written.end());
      warnings.insert(warnings.end(), r.warnings.begin(), r.warnings.end());
      if (!quiet) {
        std::snprintf(line, sizeof(line),
                      "render:      %d frames %dx%d at %g fps: draw %.2f s (%.0f frames/s), write "
                      "%.2f s, video %.2f s\n",
                      r.n_frames, options.width, options.height, options.fps, r.draw_s,
                      r.draw_s > 0 ? r.n_frames / r.draw_s : 0.0, r.png_s, r.video_s);
        out << line;
      }
    }
    if (plots.valid()) {
      const PlotReport p = plots.get();
      written.insert(written.end(), p.written.begin(), p.written.end());
      warnings.insert(warnings.end(), p.warnings.begin(), p.warnings.end());
    }
  } catch (const std::exception& e) {
    std::cerr << "error: rendering failed: " << e.what() << "\n";
    return kExitInternal;
  }
  if (!quiet) {
    std::string list;
    for (const auto& w : written) list += (list.empty() ? "" : ", ") + w;
    out << "rendered:    " << (list.empty() ? "nothing" : list) << "\n";
  }
  for (const auto& w : warnings) std::cerr << "warning: " << w << "\n";
  return kExitOk;
}

}  // namespace towr::app
