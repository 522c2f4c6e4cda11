#include "vision/cube_poses.hpp"

#include <algorithm>
#include <map>

namespace mmc::vision {
namespace {

// Where the diagonals of a quad cross: the projection of the centre of the square it images.
Vec2 diagonal_crossing(const std::vector<Vec2>& q) {
  const Vec2 d1 = q[2] - q[0];
  const Vec2 d2 = q[3] - q[1];
  const double denominator = d1.x() * d2.y() - d1.y() * d2.x();
  const Vec2 w = q[1] - q[0];
  const double s = (w.x() * d2.y() - w.y() * d2.x()) / denominator;
  return q[0] + s * d1;
}

}  // namespace

DetectionTally& DetectionTally::operator+=(const DetectionTally& o) {
  cubes += o.cubes;
  reference += o.reference;
  unknown_id += o.unknown_id;
  low_margin += o.low_margin;
  duplicate += o.duplicate;
  return *this;
}

Pose2 tag_pose_on_table(const TagDetection& detection, const TableCalibration& calibration,
                        double height) {
  const std::vector<Vec2> pixels = calibration.undistort(
      {detection.corners[0], detection.corners[1], detection.corners[2], detection.corners[3]});
  std::vector<Vec2> q;  // bottom-left, bottom-right, top-right, top-left of the tag
  for (const Vec2& p : pixels) q.push_back(calibration.to_table(p, height));
  // Both pairs of opposite edges vote for the heading: the bottom and top edges point east, the
  // left and right edges north (turned back by a quarter turn to point east as well).
  const Vec2 east = (q[1] - q[0]) + (q[2] - q[3]);
  const Vec2 north = (q[3] - q[0]) + (q[2] - q[1]);
  const Vec2 east_from_north(north.y(), -north.x());
  return {diagonal_crossing(q), heading_of(east + east_from_north)};
}

FrameObservations observe_cubes(const std::vector<TagDetection>& detections, const TagTable& table,
                                const std::vector<int>& reference_ids,
                                const TableCalibration& calibration, const PoseParams& params) {
  std::map<int, int> cube_of_tag;
  for (std::size_t i = 0; i < table.cubes.size(); ++i) {
    cube_of_tag[table.cubes[i].tag] = static_cast<int>(i);
  }
  FrameObservations out;
  out.verdicts.resize(detections.size(), Verdict::kCube);
  std::map<int, std::size_t> best;  // per cube, its strongest detection
  for (std::size_t k = 0; k < detections.size(); ++k) {
    const TagDetection& d = detections[k];
    const auto it = cube_of_tag.find(d.id);
    if (it == cube_of_tag.end()) {
      const bool reference = std::find(reference_ids.begin(), reference_ids.end(), d.id) != reference_ids.end();
      out.verdicts[k] = reference ? Verdict::kReference : Verdict::kUnknownId;
      ++(reference ? out.tally.reference : out.tally.unknown_id);
    } else if (d.decision_margin < params.min_decision_margin) {
      out.verdicts[k] = Verdict::kLowMargin;
      ++out.tally.low_margin;
    } else if (const auto [slot, inserted] = best.try_emplace(it->second, k); !inserted) {
      ++out.tally.duplicate;
      std::size_t weaker = k;
      if (d.decision_margin > detections[slot->second].decision_margin) std::swap(weaker, slot->second);
      out.verdicts[weaker] = Verdict::kDuplicate;
    }
  }
  for (const auto& [cube, k] : best) {
    const TagDetection& d = detections[k];
    out.cubes.push_back({cube, table.cubes[static_cast<std::size_t>(cube)].type,
                         tag_pose_on_table(d, calibration, params.tag_height), d.decision_margin});
  }
  out.tally.cubes = static_cast<int>(out.cubes.size());
  return out;
}

}  // namespace mmc::vision
