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

/// A child program fed through its standard input while it runs (ffmpeg reading raw video
/// frames as they are drawn). Its stdout and stderr go to a temporary file returned by Finish.
/// Writing never raises SIGPIPE: if the program has exited, Write returns false.
class ProgramInput {
 public:
  /// Starts argv[0] (searched in $PATH). started() says whether it runs.
  explicit ProgramInput(const std::vector<std::string>& argv);
  /// Closes the input and waits for the program if Finish was not called.
  ~ProgramInput();
  ProgramInput(const ProgramInput&) = delete;
  ProgramInput& operator=(const ProgramInput&) = delete;

  bool started() const { return pid_ > 0; }
  /// Writes all `size` bytes (blocks while the program is busy). False if it stopped reading.
  bool Write(const void* data, size_t size);
  /// Closes the input (end of stream), waits for the program, returns its exit code and output.
  ProgramResult Finish();

 private:
  int pid_ = -1;
  int input_fd_ = -1;
  std::string output_file_;
  std::string error_;  ///< why it did not start
  bool finished_ = false;
};

}  // namespace towr
