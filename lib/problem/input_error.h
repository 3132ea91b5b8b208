#pragma once
#include <stdexcept>
#include <string>

namespace towr {

/// Bad user input (exit code 2). Carries the location in the input file.
class InputError : public std::runtime_error {
 public:
  /// `file` may be empty; line/column are 1-based, 0 if unknown; `key` is the key path
  /// such as "gait.phases.LF.durations[2]".
  InputError(std::string file, int line, int column, std::string key, std::string message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string key_;
  std::string message_;
};

}  // namespace towr
