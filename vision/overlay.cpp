#include "vision/overlay.hpp"

#include <algorithm>
#include <string>

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "core/json_reader.hpp"

namespace mmc::vision {
namespace {

const cv::Scalar kCube(0, 200, 0);
const cv::Scalar kReference(255, 120, 0);
const cv::Scalar kRejected(0, 0, 255);
const cv::Scalar kTracked(0, 255, 255);
const cv::Scalar kPredicted(0, 140, 255);
const cv::Scalar kStructure(255, 0, 255);

cv::Point2d point(const Vec2& p) { return {p.x(), p.y()}; }

cv::Scalar colour_of(Verdict v) {
  switch (v) {
    case Verdict::kCube: return kCube;
    case Verdict::kReference: return kReference;
    default: return kRejected;
  }
}

cv::Mat bgr_copy(const cv::Mat& image) {
  cv::Mat out;
  if (image.channels() == 1) cv::cvtColor(image, out, cv::COLOR_GRAY2BGR);
  else image.copyTo(out);
  return out;
}

void draw_detection(cv::Mat& out, const TagDetection& d, const cv::Scalar& colour) {
  for (std::size_t c = 0; c < 4; ++c) {
    cv::line(out, point(d.corners[c]), point(d.corners[(c + 1) % 4]), colour, 1, cv::LINE_AA);
  }
  cv::putText(out, std::to_string(d.id), point(d.corners[3]) + cv::Point2d(0, -3),
              cv::FONT_HERSHEY_PLAIN, 0.8, colour, 1, cv::LINE_AA);
}

void draw_summary(cv::Mat& out, const std::string& text) {
  cv::putText(out, text, {8, 18}, cv::FONT_HERSHEY_PLAIN, 1.0, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(out, text, {8, 18}, cv::FONT_HERSHEY_PLAIN, 1.0, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

}  // namespace

cv::Mat draw_overlay(const cv::Mat& image, const FrameReport& report, const PipelineConfig& config) {
  cv::Mat out = bgr_copy(image);
  for (std::size_t k = 0; k < report.detections.size(); ++k) {
    draw_detection(out, report.detections[k], colour_of(report.observations.verdicts[k]));
  }

  const TableCalibration& calibration = config.calibration.calibration;
  const auto to_image = [&](const Vec2& table) { return point(calibration.to_image(table, config.tag_height)); };
  const WorkspaceEstimate& ws = report.workspace;
  const auto position_of = [&](int cube) {
    const auto it = std::find_if(report.tracks.begin(), report.tracks.end(),
                                 [&](const CubeTrack& t) { return t.cube == cube; });
    return it->pose.position;  // every structure cube is a track
  };
  for (const Structure& s : ws.structures) {
    for (std::size_t a = 0; a < s.cubes.size(); ++a) {
      for (std::size_t b = a + 1; b < s.cubes.size(); ++b) {
        if (std::abs(s.cells[a].x - s.cells[b].x) + std::abs(s.cells[a].y - s.cells[b].y) != 1) continue;
        cv::line(out, to_image(position_of(s.cubes[a])), to_image(position_of(s.cubes[b])),
                 kStructure, 2, cv::LINE_AA);
      }
    }
  }
  const double r = config.cube_radius;
  for (const CubeTrack& track : report.tracks) {
    const cv::Scalar colour = track.misses > 0 ? kPredicted : kTracked;
    cv::circle(out, to_image(track.pose.position), 2, colour, -1, cv::LINE_AA);
    cv::arrowedLine(out, to_image(track.pose.position), to_image(track.pose.to_world({0.0, 1.5 * r})),
                    colour, 1, cv::LINE_AA, 0, 0.3);
  }

  const DetectionTally& t = report.observations.tally;
  draw_summary(out, fmt::format("tags {}: cubes {}, reference {}, unknown {}, low margin {}, duplicate {} | "
                                 "tracks {}, structures {} | detect {:.1f} ms",
                                 report.detections.size(), t.cubes, t.reference, t.unknown_id, t.low_margin,
                                 t.duplicate, report.tracks.size(), ws.structures.size(), report.detect_ms));
  return out;
}

cv::Mat draw_calibration_overlay(const cv::Mat& image, const std::vector<TagDetection>& detections,
                                 const CalibrationFit& fit, const std::vector<ReferenceTag>& references) {
  cv::Mat out = bgr_copy(image);
  for (const TagDetection& d : detections) {
    if (std::find(fit.used.begin(), fit.used.end(), d.id) != fit.used.end()) draw_detection(out, d, kReference);
  }
  for (const ReferenceTag& r : references) {
    for (const Vec2& corner : reference_corners(r)) {
      cv::drawMarker(out, point(fit.calibration.to_image(corner, 0.0)), kStructure, cv::MARKER_CROSS, 9, 1);
    }
  }
  draw_summary(out, fmt::format("reference tags {} used, {} missing | reprojection RMS {:.3f} px, max {:.3f} px",
                                 fit.used.size(), fit.missing.size(), fit.rms_px, fit.max_px));
  return out;
}

void write_image_file(const std::filesystem::path& path, const cv::Mat& image) {
  std::vector<std::uint8_t> bytes;
  bool encoded = false;
  try {
    encoded = cv::imencode(path.extension().string(), image, bytes);
  } catch (const cv::Exception&) {
    encoded = false;
  }
  if (!encoded) throw UserError(path.string() + ": cannot encode an image of this type (use .png or .jpg)");
  write_text_file(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace mmc::vision
