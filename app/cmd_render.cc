// towr-cli render (SPEC §3): not implemented yet.
#include "commands.h"

namespace towr::app {

Command AddRenderCommand(CLI::App& parent) {
  return AddUnavailableCommand(parent, "render", "DIR [--video] [--frames]",
                               "(Re)render a solved result directory");
}

}  // namespace towr::app
