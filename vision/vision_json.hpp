#pragma once
// JSON forms of the vision module's files. Every reader is strict (core/json_reader.hpp):
// unknown or missing keys, wrong types and out-of-range values are UserErrors naming the file
// and JSON path. Lengths in metres, angles in radians.
//
// Tag table (which tag is on which cube; cube order is identity):
//   {"family": "tag36h11", "cubes": [{"tag": 0, "type": "red"}, {"tag": 1, "type": "blue"}]}
// Reference tags (fixed tags on the table; "theta" defaults to 0, the tag's up to the north):
//   [{"id": 580, "x": 0.002, "y": 0.002, "size": 0.004, "theta": 0.0}, ...]
// Lens (from a checkerboard calibration; distortion as OpenCV orders it, k1 k2 p1 p2 [k3...]):
//   {"camera_matrix": [[fx, 0, cx], [0, fy, cy], [0, 0, 1]], "distortion": [k1, k2, p1, p2, k3]}
// Calibration (written by `mmc calibrate-camera`):
//   {"image_width", "image_height", "image_to_table": 3×3, "reference_tags": [...],
//    "lens"?, "camera_center"?: [x, y, z], "reprojection_rms_px", "reprojection_max_px",
//    "reference_tags_used": [...], "reference_tags_missing": [...]}
// Detector, tracking and structure parameters: objects whose keys are the field names of
// DetectorParams (without "family", which the tag table gives), TrackerParams and
// ConnectionTolerance; every key is optional and defaults to the documented value. The
// detector object also takes "min_decision_margin".

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/json_reader.hpp"
#include "core/structures.hpp"
#include "vision/cube_poses.hpp"
#include "vision/cube_tracker.hpp"
#include "vision/table_calibration.hpp"
#include "vision/tag_detector.hpp"

namespace mmc::vision {

/// A tag family name the project supports; returns the number of tags in the family.
int tag_family_size_from_json(const JsonReader& in);
/// A camera centre [x, y, z] above the table (z > 0).
Eigen::Vector3d camera_center_from_json(const JsonReader& in);

/// Tags no cube may carry, and what they are for messages ("a reference tag of calibration.json").
struct ReservedTags {
  std::vector<int> ids;
  std::string what;
};

/// Tag ids are checked against the family: unique, within its range and none of `reserved`
/// (the reference tags: a cube carrying one would be taken for a corner of the table).
TagTable tag_table_from_json(const JsonReader& in, const ReservedTags& reserved = {});
nlohmann::json to_json(const TagTable& table);
TagTable read_tag_table_file(const std::filesystem::path& path, const ReservedTags& reserved = {});

std::vector<ReferenceTag> reference_tags_from_json(const JsonReader& in);
nlohmann::json to_json(const std::vector<ReferenceTag>& tags);

LensModel lens_from_json(const JsonReader& in);
nlohmann::json to_json(const LensModel& lens);

/// A calibration with the image size it belongs to and the reference tags it was fitted to.
struct CalibrationRecord {
  TableCalibration calibration;
  int image_width = 0;
  int image_height = 0;
  std::vector<ReferenceTag> references;
};
nlohmann::json calibration_to_json(const CalibrationFit& fit, int image_width, int image_height,
                                   const std::vector<ReferenceTag>& references);
CalibrationRecord calibration_from_json(const JsonReader& in);
CalibrationRecord read_calibration_file(const std::filesystem::path& path);

/// Detector parameters and the smallest decision margin accepted; `family` comes from the tag
/// table.
struct DetectorSettings {
  DetectorParams params;
  double min_decision_margin = PoseParams{}.min_decision_margin;
};
DetectorSettings detector_settings_from_json(const JsonReader& in, const std::string& family);
TrackerParams tracker_params_from_json(const JsonReader& in);
ConnectionTolerance connection_tolerance_from_json(const JsonReader& in);

}  // namespace mmc::vision
