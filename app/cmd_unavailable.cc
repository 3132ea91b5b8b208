// Subcommands of SPEC §3 that this version does not implement yet (batch, render, compare).
#include <iostream>

#include "commands.h"

namespace towr::app {

Command AddUnavailableCommand(CLI::App& parent, const std::string& name,
                              const std::string& usage, const std::string& description) {
  CLI::App* sub = parent.add_subcommand(name, description + " (not available yet)");
  sub->footer("Usage (planned): towr-cli " + name + " " + usage +
              "\nThis command is not available in this version yet.");
  sub->allow_extras();  // accept the planned arguments; the message below explains
  return {sub, [name] {
            std::cerr << "towr-cli " << name << ": not available in this version yet\n";
            return kExitBadInput;
          }};
}

}  // namespace towr::app
