#pragma once
#include <string>
#include <vector>

#include "problem/input_error.h"
#include "problem/problem.h"

namespace towr {

/// Loads and validates a problem YAML file. `overrides` are "key.path=value" strings from
/// --set, applied before validation (value parsed as YAML). All defaults are filled in.
/// Throws InputError (file, line, column, key path, expectation, "did you mean") on bad input.
Problem LoadProblem(const std::string& path, const std::vector<std::string>& overrides = {});

/// Same, from YAML text; `display_name` is used in messages and `base_dir` for relative paths.
Problem LoadProblemFromString(const std::string& yaml, const std::string& display_name,
                              const std::string& base_dir,
                              const std::vector<std::string>& overrides = {});

/// A robot preset by name ("anymal") or throws InputError listing the presets.
RobotModel LoadRobotPreset(const std::string& name);
std::vector<std::string> RobotPresetNames();

/// The fully resolved problem as YAML (full robot and terrain mappings, every key):
/// LoadProblemFromString(ProblemToYaml(p)) reproduces p.
std::string ProblemToYaml(const Problem& problem);

}  // namespace towr
