#pragma once
// The calibration file: the fitted field model as JSON, written by `mmc calibrate-coils` and
// read by the coil driver's configuration:
//
//   {"matrix": [[Mxx, Mxy, Mxz], [Myx, Myy, Myz], [Mzx, Mzy, Mzz]],   T/A, row by row
//    "offset": [b0x, b0y, b0z],                                       T
//    "fit": {"samples": n, "rms_residual": [..], "max_residual": r, "condition_number": c}}
//
// "fit" is optional and informative. The same "matrix" and "offset" may stand inline in a
// driver configuration.

#include <filesystem>

#include <nlohmann/json.hpp>

#include "coil_driver/calibration_fit.hpp"
#include "coil_driver/field_model.hpp"
#include "core/json_reader.hpp"

namespace mmc::coil {

/// Reads a field model from a calibration object; unusable matrices (field_model.hpp) are
/// errors naming the file and JSON path.
FieldModel read_calibration(const JsonReader& calibration);
FieldModel read_calibration_file(const std::filesystem::path& path);

nlohmann::json calibration_json(const CalibrationFit& fit);

/// A JSON array of three numbers as a Vec3.
Vec3 read_vec3(const JsonReader& array);
nlohmann::json vec3_json(const Vec3& v);

}  // namespace mmc::coil
