// towr-cli verify DIR: independent feasibility report of a result directory (SPEC §10).
// Reads DIR/problem.yaml and DIR/trajectory.csv, never the solver's own numbers.
// Exit 0 pass, 1 fail, 2 missing or malformed files.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "commands.h"
#include "output/writers.h"
#include "planner/planner.h"
#include "problem/problem_loader.h"
#include "report.h"

namespace towr::app {

namespace fs = std::filesystem;

Command AddVerifyCommand(CLI::App& parent) {
  auto dir = std::make_shared<std::string>();
  CLI::App* sub =
      parent.add_subcommand("verify", "Check a result directory independently of the solver");
  sub->add_option("DIR", *dir, "Result directory (problem.yaml, trajectory.csv)")->required();
  sub->footer("Exit 0: the plan passes; 1: it fails (the reasons are listed); 2: missing or bad files.");
  return {sub, [dir] {
            const fs::path d(*dir);
            std::error_code ec;
            if (!fs::is_directory(d, ec)) return BadInput(*dir + ": no such result directory");
            const fs::path problem_file = d / "problem.yaml";
            const fs::path trajectory_file = d / "trajectory.csv";
            for (const fs::path& f : {problem_file, trajectory_file}) {
              if (!fs::is_regular_file(f, ec)) return BadInput(f.string() + ": missing");
            }
            const Problem problem = LoadProblem(problem_file.string());  // InputError -> 2
            Trajectory trajectory;
            VerifyReport report;
            try {
              trajectory = ReadTrajectoryCsv(trajectory_file.string());
              report = VerifyPlan(problem, trajectory);
            } catch (const std::invalid_argument& e) {  // feet do not match the robot, ...
              return BadInput(trajectory_file.string() + ": " + e.what());
            } catch (const std::runtime_error& e) {  // malformed CSV (names file:line:col)
              return BadInput(e.what());
            }
            std::cout << DescribeProblem(problem) << "\n";
            PrintVerifyReport(std::cout, problem, report);
            std::cout.flush();
            return report.passed ? kExitOk : kExitFailed;
          }};
}

}  // namespace towr::app
