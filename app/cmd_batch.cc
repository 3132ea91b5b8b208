// towr-cli batch (SPEC §3): not implemented yet.
#include "commands.h"

namespace towr::app {

Command AddBatchCommand(CLI::App& parent) {
  return AddUnavailableCommand(parent, "batch", "PROBLEM.yaml... [-j N] [-o DIR]",
                               "Solve many problems, one summary table");
}

}  // namespace towr::app
