#include "coil_driver/calibration_file.hpp"
#include "core/file_format.hpp"

#include <string>

namespace mmc::coil {

Vec3 read_vec3(const JsonReader& array) {
  const std::vector<JsonReader> e = array.elements();
  if (e.size() != 3) array.fail("expected 3 numbers (x, y, z), found " + std::to_string(e.size()));
  return {e[0].number(), e[1].number(), e[2].number()};
}

nlohmann::json vec3_json(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

FieldModel read_calibration(const JsonReader& calibration) {
  calibration.expect_keys({"matrix", "offset"}, {"fit"});
  const JsonReader matrix = calibration.at("matrix");
  const std::vector<JsonReader> rows = matrix.elements();
  if (rows.size() != 3) matrix.fail("expected 3 rows, found " + std::to_string(rows.size()));
  Mat3 m;
  for (int r = 0; r < 3; ++r) m.row(r) = read_vec3(rows[r]).transpose();
  const Vec3 offset = read_vec3(calibration.at("offset"));
  if (const auto problem = field_model_problem(m, offset)) matrix.fail(*problem);
  return FieldModel(m, offset);
}

FieldModel read_calibration_file(const std::filesystem::path& path) {
  const nlohmann::json doc = read_json_document(path, {formats::kCoilCalibration});
  return read_calibration(JsonReader(doc, path.string()));
}

nlohmann::json calibration_json(const CalibrationFit& fit) {
  nlohmann::json matrix = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) matrix.push_back(vec3_json(fit.actuation.row(r).transpose()));
  return {
      {"matrix", matrix},
      {"offset", vec3_json(fit.offset)},
      {"fit",
       {{"samples", fit.residuals.size()},
        {"rms_residual", vec3_json(fit.rms_residual)},
        {"max_residual", fit.max_residual},
        {"condition_number", fit.condition_number}}},
  };
}

}  // namespace mmc::coil
