#pragma once
// Text for SVG documents written by hand: the characters XML reserves, escaped.

#include <string>

namespace mmc::tools {

/// `text` with &, <, > and " as entities, fit for SVG text and attribute values.
std::string xml_escaped(const std::string& text);

}  // namespace mmc::tools
