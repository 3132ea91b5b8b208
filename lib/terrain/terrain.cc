#include "terrain/terrain.h"

#include <stdexcept>
#include <string>

namespace towr {

const std::vector<std::pair<TerrainType, std::string>>& TerrainTypeNames() {
  static const std::vector<std::pair<TerrainType, std::string>> kNames = {
      {TerrainType::kFlat, "flat"},           {TerrainType::kBlock, "block"},
      {TerrainType::kStairs, "stairs"},       {TerrainType::kGap, "gap"},
      {TerrainType::kSlope, "slope"},         {TerrainType::kChimney, "chimney"},
      {TerrainType::kChimneyLR, "chimney_lr"}, {TerrainType::kHeightmap, "heightmap"},
  };
  return kNames;
}

std::string TerrainTypeName(TerrainType t) {
  for (const auto& entry : TerrainTypeNames()) {
    if (entry.first == t) return entry.second;
  }
  throw std::invalid_argument("TerrainTypeName: unknown terrain type " +
                              std::to_string(static_cast<int>(t)));
}

TerrainConfig DefaultTerrainConfig(TerrainType t) {
  TerrainConfig c;  // member initializers hold the generic defaults
  c.type = t;
  c.friction = 0.5;
  switch (t) {
    case TerrainType::kFlat:
      c.height = 0.0;
      break;
    case TerrainType::kBlock:
      c.start = 0.7;
      c.length = 3.5;
      c.height = 0.5;
      c.ramp = 0.03;
      break;
    case TerrainType::kStairs:
      c.start = 1.0;
      c.step_width = 0.4;
      c.step_heights = {0.2, 0.4};
      c.top_width = 1.0;
      break;
    case TerrainType::kGap:
      c.start = 1.0;
      c.width = 0.5;
      c.depth = 1.5;
      break;
    case TerrainType::kSlope:
      c.start = 1.0;
      c.up_length = 1.0;
      c.down_length = 1.0;
      c.height = 0.7;
      break;
    case TerrainType::kChimney:
      c.start = 1.0;
      c.length = 1.5;
      c.y_start = 0.5;
      c.slope = 3.0;
      break;
    case TerrainType::kChimneyLR:
      c.start = 0.5;
      c.length = 1.0;
      c.y_start = 0.5;
      c.slope = 2.0;
      break;
    case TerrainType::kHeightmap:
      break;  // header defaults; `file` must be given by the user
  }
  return c;
}

}  // namespace towr
