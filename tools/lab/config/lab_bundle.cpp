#include "tools/lab/config/lab_bundle.hpp"

#include "core/error.hpp"
#include "core/json_reader.hpp"

namespace mmc::lab {
namespace {

// Where the path `value` of a file `from` points: relative paths are relative to its folder.
std::filesystem::path resolved(const std::filesystem::path& from, const nlohmann::json& value) {
  const std::filesystem::path p(value.get<std::string>());
  return std::filesystem::absolute(p.is_absolute() ? p : from.parent_path() / p).lexically_normal();
}

class Bundle {
 public:
  explicit Bundle(std::filesystem::path dir) : dir_(std::move(dir)) {
    std::error_code error;
    std::filesystem::create_directories(dir_, error);
    if (error) throw UserError("cannot make " + dir_.string() + ": " + error.message());
  }

  /// Writes `doc`, read from `from`, as `name`.
  void write(const std::string& name, const std::filesystem::path& from, const nlohmann::json& doc) {
    write_json_file(dir_ / name, doc);
    sources_[name] = std::filesystem::absolute(from).string();
  }

  /// The member `key` of `doc` (read from `from`), a path, made to name the copy `name` of
  /// the file it names, that file copied with `rewrite` applied to it first.
  template <class Rewrite>
  void copy_member(nlohmann::json& doc, const char* key, const std::filesystem::path& from, const std::string& name,
                   Rewrite rewrite) {
    if (!doc.is_object() || !doc.contains(key) || !doc[key].is_string()) return;
    const std::filesystem::path file = resolved(from, doc[key]);
    nlohmann::json copied = read_json_file(file);
    rewrite(copied, file);
    write(name, file, copied);
    doc[key] = name;
  }
  void copy_member(nlohmann::json& doc, const char* key, const std::filesystem::path& from, const std::string& name) {
    copy_member(doc, key, from, name, [](nlohmann::json&, const std::filesystem::path&) {});
  }

  const nlohmann::json& sources() const { return sources_; }

 private:
  std::filesystem::path dir_;
  nlohmann::json sources_ = nlohmann::json::object();
};

// The member `key`, a path, made absolute: for files that stay where they are.
void make_absolute(nlohmann::json& doc, const char* key, const std::filesystem::path& from) {
  if (doc.is_object() && doc.contains(key) && doc[key].is_string()) doc[key] = resolved(from, doc[key]).string();
}

// Simulator parameters named by path, put inline. A parameter file may hold a path again,
// which the lab reader takes relative to the lab file too.
void inline_sim_params(nlohmann::json& doc, const char* key, const std::filesystem::path& lab_file) {
  if (!doc.is_object() || !doc.contains(key)) return;
  for (int depth = 0; doc[key].is_string() && depth < 8; ++depth) doc[key] = read_json_file(resolved(lab_file, doc[key]));
}

}  // namespace

nlohmann::json copy_lab_bundle(const std::filesystem::path& lab_file, const std::filesystem::path& dir) {
  Bundle bundle(dir);
  nlohmann::json lab = read_json_file(lab_file);
  bundle.copy_member(lab, "vision", lab_file, "vision.json", [&](nlohmann::json& vision, const std::filesystem::path& from) {
    bundle.copy_member(vision, "tag_table", from, "tags.json");
    bundle.copy_member(vision, "calibration", from, "camera_calibration.json");
    if (vision.contains("source") && vision["source"].is_object()) {
      nlohmann::json& source = vision["source"];
      make_absolute(source, "video", from);
      if (source.contains("images")) make_absolute(source["images"], "path", from);
    }
  });
  bundle.copy_member(lab, "coils", lab_file, "coils.json", [&](nlohmann::json& coils, const std::filesystem::path& from) {
    if (coils.contains("field_model")) bundle.copy_member(coils["field_model"], "calibration", from, "coil_calibration.json");
  });
  make_absolute(lab, "auth_key", lab_file);
  inline_sim_params(lab, "sim_params", lab_file);
  if (lab.contains("table") && lab["table"].is_object()) {
    nlohmann::json& table = lab["table"];
    inline_sim_params(table, "physics", lab_file);
    if (table.contains("initial")) bundle.copy_member(table["initial"], "configuration", lab_file, "start.json");
  }
  bundle.write("lab.json", lab_file, lab);
  return bundle.sources();
}

}  // namespace mmc::lab
