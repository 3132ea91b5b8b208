#pragma once
// Solver progress on stderr (SPEC §3): one line per Ipopt iteration (verbose), a single line
// rewritten with '\r' (compact, only on a terminal), or nothing (quiet).
#include <chrono>
#include <cstdio>
#include <string>
#include <string_view>

#include "nlp/solver.h"

namespace towr::app {

/// A solve's label up to its colon ("stage 0", "check round 2"; IterationInfo::stage), as the
/// compact progress line and the report's `solves:` line name it.
std::string_view StageName(std::string_view stage);

class ProgressPrinter {
 public:
  enum class Mode { kQuiet, kCompact, kVerbose };

  /// kCompact becomes kQuiet if `out` is not a terminal.
  ProgressPrinter(Mode mode, std::FILE* out);
  ~ProgressPrinter() { Finish(); }

  /// The solver's progress callback.
  void operator()(const IterationInfo& info);
  /// Clears the compact line (idempotent). Call before printing anything else.
  void Finish();

 private:
  Mode mode_;
  std::FILE* out_;
  bool line_shown_ = false;  ///< a compact line is on screen
  bool header_shown_ = false;
  std::string stage_;        ///< the stage of the last verbose line (IterationInfo::stage)
  std::chrono::steady_clock::time_point last_draw_{};
};

}  // namespace towr::app
