#pragma once
// Cube poses from tag detections: identity and colour from the tag table, position from the tag
// centre through the calibration (at the height of the cube tops), heading from the tag's
// orientation (a cube's tag is printed with its up toward the cube's north face).
//
// Detections that are not cubes are rejected and counted by reason: reference tags (expected,
// they are not cubes), ids in no table (a foreign tag, or a misread that happens to decode),
// decision margins below the threshold (probably misreads), and a second sighting of the same
// cube in one frame (the weaker one is dropped).

#include <string>
#include <vector>

#include "core/cube.hpp"
#include "core/geometry.hpp"
#include "vision/table_calibration.hpp"
#include "vision/tag_detector.hpp"

namespace mmc::vision {

struct CubeTag {
  int tag = 0;
  CubeType type = CubeType::kRed;
  bool operator==(const CubeTag&) const = default;
};

/// Which tag each cube carries. Cube order is identity: cube i carries cubes[i], as in every
/// configuration of this lab.
struct TagTable {
  std::string family = "tag36h11";
  std::vector<CubeTag> cubes;
  bool operator==(const TagTable&) const = default;
};

struct CubeObservation {
  int cube = 0;
  CubeType type = CubeType::kRed;
  Pose2 pose;
  double decision_margin = 0.0;
};

/// What became of one frame's detections.
struct DetectionTally {
  int cubes = 0;
  int reference = 0;
  int unknown_id = 0;
  int low_margin = 0;
  int duplicate = 0;
  DetectionTally& operator+=(const DetectionTally& other);
};

enum class Verdict { kCube, kReference, kUnknownId, kLowMargin, kDuplicate };

struct FrameObservations {
  std::vector<CubeObservation> cubes;  // by ascending cube index
  std::vector<Verdict> verdicts;       // verdicts[k]: what became of detection k
  DetectionTally tally;
};

struct PoseParams {
  double tag_height = 0.0;            // height of the cube-top tags above the reference plane, m
  double min_decision_margin = 30.0;  // detections below are rejected
};

/// The table pose of a tag seen in the image, lying flat at `height`: its centre, and as angle
/// the direction from its left edge to its right edge (so a cube with heading θ, whose tag's up
/// points north in the cube frame, shows a tag at angle θ).
Pose2 tag_pose_on_table(const TagDetection& detection, const TableCalibration& calibration,
                        double height);

FrameObservations observe_cubes(const std::vector<TagDetection>& detections, const TagTable& table,
                                const std::vector<int>& reference_ids,
                                const TableCalibration& calibration, const PoseParams& params);

}  // namespace mmc::vision
