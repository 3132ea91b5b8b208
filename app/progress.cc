#include "progress.h"

#include <unistd.h>

namespace towr::app {

std::string_view StageName(std::string_view stage) { return stage.substr(0, stage.find(':')); }

namespace {
constexpr auto kRedrawInterval = std::chrono::milliseconds(100);  // compact line: <= 10 Hz
}

ProgressPrinter::ProgressPrinter(Mode mode, std::FILE* out) : mode_(mode), out_(out) {
  if (mode_ == Mode::kCompact && !isatty(fileno(out_))) mode_ = Mode::kQuiet;
}

void ProgressPrinter::operator()(const IterationInfo& info) {
  switch (mode_) {
    case Mode::kQuiet:
      return;
    case Mode::kVerbose:
      if (!header_shown_) {
        std::fprintf(out_, "%6s %15s %12s %10s\n", "iter", "objective", "violation", "elapsed");
        header_shown_ = true;
      }
      if (info.stage != stage_) {  // a staged plan's next solve starts at iteration 0 again
        stage_ = info.stage;
        std::fprintf(out_, "-- %s\n", stage_.c_str());
      }
      std::fprintf(out_, "%6d %15.8e %12.3e %9.2fs\n", info.iteration, info.objective,
                   info.constraint_violation, info.elapsed_s);
      std::fflush(out_);
      return;
    case Mode::kCompact: {
      const auto now = std::chrono::steady_clock::now();
      if (line_shown_ && now - last_draw_ < kRedrawInterval) return;
      last_draw_ = now;
      const std::string_view name = StageName(info.stage);
      std::fprintf(out_, "\r\033[Ksolving%s%.*s%s: iteration %d, constraint violation %.2e, %.1f s",
                   name.empty() ? "" : " (", static_cast<int>(name.size()), name.data(),
                   name.empty() ? "" : ")",
                   info.iteration, info.constraint_violation, info.elapsed_s);
      std::fflush(out_);
      line_shown_ = true;
      return;
    }
  }
}

void ProgressPrinter::Finish() {
  if (line_shown_) {
    std::fprintf(out_, "\r\033[K");
    std::fflush(out_);
    line_shown_ = false;
  }
}

}  // namespace towr::app
