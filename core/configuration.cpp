#include "core/configuration.hpp"

namespace mmc {

std::string_view to_string(Elevation elevation) {
  switch (elevation) {
    case Elevation::kNeutral: return "neutral";
    case Elevation::kSouthUp: return "south-up";
    case Elevation::kNorthUp: return "north-up";
  }
  return "?";
}

std::optional<Elevation> parse_elevation(std::string_view text) {
  if (text == "neutral") return Elevation::kNeutral;
  if (text == "south-up") return Elevation::kSouthUp;
  if (text == "north-up") return Elevation::kNorthUp;
  return std::nullopt;
}

}  // namespace mmc
