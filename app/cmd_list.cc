// towr-cli list robots|terrains|gaits|formulations: the library's name tables.
#include <cctype>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "gait/gait.h"
#include "problem/problem.h"
#include "problem/problem_loader.h"
#include "terrain/terrain.h"

namespace towr::app {

namespace {

std::string FeetKinds(const std::vector<int>& n_feet) {
  std::string out;
  for (int n : n_feet) {
    if (!out.empty()) out += ", ";
    out += n == 1 ? "monoped" : n == 2 ? "biped" : n == 4 ? "quadruped" : std::to_string(n) + " feet";
  }
  return out;
}

void ListRobots() {
  for (const std::string& name : RobotPresetNames()) {
    const RobotModel robot = LoadRobotPreset(name);
    std::string feet;
    for (const auto& f : robot.feet) feet += (feet.empty() ? "" : ", ") + f.name;
    std::printf("%-10s %6.2f kg  %d %s (%s)\n", name.c_str(), robot.mass, robot.NumFeet(),
                robot.NumFeet() == 1 ? "foot" : "feet", feet.c_str());
  }
}

void ListGaits() {
  for (const GaitPatternInfo& g : GaitPatterns()) {
    std::printf("%-10s %-26s %s\n", g.name.c_str(), FeetKinds(g.n_feet).c_str(),
                g.description.c_str());
  }
}

}  // namespace

Command AddListCommand(CLI::App& parent) {
  auto what = std::make_shared<std::string>();
  CLI::App* sub = parent.add_subcommand("list", "List robot presets, terrains, gaits or formulations");
  sub->add_option("WHAT", *what, "robots | terrains | gaits | formulations")
      ->required()
      ->check(CLI::IsMember({"robots", "terrains", "gaits", "formulations"}, CLI::ignore_case));
  return {sub, [what] {
            for (char& c : *what) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            if (*what == "robots") {
              ListRobots();
            } else if (*what == "gaits") {
              ListGaits();
            } else if (*what == "terrains") {
              for (const auto& entry : TerrainTypeNames()) std::cout << entry.second << "\n";
            } else {
              for (const auto& entry : FormulationNames()) std::cout << entry.second << "\n";
            }
            std::cout.flush();
            return kExitOk;
          }};
}

}  // namespace towr::app
