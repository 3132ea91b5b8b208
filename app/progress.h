#pragma once
// Solver progress on stderr (SPEC §3): one line per Ipopt iteration (verbose), a single line
// rewritten with '\r' (compact, only on a terminal), or nothing (quiet).
#include <chrono>
#include <cstdio>
#include <string>

#include "nlp/solver.h"

namespace towr::app {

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
