#pragma once
// JSON forms of targets, configurations and motions, exactly as docs/formats.md fixes them.
//
// Readers validate everything (unknown or missing keys, wrong types, unknown cube types,
// non-finite numbers, overlapping cells, disconnected targets, cubes outside the walls) and
// throw mmc::UserError naming the source and JSON path. Writers produce what the readers
// accept, and a write–read round trip gives back an equal value, bit for bit.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/configuration.hpp"
#include "core/json_reader.hpp"
#include "core/motion.hpp"
#include "core/polyomino.hpp"

namespace mmc {

/// A target polyomino with an optional name.
struct Target {
  Polyomino shape;
  std::string name;
  bool operator==(const Target&) const = default;
};

nlohmann::json to_json(const Polyomino& shape);
nlohmann::json to_json(const Target& target);
nlohmann::json to_json(const Configuration& config);
nlohmann::json to_json(const Motion& motion);
/// {"motions": [...]}
nlohmann::json to_json(const std::vector<Motion>& motions);

/// A polyomino: {"cubes": [...]} (and "name", which it ignores). It must be non-empty and
/// without overlapping cells; connectivity is not required (see target_from_json).
Polyomino polyomino_from_json(const JsonReader& in);
/// A target: a non-empty, connected polyomino with an optional name. Validity (same-type
/// east–west neighbours) is not required: `mmc describe` reports it.
Target target_from_json(const JsonReader& in);
Configuration configuration_from_json(const JsonReader& in);
Motion motion_from_json(const JsonReader& in);
std::vector<Motion> motions_from_json(const JsonReader& in);

Target read_target_file(const std::filesystem::path& path);
Configuration read_configuration_file(const std::filesystem::path& path);
std::vector<Motion> read_motions_file(const std::filesystem::path& path);

}  // namespace mmc
