#include "vision/vision_json.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <Eigen/LU>

#include <nlohmann/json.hpp>

#include "core/file_format.hpp"
#include "core/image_size.hpp"
#include "vision/tag_family.hpp"

namespace mmc::vision {
namespace {

Eigen::Matrix3d matrix3_from_json(const JsonReader& in) {
  const std::vector<JsonReader> rows = in.elements();
  if (rows.size() != 3) in.fail("expected a 3x3 matrix (three rows of three numbers)");
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r) {
    const std::vector<JsonReader> row = rows[static_cast<std::size_t>(r)].elements();
    if (row.size() != 3) rows[static_cast<std::size_t>(r)].fail("expected a row of three numbers");
    for (int c = 0; c < 3; ++c) m(r, c) = row[static_cast<std::size_t>(c)].number();
  }
  return m;
}

nlohmann::json to_json(const Eigen::Matrix3d& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2)});
  return rows;
}

nlohmann::json ids_json(const std::vector<int>& ids) { return ids; }

// Optional parameters: a present key overrides the documented default.
void read_optional(const JsonReader& in, std::string_view key, double& value) {
  if (const auto v = in.find(key)) value = v->number();
}
void read_optional(const JsonReader& in, std::string_view key, int& value) {
  if (const auto v = in.find(key)) value = v->int32();
}
void read_optional(const JsonReader& in, std::string_view key, bool& value) {
  if (const auto v = in.find(key)) value = v->boolean();
}

}  // namespace

int tag_family_size_from_json(const JsonReader& in) {
  try {
    return TagFamily(in.string()).size();
  } catch (const UserError& e) {
    in.fail(e.what());
  }
}

Eigen::Vector3d camera_center_from_json(const JsonReader& in) {
  const std::vector<JsonReader> v = in.elements();
  if (v.size() != 3) in.fail("expected three numbers [x, y, z]");
  const Eigen::Vector3d center(v[0].number(), v[1].number(), v[2].number());
  if (!(center.z() > 0.0)) in.fail("the camera centre must be above the table (z > 0)");
  return center;
}

TagTable tag_table_from_json(const JsonReader& in, const ReservedTags& reserved) {
  in.expect_keys({"family", "cubes"});
  TagTable table;
  table.family = in.at("family").string();
  const int family_size = tag_family_size_from_json(in.at("family"));
  std::set<int> seen;
  for (const JsonReader& cube : in.at("cubes").elements()) {
    cube.expect_keys({"tag", "type"});
    const JsonReader tag = cube.at("tag");
    const int id = tag.int32();
    if (id < 0 || id >= family_size) {
      tag.fail("tag " + std::to_string(id) + " is not in " + table.family + " (ids 0 to " +
               std::to_string(family_size - 1) + ")");
    }
    if (!seen.insert(id).second) tag.fail("tag " + std::to_string(id) + " is on two cubes");
    if (std::find(reserved.ids.begin(), reserved.ids.end(), id) != reserved.ids.end()) {
      tag.fail("tag " + std::to_string(id) + " is " + reserved.what + "; a cube cannot carry it");
    }
    const JsonReader type = cube.at("type");
    const auto parsed = parse_cube_type(type.string());
    if (!parsed) type.fail("unknown cube type \"" + type.string() + "\" (expected \"red\" or \"blue\")");
    table.cubes.push_back({id, *parsed});
  }
  if (table.cubes.empty()) in.at("cubes").fail("the tag table lists no cubes");
  return table;
}

nlohmann::json to_json(const TagTable& table) {
  nlohmann::json cubes = nlohmann::json::array();
  for (const CubeTag& c : table.cubes) cubes.push_back({{"tag", c.tag}, {"type", to_string(c.type)}});
  return {{"family", table.family}, {"cubes", cubes}};
}

TagTable read_tag_table_file(const std::filesystem::path& path, const ReservedTags& reserved) {
  const nlohmann::json doc = read_json_document(path, {formats::kTagTable});
  return tag_table_from_json(JsonReader(doc, path.string()), reserved);
}

std::vector<ReferenceTag> reference_tags_from_json(const JsonReader& in) {
  std::vector<ReferenceTag> tags;
  std::set<int> seen;
  for (const JsonReader& t : in.elements()) {
    t.expect_keys({"id", "x", "y", "size"}, {"theta"});
    ReferenceTag tag;
    tag.id = t.at("id").int32();
    if (tag.id < 0) t.at("id").fail("tag ids are not negative");
    if (!seen.insert(tag.id).second) t.at("id").fail("reference tag " + std::to_string(tag.id) + " is listed twice");
    const auto theta = t.find("theta");
    tag.pose = {{t.at("x").number(), t.at("y").number()}, theta ? theta->number() : 0.0};
    tag.size = t.at("size").positive_number();
    tags.push_back(tag);
  }
  return tags;
}

nlohmann::json to_json(const std::vector<ReferenceTag>& tags) {
  nlohmann::json out = nlohmann::json::array();
  for (const ReferenceTag& t : tags) {
    out.push_back({{"id", t.id}, {"x", t.pose.position.x()}, {"y", t.pose.position.y()},
                   {"theta", t.pose.theta}, {"size", t.size}});
  }
  return out;
}

LensModel lens_from_json(const JsonReader& in) {
  in.expect_keys({"camera_matrix", "distortion"});
  LensModel lens;
  lens.camera_matrix = matrix3_from_json(in.at("camera_matrix"));
  const Eigen::Matrix3d& k = lens.camera_matrix;
  if (!(k(0, 0) > 0.0 && k(1, 1) > 0.0) || k(1, 0) != 0.0 || k(2, 0) != 0.0 || k(2, 1) != 0.0 ||
      k(2, 2) != 1.0) {
    in.at("camera_matrix").fail("expected [[fx, s, cx], [0, fy, cy], [0, 0, 1]] with fx, fy > 0");
  }
  const JsonReader d = in.at("distortion");
  for (const JsonReader& c : d.elements()) lens.distortion.push_back(c.number());
  const std::size_t n = lens.distortion.size();
  if (n != 0 && n != 4 && n != 5 && n != 8) {
    d.fail("expected 0, 4, 5 or 8 coefficients (k1 k2 p1 p2 [k3 [k4 k5 k6]])");
  }
  return lens;
}

nlohmann::json to_json(const LensModel& lens) {
  return {{"camera_matrix", to_json(lens.camera_matrix)}, {"distortion", lens.distortion}};
}

nlohmann::json calibration_to_json(const CalibrationFit& fit, int image_width, int image_height,
                                   const std::vector<ReferenceTag>& references) {
  const TableCalibration& c = fit.calibration;
  nlohmann::json out = {{"image_width", image_width},
                        {"image_height", image_height},
                        {"image_to_table", to_json(c.image_to_table())},
                        {"reference_tags", to_json(references)},
                        {"reprojection_rms_px", fit.rms_px},
                        {"reprojection_max_px", fit.max_px},
                        {"reference_tags_used", ids_json(fit.used)},
                        {"reference_tags_missing", ids_json(fit.missing)}};
  if (c.lens()) out["lens"] = to_json(*c.lens());
  if (c.camera_center()) {
    const Eigen::Vector3d& p = *c.camera_center();
    out["camera_center"] = {p.x(), p.y(), p.z()};
  }
  return out;
}

CalibrationRecord calibration_from_json(const JsonReader& in) {
  in.expect_keys({"image_width", "image_height", "image_to_table", "reference_tags"},
                 {"lens", "camera_center", "reprojection_rms_px", "reprojection_max_px",
                  "reference_tags_used", "reference_tags_missing"});
  const Eigen::Matrix3d h = matrix3_from_json(in.at("image_to_table"));
  if (!(std::abs(h.determinant()) > 0.0)) in.at("image_to_table").fail("the homography is singular");
  std::optional<LensModel> lens;
  if (const auto l = in.find("lens")) lens = lens_from_json(*l);
  std::optional<Eigen::Vector3d> center;
  if (const auto c = in.find("camera_center")) center = camera_center_from_json(*c);
  const int width = in.at("image_width").int32();
  const int height = in.at("image_height").int32();
  if (const auto problem = image_size_problem(width, height)) in.fail("image_width and image_height: " + *problem);
  return {TableCalibration(h, std::move(lens), center), width, height,
          reference_tags_from_json(in.at("reference_tags"))};
}

CalibrationRecord read_calibration_file(const std::filesystem::path& path) {
  const nlohmann::json doc = read_json_document(path, {formats::kCameraCalibration});
  return calibration_from_json(JsonReader(doc, path.string()));
}

DetectorSettings detector_settings_from_json(const JsonReader& in, const std::string& family) {
  in.expect_keys({}, {"decimation", "blur_sigma", "threads", "refine_edges", "sharpening",
                      "min_white_black_diff", "max_hamming", "min_decision_margin"});
  DetectorSettings s;
  DetectorParams& p = s.params;
  p.family = family;
  read_optional(in, "decimation", p.decimation);
  read_optional(in, "blur_sigma", p.blur_sigma);
  read_optional(in, "threads", p.threads);
  read_optional(in, "refine_edges", p.refine_edges);
  read_optional(in, "sharpening", p.sharpening);
  read_optional(in, "min_white_black_diff", p.min_white_black_diff);
  read_optional(in, "max_hamming", p.max_hamming);
  if (const auto v = in.find("min_decision_margin")) s.min_decision_margin = v->non_negative_number();
  if (const auto problem = check(p)) in.fail(*problem);
  return s;
}

TrackerParams tracker_params_from_json(const JsonReader& in) {
  in.expect_keys({}, {"max_misses", "max_speed", "max_turn_rate", "gate_distance", "gate_angle",
                      "position_gain", "velocity_gain", "quality_frames"});
  TrackerParams p;
  read_optional(in, "max_misses", p.max_misses);
  read_optional(in, "max_speed", p.max_speed);
  read_optional(in, "max_turn_rate", p.max_turn_rate);
  read_optional(in, "gate_distance", p.gate_distance);
  read_optional(in, "gate_angle", p.gate_angle);
  read_optional(in, "position_gain", p.position_gain);
  read_optional(in, "velocity_gain", p.velocity_gain);
  read_optional(in, "quality_frames", p.quality_frames);
  if (const auto problem = check(p)) in.fail(*problem);
  return p;
}

ConnectionTolerance connection_tolerance_from_json(const JsonReader& in) {
  in.expect_keys({}, {"position", "heading"});
  ConnectionTolerance t;
  if (const auto v = in.find("position")) t.position = v->positive_number();
  if (const auto v = in.find("heading")) t.heading = v->positive_number();
  return t;
}

}  // namespace mmc::vision
