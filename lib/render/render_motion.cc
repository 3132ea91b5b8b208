#include "render/render_motion.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>
#include <memory>
#include <regex>
#include <stdexcept>

#include "render/gl_renderer.h"
#include "render/image.h"
#include "render/subprocess.h"

namespace towr {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point a) {
  return std::chrono::duration<double>(Clock::now() - a).count();
}

void Rgb8(const float c[3], uint8_t out[3]) {
  for (int k = 0; k < 3; ++k) out[k] = static_cast<uint8_t>(std::lround(255 * c[k]));
}

void FillRect(Image& img, int x0, int y0, int x1, int y1, const uint8_t c[3]) {
  for (int y = std::max(0, y0); y < std::min(img.height, y1); ++y) {
    for (int x = std::max(0, x0); x < std::min(img.width, x1); ++x) {
      uint8_t* p = img.Pixel(x, y);
      p[0] = c[0];
      p[1] = c[1];
      p[2] = c[2];
    }
  }
}

std::string FrameName(int k) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06d.png", k);
  return name;
}

std::string FormatNumber(double v, const char* fmt) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), fmt, v);
  return buf;
}

}  // namespace

std::vector<double> FrameTimes(double t_begin, double t_end, double fps) {
  if (!(fps > 0)) throw std::invalid_argument("fps must be > 0");
  std::vector<double> times;
  const int n = static_cast<int>(std::floor((t_end - t_begin) * fps + 1e-6));
  for (int k = 0; k <= n; ++k) times.push_back(t_begin + k / fps);
  return times;
}

struct MotionRenderer::Gl {
  FrameRenderer renderer;
  TextPainter text;
  Gl(int w, int h, int samples) : renderer(w, h, samples) {}
};

MotionRenderer::MotionRenderer(const Problem& problem, const Trajectory& trajectory, int width,
                               int height, CameraView view, int msaa_samples)
    : scene_(problem, trajectory), view_(view), gl_(new Gl(width, height, msaa_samples)) {
  const std::vector<const TriMesh*> meshes = scene_.Meshes();
  int* fields[] = {&handles_.terrain, &handles_.body,   &handles_.com_path, &handles_.footholds,
                   &handles_.sphere,  &handles_.cylinder, &handles_.cone, &handles_.triangle};
  for (size_t i = 0; i < meshes.size(); ++i) *fields[i] = gl_->renderer.AddMesh(*meshes[i]);
}

MotionRenderer::~MotionRenderer() = default;

std::string MotionRenderer::Description() const { return gl_->renderer.Description(); }

std::string MotionRenderer::LabelWarning() const {
  return gl_->text.ok() ? "" : gl_->text.error() + ": frames have no labels";
}

void MotionRenderer::Draw(double t, Image* image) {
  gl_->renderer.Render(scene_.FrameAt(t, view_, handles_), image);
}

void MotionRenderer::DrawLabelled(double t, Image* image, const std::string& status_note) {
  Draw(t, image);
  Label(t, image, status_note);
}

void MotionRenderer::Label(double t, Image* image, const std::string& status_note) const {
  const TextPainter& text = gl_->text;
  if (!text.ok()) return;
  Image& img = *image;
  const int H = img.height;
  const int big = std::max(12, H / 24), small = std::max(10, H / 40);
  const uint8_t ink[3] = {25, 28, 34};
  const double t_total = scene_.t_end();
  const std::string time_label = "t = " + FormatNumber(t, "%.2f") + " s  / " +
                                 FormatNumber(t_total, "%.2f") + " s";
  const int margin = std::max(6, H / 45);
  int y = margin + big;
  text.Draw(img, margin, y, time_label, big, ink, true);
  const Problem& p = scene_.problem();
  const std::string line2 = p.name + "  -  " + p.robot.name + " on " +
                            TerrainTypeName(p.terrain.type) + ", " +
                            FormulationName(p.formulation);
  y += small + margin;
  text.Draw(img, margin, y, line2, small, ink, true);
  if (!status_note.empty()) {
    const uint8_t red[3] = {200, 20, 20};
    y += small + margin;
    text.Draw(img, margin, y, status_note, small, red, true);
  }

  // Legend, bottom left: colour swatch + meaning.
  struct Entry {
    const float* color;
    const char* label;
  };
  const Entry entries[] = {{SceneColors::kStanceFoot, "foot in contact"},
                           {SceneColors::kSwingFoot, "foot in swing"},
                           {SceneColors::kForce, "contact force (weight = standing height)"},
                           {SceneColors::kFoothold, "foothold"},
                           {SceneColors::kComPath, "base (CoM) path"}};
  auto draw_row = [&](const Entry* begin, const Entry* end, int ly) {
    int x = margin;
    for (const Entry* e = begin; e != end; ++e) {
      uint8_t c[3];
      Rgb8(e->color, c);
      const int sw = small;
      const uint8_t frame[3] = {40, 40, 40};
      FillRect(img, x - 1, ly - sw - 1, x + sw + 1, ly + 1, frame);
      FillRect(img, x, ly - sw, x + sw, ly, c);
      x += sw + small / 2;
      x += text.Draw(img, x, ly - small / 6, e->label, small, ink, true) + small;
      if (x > img.width - 10 * small) break;
    }
  };
  draw_row(std::begin(entries), std::end(entries), H - margin);
  // zmp_* results: a second row for the support polygon and the CoP (scene.cc draws them).
  if (scene_.trajectory().samples.front().has_cop) {
    const Entry zmp_entries[] = {{SceneColors::kSupportFill, "support polygon (stance feet)"},
                                 {SceneColors::kCop, "CoP"}};
    draw_row(std::begin(zmp_entries), std::end(zmp_entries), H - 2 * margin - small);
  }
}

RenderReport RenderMotion(const std::string& dir, const Problem& problem,
                          const Trajectory& trajectory, const RenderOptions& options,
                          const std::function<void(int, int)>& progress) {
  if (options.width <= 0 || options.height <= 0 || options.width % 2 || options.height % 2) {
    throw std::invalid_argument("frame size must be positive and even (H.264), got " +
                                std::to_string(options.width) + "x" +
                                std::to_string(options.height));
  }
  RenderReport report;
  if (options.draw_only) {
    MotionRenderer renderer(problem, trajectory, options.width, options.height, options.view,
                            options.msaa_samples);
    report.renderer = renderer.Description();
    const MotionScene& scene = renderer.scene();
    Image img;
    for (const double t : FrameTimes(scene.t_begin(), scene.t_end(), options.fps)) {
      const auto t0 = Clock::now();
      renderer.Draw(t, &img);
      report.draw_s += Seconds(t0);
      const auto t1 = Clock::now();
      renderer.Label(t, &img, options.status_note);
      report.png_s += Seconds(t1);
      ++report.n_frames;
    }
    return report;
  }
  if (!options.frames && !options.video) return report;
  const fs::path out(dir);
  const fs::path frames_dir = out / "frames";
  if (options.frames) {
    fs::create_directories(frames_dir);
    // Remove the frames of an earlier rendering (another fps leaves a different count).
    static const std::regex kFrameFile("[0-9]{6}\\.png");
    for (const auto& entry : fs::directory_iterator(frames_dir)) {
      if (entry.is_regular_file() &&
          std::regex_match(entry.path().filename().string(), kFrameFile)) {
        fs::remove(entry.path());
      }
    }
  }

  MotionRenderer renderer(problem, trajectory, options.width, options.height, options.view,
                           options.msaa_samples);
  report.renderer = renderer.Description();
  if (const std::string w = renderer.LabelWarning(); !w.empty()) report.warnings.push_back(w);
  const MotionScene& scene = renderer.scene();
  const std::vector<double> times = FrameTimes(scene.t_begin(), scene.t_end(), options.fps);

  // The encoders run while the frames are drawn: they read raw RGB frames on their stdin.
  const std::string tag = ".tmp." + std::to_string(getpid());
  const std::string mp4_tmp = (out / ("motion" + tag + ".mp4")).string();
  const std::string gif_tmp = (out / ("motion" + tag + ".gif")).string();
  // Whatever happens, no temporary video file is left (declared before the encoders, so it
  // runs after they have been closed and waited for).
  struct RemoveOnExit {
    std::vector<std::string> paths;
    ~RemoveOnExit() {
      std::error_code ec;
      for (const auto& p : paths) fs::remove(p, ec);
    }
  } temporaries{{mp4_tmp, gif_tmp}};
  std::unique_ptr<ProgramInput> mp4, gif;
  bool mp4_fed = true, gif_fed = true;
  if (options.video) {
    if (FindProgram("ffmpeg").empty()) {
      // A video of an earlier rendering would no longer match the frames.
      std::error_code ec;
      fs::remove(out / "motion.mp4", ec);
      fs::remove(out / "motion.gif", ec);
      report.warnings.push_back(
          "the ffmpeg program was not found in PATH (Debian package ffmpeg): motion.mp4 and "
          "motion.gif were not written" +
          std::string(options.frames ? "; the frames are in frames/" : ""));
    } else {
      const std::string fps = FormatNumber(options.fps, "%.6g");
      const std::vector<std::string> input = {
          "ffmpeg", "-hide_banner", "-loglevel", "error", "-y", "-f", "rawvideo", "-pix_fmt",
          "rgb24", "-s", std::to_string(options.width) + "x" + std::to_string(options.height),
          "-framerate", fps, "-i", "-"};
      std::vector<std::string> mp4_args = input;
      mp4_args.insert(mp4_args.end(), {"-c:v", "libx264", "-preset", "superfast", "-crf", "20",
                                       "-pix_fmt", "yuv420p", "-movflags", "+faststart",
                                       "-f", "mp4", mp4_tmp});
      const double gif_fps = std::min(options.fps, options.gif_max_fps);
      const int gif_w = std::min(options.width, options.gif_max_width);
      const std::string filter = "fps=" + FormatNumber(gif_fps, "%.6g") + ",scale=" +
                                 std::to_string(gif_w) +
                                 ":-2:flags=lanczos,split[a][b];[a]palettegen=stats_mode=diff"
                                 "[p];[b][p]paletteuse=dither=bayer:bayer_scale=4";
      std::vector<std::string> gif_args = input;
      gif_args.insert(gif_args.end(), {"-vf", filter, "-loop", "0", "-f", "gif", gif_tmp});
      mp4 = std::make_unique<ProgramInput>(mp4_args);
      gif = std::make_unique<ProgramInput>(gif_args);
    }
  }

  // Drawing and labelling (this thread) overlap with the PNG encoding of the previous frame
  // and feeding it to the encoders (a second thread).
  Image images[2];
  std::future<void> pending;
  for (size_t k = 0; k < times.size(); ++k) {
    Image& img = images[k % 2];
    const auto t0 = Clock::now();
    renderer.Draw(times[k], &img);
    report.draw_s += Seconds(t0);
    const auto t1 = Clock::now();
    renderer.Label(times[k], &img, options.status_note);
    if (pending.valid()) pending.get();
    const std::string path = options.frames ? (frames_dir / FrameName(k)).string() : "";
    pending = std::async(std::launch::async, [&, path] {
      if (!path.empty()) WritePng(path, img, 1);
      if (mp4 && mp4_fed) mp4_fed = mp4->Write(img.rgb.data(), img.rgb.size());
      if (gif && gif_fed) gif_fed = gif->Write(img.rgb.data(), img.rgb.size());
    });
    report.png_s += Seconds(t1);
    if (progress) progress(static_cast<int>(k + 1), static_cast<int>(times.size()));
  }
  if (pending.valid()) pending.get();
  report.n_frames = static_cast<int>(times.size());
  if (options.frames) report.written.push_back("frames/ (" + std::to_string(times.size()) + ")");

  const auto t_video = Clock::now();
  auto finish = [&](std::unique_ptr<ProgramInput>& enc, const std::string& tmp,
                    const char* name) {
    if (!enc) return;
    const ProgramResult r = enc->Finish();
    std::error_code ec;
    if (r.started && r.exit_code == 0) {
      fs::rename(tmp, out / name);
      report.written.push_back(name);
      return;
    }
    fs::remove(tmp, ec);
    std::string msg = r.output;
    if (msg.size() > 600) msg = "..." + msg.substr(msg.size() - 600);
    report.warnings.push_back(std::string(name) + " was not written: ffmpeg " +
                              (r.started ? "exited with " + std::to_string(r.exit_code)
                                         : "did not start") +
                              (msg.empty() ? "" : ": " + msg));
  };
  finish(mp4, mp4_tmp, "motion.mp4");
  finish(gif, gif_tmp, "motion.gif");
  report.video_s = Seconds(t_video);
  return report;
}

}  // namespace towr
