#pragma once
// Validating a JSON document against one definition of the project's JSON Schema
// (docs/schemas/mmc.schema.json), with valijson (libvalijson-dev).

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace mmc::check {

/// Whether the schema has a definition for files of `kind` (a kind of core/file_format.hpp).
bool has_schema(std::string_view kind);

/// What is wrong with `doc` as a file of `kind`, one "/json/pointer: message" per error (none
/// when it is valid). `kind` must have a schema.
std::vector<std::string> schema_errors(const nlohmann::json& doc, std::string_view kind);

}  // namespace mmc::check
