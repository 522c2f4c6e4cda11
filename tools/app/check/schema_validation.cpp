#include "tools/app/check/schema_validation.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validator.hpp>

#include "tools/app/check/schema_text.hpp"

namespace mmc::check {
namespace {

const nlohmann::json& schema_document() {
  static const nlohmann::json doc = nlohmann::json::parse(schema_text());
  return doc;
}

// valijson names the place of an error as ["<root>", "[cubes]", "[0]", "[type]"].
std::string pointer_of(const std::vector<std::string>& context) {
  std::string pointer;
  for (const std::string& part : context) {
    if (part == "<root>") continue;
    const bool bracketed = part.size() >= 2 && part.front() == '[' && part.back() == ']';
    std::string name = bracketed ? part.substr(1, part.size() - 2) : part;
    if (name.size() >= 2 && name.front() == '"' && name.back() == '"') name = name.substr(1, name.size() - 2);
    pointer += "/" + name;
  }
  return pointer.empty() ? "/" : pointer;
}

}  // namespace

bool has_schema(std::string_view kind) {
  return schema_document().at("definitions").contains(std::string(kind));
}

std::vector<std::string> schema_errors(const nlohmann::json& doc, std::string_view kind) {
  if (!has_schema(kind)) throw std::logic_error("no schema for files of kind " + std::string(kind));
  // The kind's definition as the root, with every definition beside it for its references.
  nlohmann::json root = {{"$ref", "#/definitions/" + std::string(kind)},
                         {"definitions", schema_document().at("definitions")}};
  valijson::Schema schema;
  valijson::SchemaParser parser;
  const valijson::adapters::NlohmannJsonAdapter schema_adapter(root);
  parser.populateSchema(schema_adapter, schema);

  valijson::Validator validator;
  valijson::ValidationResults results;
  const valijson::adapters::NlohmannJsonAdapter target(doc);
  std::vector<std::string> errors;
  if (validator.validate(schema, target, &results)) return errors;
  // valijson also reports every object and array enclosing an error ("Failed to validate item #1
  // in array"); those say nothing more and are left out.
  std::vector<std::pair<std::string, std::string>> found;
  valijson::ValidationResults::Error error;
  while (results.popError(error)) found.emplace_back(pointer_of(error.context), error.description);
  for (const auto& [pointer, what] : found) {
    const std::string inside = pointer == "/" ? "/" : pointer + "/";
    const bool encloses = std::any_of(found.begin(), found.end(), [&](const auto& other) {
      return other.first.size() > inside.size() && other.first.compare(0, inside.size(), inside) == 0;
    });
    if (!encloses || what.rfind("Failed to validate", 0) != 0) errors.push_back(pointer + ": " + what);
  }
  return errors;
}

}  // namespace mmc::check
