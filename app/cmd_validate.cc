// towr-cli validate PROBLEM.yaml [--set key.path=value ...]: load and check a task, no solve.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "planner/planner.h"
#include "problem/problem_loader.h"
#include "report.h"

namespace towr::app {

namespace {
struct ValidateOptions {
  std::string problem_path;
  std::vector<std::string> overrides;
};
}  // namespace

Command AddValidateCommand(CLI::App& parent) {
  auto opt = std::make_shared<ValidateOptions>();
  CLI::App* sub = parent.add_subcommand("validate", "Check a problem file without solving it");
  sub->add_option("PROBLEM", opt->problem_path, "Problem YAML file")->required();
  sub->add_option("--set", opt->overrides, "Override a YAML key, e.g. --set duration=3.0")
      ->type_name("KEY.PATH=VALUE")
      ->allow_extra_args(false);
  return {sub, [opt] {
            const Problem problem = LoadProblem(opt->problem_path, opt->overrides);
            CheckPlannable(problem);  // what `solve` would reject before solving
            std::cout << "ok: " << DescribeProblem(problem) << "\n";
            return kExitOk;
          }};
}

}  // namespace towr::app
