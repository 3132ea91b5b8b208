#pragma once
#include <string>
#include <vector>

namespace towr {

/// A robot preset as shipped in lib/robots/presets/NAME.yaml, compiled into the binary.
struct RobotPresetText {
  std::string name;  ///< file stem, e.g. "anymal"
  std::string yaml;  ///< the file's text
};

/// All presets, sorted by name (generated at build time).
const std::vector<RobotPresetText>& RobotPresetTexts();

}  // namespace towr
