// towr-cli render DIR [--frames] [--video] [--plots] [--size WxH] [--fps F] [--view V]
// (Re)renders a result directory from its files alone: problem.yaml, trajectory.csv,
// phases.csv (optional) and summary.json (optional: its status is shown on the frames).
#include <filesystem>
#include <iostream>
#include <memory>
#include <regex>
#include <string>

#include "commands.h"
#include "output/writers.h"
#include "problem/problem_loader.h"
#include "render_output.h"
#include "verify/verify.h"

namespace towr::app {

namespace fs = std::filesystem;

namespace {

struct RenderCliOptions {
  std::string dir;
  bool frames = false;
  bool video = false;
  bool plots = false;
  std::string size;
  double fps = 0;
  std::string view = "three_quarter";
  bool antialias = false;
  bool draw_only = false;
  bool quiet = false;
};

}  // namespace

Command AddRenderCommand(CLI::App& parent) {
  auto opt = std::make_shared<RenderCliOptions>();
  CLI::App* sub = parent.add_subcommand(
      "render", "(Re)render a result directory: frames, motion.mp4/.gif, plots");
  sub->add_option("DIR", opt->dir, "Result directory (problem.yaml, trajectory.csv, ...)")
      ->required();
  sub->add_flag("--frames", opt->frames, "Write frames/NNNNNN.png");
  sub->add_flag("--video", opt->video, "Write motion.mp4 and motion.gif (ffmpeg)");
  sub->add_flag("--plots", opt->plots, "Write plots/*.png (gnuplot)");
  sub->add_option("--size", opt->size, "Frame size (even numbers; default output.render)")
      ->type_name("WxH");
  sub->add_option("--fps", opt->fps, "Frame rate (default output.render.fps)")
      ->check(CLI::PositiveNumber);
  std::string views;
  for (const auto& [v, name] : CameraViewNames()) views += (views.empty() ? "" : "|") + name;
  sub->add_option("--view", opt->view, "Camera: " + views + " (default three_quarter)")
      ->type_name("VIEW");
  sub->add_flag("--antialias", opt->antialias,
                "4x multisampling: smoother edges, about 2.5x the drawing time");
  sub->add_flag("--draw-only", opt->draw_only,
                "Benchmark: draw and label every frame, write nothing, report the timing");
  sub->add_flag("-q,--quiet", opt->quiet, "Print only warnings and errors");
  sub->footer(
      "Without --frames/--video/--plots: everything (frames and video as output.render.frames/\n"
      "video in problem.yaml say, and the plots). With any of them: only those (--video alone\n"
      "writes no PNG frames). Exit 0 done; 2 missing or bad files/options;\n"
      "3 rendering failed. Missing ffmpeg/gnuplot programs are warnings (exit 0).");

  return {sub, [opt] {
            const fs::path d(opt->dir);
            std::error_code ec;
            if (!fs::is_directory(d, ec)) return BadInput(opt->dir + ": no such result directory");
            const fs::path problem_file = d / "problem.yaml";
            const fs::path trajectory_file = d / "trajectory.csv";
            for (const fs::path& f : {problem_file, trajectory_file}) {
              if (!fs::is_regular_file(f, ec)) return BadInput(f.string() + ": missing");
            }
            const Problem problem = LoadProblem(problem_file.string());  // InputError -> 2
            RenderRequest req;
            const RenderConfig& rc = problem.output.render;
            const bool any = opt->frames || opt->video || opt->plots;
            req.frames = any ? opt->frames : rc.frames;
            req.video = any ? opt->video : rc.video;
            req.plots = any ? opt->plots : true;
            req.width = rc.width;
            req.height = rc.height;
            req.fps = opt->fps > 0 ? opt->fps : rc.fps;
            req.progress = true;
            req.msaa_samples = opt->antialias ? 4 : 1;
            req.draw_only = opt->draw_only;
            if (!opt->size.empty()) {
              static const std::regex kSize("([0-9]{1,5})x([0-9]{1,5})");
              std::smatch m;
              if (!std::regex_match(opt->size, m, kSize)) {
                return BadInput("--size: expected WxH, e.g. 1280x720, got '" + opt->size + "'");
              }
              req.width = std::stoi(m[1]);
              req.height = std::stoi(m[2]);
              if (req.width < 16 || req.height < 16 || req.width > 7680 || req.height > 4320 ||
                  req.width % 2 || req.height % 2) {
                return BadInput("--size: width and height must be even, 16..7680 x 16..4320 "
                                "(H.264 needs even sizes), got '" + opt->size + "'");
              }
            }
            bool view_ok = false;
            for (const auto& [v, name] : CameraViewNames()) {
              if (name == opt->view) {
                req.view = v;
                view_ok = true;
              }
            }
            if (!view_ok) {
              std::string views;
              for (const auto& [v, name] : CameraViewNames()) {
                views += (views.empty() ? "" : ", ") + name;
              }
              return BadInput("--view: expected one of " + views + ", got '" + opt->view + "'");
            }

            Trajectory trajectory;
            try {
              trajectory = ReadTrajectoryCsv(trajectory_file.string());
              std::vector<std::string> robot_feet;
              for (const auto& f : problem.robot.feet) robot_feet.push_back(f.name);
              if (trajectory.foot_names != robot_feet) {
                return BadInput(trajectory_file.string() +
                                ": the feet of the trajectory do not match the robot of " +
                                problem_file.string());
              }
              if (trajectory.samples.empty()) {
                return BadInput(trajectory_file.string() + ": no samples");
              }
              const fs::path phases_file = d / "phases.csv";
              if (fs::is_regular_file(phases_file, ec)) {
                trajectory.phases = ReadPhasesCsv(phases_file.string(), trajectory.foot_names);
              }
              const fs::path summary_file = d / "summary.json";
              if (fs::is_regular_file(summary_file, ec)) {
                VerifyReport verify;
                verify.passed = true;
                const SolveSummary s = ReadSummaryJson(summary_file.string(), &verify);
                req.status_note = StatusNote(s.converged, s.status, verify.passed);
              }
            } catch (const std::runtime_error& e) {  // malformed files (names file:line:col)
              return BadInput(e.what());
            }
            return RenderOutputs(d.string(), problem, trajectory, req, std::cout, opt->quiet);
          }};
}

}  // namespace towr::app
