// towr-cli: command-line motion planner for legged robots (SPEC §3).
// main() parses the command line, runs one subcommand and maps every outcome to an exit code;
// no exception leaves it.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "nlp/solver.h"
#include "problem/input_error.h"
#include "version.h"

namespace {

int Run(int argc, char** argv) {
  using namespace towr::app;
  CLI::App app{"towr-cli: plans physically consistent motions for legged robots by trajectory "
               "optimization (Ipopt).",
               "towr-cli"};
  app.set_version_flag("--version",
                       std::string("towr-cli ") + TOWR_CLI_VERSION + " (Ipopt " +
                           towr::SolverVersion() + ")",
                       "Print the version and exit");
  app.footer(
      "Exit codes: 0 success; 1 not converged or the plan failed the physics check; 2 bad input;\n"
      "3 internal error. Run 'towr-cli <command> --help' for a command's options.");

  std::vector<Command> commands;
  commands.push_back(AddSolveCommand(app));
  commands.push_back(AddBatchCommand(app));
  commands.push_back(AddRenderCommand(app));
  commands.push_back(AddVerifyCommand(app));
  commands.push_back(AddCompareCommand(app));
  commands.push_back(AddValidateCommand(app));
  commands.push_back(AddListCommand(app));

  // Extras are collected at the top level only (subcommands reject theirs), so that an unknown
  // command gets a message that names it.
  app.allow_extras();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with exit code 0; real parse errors are bad input.
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    std::cerr << "error: " << e.what() << "\nRun with --help for more information.\n";
    return kExitBadInput;
  }
  if (const auto extra = app.remaining(); !extra.empty()) {
    std::string names;
    for (const Command& c : commands) names += (names.empty() ? "" : ", ") + c.app->get_name();
    const std::string& first = extra.front();
    return BadInput((first.rfind("-", 0) == 0 ? "unknown option '" : "unknown command '") + first +
                    "' (commands: " + names + "; see towr-cli --help)");
  }
  for (const Command& c : commands) {
    if (c.app->parsed()) return c.run();
  }
  std::cerr << app.help() << "error: no command given\n";
  return kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (const towr::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return towr::app::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return towr::app::kExitInternal;
  } catch (...) {
    std::cerr << "internal error: unknown exception\n";
    return towr::app::kExitInternal;
  }
}
