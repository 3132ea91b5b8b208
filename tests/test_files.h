#pragma once
// Whole-file reads and writes for tests.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace towr::testing {

/// The bytes of a file ("" if it cannot be read).
inline std::string ReadAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Replaces a file with `text`.
inline void WriteAll(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace towr::testing
