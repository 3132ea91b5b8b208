#pragma once
// Rendering a solved result: frames/NNNNNN.png, motion.mp4, motion.gif (SPEC §8, §9).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "output/trajectory.h"
#include "problem/problem.h"
#include "render/image.h"
#include "render/scene.h"

namespace towr {

struct RenderOptions {
  bool frames = true;        ///< keep frames/NNNNNN.png
  bool video = true;         ///< write motion.mp4 and motion.gif (needs the ffmpeg program)
  int width = 960;           ///< [px] even
  int height = 540;          ///< [px] even
  double fps = 30;           ///< [1/s]
  CameraView view = CameraView::kThreeQuarter;
  /// Multisample anti-aliasing (1 = off). 4x costs ~2.5x the drawing time on llvmpipe, so it is
  /// off by default (the fps target of issue 4); `render --antialias` turns it on.
  int msaa_samples = 1;
  /// Draw (and label) every frame but write nothing: the drawing benchmark. frames/video are
  /// ignored.
  bool draw_only = false;
  std::string status_note;   ///< shown on every frame if not empty (e.g. "NOT CONVERGED")
  int gif_max_width = 480;   ///< [px] the GIF is scaled down to at most this width
  double gif_max_fps = 15;   ///< [1/s] and to at most this frame rate
};

struct RenderReport {
  int n_frames = 0;
  double draw_s = 0;   ///< [s] wall time of the OpenGL drawing (incl. read-back)
  double png_s = 0;    ///< [s] labels + waiting for the PNG writer / encoders (not overlapped)
  double video_s = 0;  ///< [s] from the last frame until both encoders have finished
  std::string renderer;     ///< GL_RENDERER, version, MSAA
  std::vector<std::string> written;   ///< files/folders written, relative to the directory
  std::vector<std::string> warnings;  ///< e.g. ffmpeg missing: the video was not written
};

/// The times of the frames: t_begin + k / fps for k = 0 .. floor((t_end - t_begin) fps + 1e-6).
std::vector<double> FrameTimes(double t_begin, double t_end, double fps);

/// Renders `trajectory` of `problem` into `dir` (which must exist). Frames are written to
/// dir/frames if `options.frames` (old NNNNNN.png files there are removed first). With
/// `options.video`, two ffmpeg processes (mp4, gif) started before the first frame are fed the
/// raw frames as they are drawn; the video files are written atomically. Without the ffmpeg program the frames are still written, a
/// warning says so, and a motion.mp4/.gif of an earlier rendering is removed.
/// `progress(done, total)` is called after every frame if given.
/// Throws std::runtime_error (OSMesa, mesh, file system) or std::invalid_argument (options).
RenderReport RenderMotion(const std::string& dir, const Problem& problem,
                          const Trajectory& trajectory, const RenderOptions& options,
                          const std::function<void(int, int)>& progress = nullptr);

/// Draws one frame at time t into `image` (used by RenderMotion, tests and the benchmark):
/// the 3D picture plus the labels (time, problem, legend).
class MotionRenderer {
 public:
  MotionRenderer(const Problem& problem, const Trajectory& trajectory, int width, int height,
                 CameraView view = CameraView::kThreeQuarter, int msaa_samples = 1);
  ~MotionRenderer();
  /// The 3D picture only.
  void Draw(double t, Image* image);
  /// The labels (time, problem, status note, legend) drawn into an image of frame time t.
  void Label(double t, Image* image, const std::string& status_note = "") const;
  /// Draw, then Label.
  void DrawLabelled(double t, Image* image, const std::string& status_note = "");
  const MotionScene& scene() const { return scene_; }
  std::string Description() const;
  /// Empty, or why labels are missing (font not found).
  std::string LabelWarning() const;

 private:
  MotionScene scene_;
  CameraView view_;
  SceneMeshHandles handles_;
  struct Gl;
  std::unique_ptr<Gl> gl_;
};

}  // namespace towr
