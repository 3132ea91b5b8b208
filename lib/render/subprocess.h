#pragma once
// Running external programs (ffmpeg, gnuplot) without a shell.
#include <string>
#include <vector>

namespace towr {

/// The full path of `name` found in $PATH (or `name` itself if it contains a '/' and is
/// executable); empty if not found.
std::string FindProgram(const std::string& name);

struct ProgramResult {
  bool started = false;  ///< false: the program could not be run (output says why)
  int exit_code = -1;    ///< exit status; -1 if killed by a signal or not started
  std::string output;    ///< stdout and stderr, merged
};

/// Runs argv[0] (searched in $PATH) with the arguments argv[1..], stdin from /dev/null, waits
/// for it and returns its exit code and merged output.
ProgramResult RunProgram(const std::vector<std::string>& argv);

}  // namespace towr
