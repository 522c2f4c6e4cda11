#pragma once
// The text of docs/schemas/mmc.schema.json, built into the program.

#include <string_view>

namespace mmc::check {

/// The project's JSON Schema (draft 7): one definition per kind of file.
std::string_view schema_text();

}  // namespace mmc::check
