// libFuzzer target: the problem loading and validation path (docs/hardening.md).
// Input: optional lines "--set key.path=value" (overrides, as on the command line), then the
// problem YAML. Relative file names resolve against problems/, so the seeds reach the robot,
// terrain and height-map files of the repository.
// Contract checked: the loader either returns a problem or throws towr::InputError (anything
// else escapes and libFuzzer reports it); an accepted problem passes CheckPlannable or throws
// InputError, and its resolved YAML (ProblemToYaml) loads again to the same YAML.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <string>
#include <vector>

#include "planner/planner.h"
#include "problem/input_error.h"
#include "problem/problem_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  const std::string prefix = "--set ";
  while (text.compare(0, prefix.size(), prefix) == 0 && overrides.size() < 8) {
    const size_t end = text.find('\n');
    overrides.push_back(text.substr(prefix.size(), end == std::string::npos ? std::string::npos
                                                                               : end - prefix.size()));
    text = end == std::string::npos ? std::string() : text.substr(end + 1);
  }
  towr::Problem problem;
  try {
    problem = towr::LoadProblemFromString(text, "fuzz.yaml", TOWR_SOURCE_DIR "/problems",
                                          overrides);
  } catch (const towr::InputError&) {
    return 0;  // rejected with a message: the expected outcome for most inputs
  }
  try {
    towr::CheckPlannable(problem);
  } catch (const towr::InputError&) {
    return 0;
  }
  const std::string yaml = towr::ProblemToYaml(problem);
  const towr::Problem again = towr::LoadProblemFromString(yaml, "resolved.yaml", "");
  if (towr::ProblemToYaml(again) != yaml) {
    std::fprintf(stderr, "ProblemToYaml does not reproduce itself:\n%s\n", yaml.c_str());
    std::abort();
  }
  return 0;
}
