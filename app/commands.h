#pragma once
// The towr-cli subcommands. Each lives in its own file (cmd_<name>.cc): it registers its
// options on the parent CLI11 app and returns the function main() runs when that subcommand
// was given. The run function returns the exit code; bad input may also be thrown as
// towr::InputError (main maps it to kExitBadInput).
#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace towr::app {

/// Exit codes (SPEC §3).
constexpr int kExitOk = 0;
constexpr int kExitFailed = 1;    ///< not converged, verify failed
constexpr int kExitBadInput = 2;  ///< bad input or arguments; nothing was done
constexpr int kExitInternal = 3;  ///< internal error

struct Command {
  CLI::App* app = nullptr;   ///< the registered subcommand
  std::function<int()> run;  ///< runs it after parsing; returns the exit code
};

Command AddSolveCommand(CLI::App& parent);
Command AddValidateCommand(CLI::App& parent);
Command AddListCommand(CLI::App& parent);
Command AddVerifyCommand(CLI::App& parent);
Command AddBatchCommand(CLI::App& parent);    // cmd_batch.cc
Command AddRenderCommand(CLI::App& parent);   // cmd_render.cc
Command AddCompareCommand(CLI::App& parent);  // cmd_compare.cc
/// Prints "error: <message>" to stderr and returns kExitBadInput.
int BadInput(const std::string& message);

}  // namespace towr::app
