// towr-cli compare (SPEC §3): not implemented yet.
#include "commands.h"

namespace towr::app {

Command AddCompareCommand(CLI::App& parent) {
  return AddUnavailableCommand(parent, "compare", "DIR GOLDEN_DIR [--atol A] [--rtol R]",
                               "Compare a result with a golden directory");
}

}  // namespace towr::app
