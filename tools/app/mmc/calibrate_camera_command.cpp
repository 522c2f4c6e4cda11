// mmc calibrate-camera --setup camera_setup.json --frame FRAME --out calibration.json: fits the
// camera-to-table homography to the reference tags seen in one frame and writes it.

#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/error.hpp"
#include "core/file_format.hpp"
#include "core/json_reader.hpp"
#include "tools/app/cli/arg_parser.hpp"
#include "tools/app/mmc/commands.hpp"
#include "vision/image_file.hpp"
#include "vision/overlay.hpp"
#include "vision/table_calibration.hpp"
#include "vision/tag_detector.hpp"
#include "vision/vision_config.hpp"

namespace mmc::tools {
namespace {

// The smallest frame taken, px a side: a fit needs 4 reference tags, and the detector finds a
// tag only from about 16 px across (vision/tag_detector.hpp), so with their white borders and
// the gaps between them 4 tags need at least this. Real cameras give 1000 px or more.
constexpr int kMinFrameSide = 64;

}  // namespace

int run_calibrate_camera(const Args& args) {
  cli::ArgParser p("mmc calibrate-camera",
                   "Fit the camera-to-table calibration (a homography from image pixels to the table "
                   "plane, after the lens model when one is given) to the fixed reference tags seen in "
                   "one frame, report its reprojection error and write it for `mmc vision`.");
  p.add_required_option("--setup", "camera_setup.json", "reference tag layout, optional lens model and detector");
  p.add_required_option("--frame", "IMAGE", "a frame of the camera showing the reference tags");
  p.add_required_option("--out", "calibration.json", "where to write the calibration");
  p.add_option("--overlay", "PNG", "write the frame with the fitted reference corners drawn on it");
  p.add_option("--max-error", "PX", "fail (exit 1, nothing written) above this RMS error", "1.0", cli::Range::positive());
  if (!p.parse(args, std::cout)) return cli::kExitOk;
  const double max_error = p.get_double("--max-error");  // read first: a typo fails before the fit
  const vision::CalibrationSetup setup = vision::read_calibration_setup(p.get("--setup"));
  const std::string frame_path = p.get("--frame");
  const cv::Mat frame = vision::read_image_file(frame_path, cv::IMREAD_GRAYSCALE);
  if (frame.cols < kMinFrameSide || frame.rows < kMinFrameSide) {
    throw UserError(frame_path + ": the frame is " + std::to_string(frame.cols) + "x" + std::to_string(frame.rows) +
                    " px; a calibration frame must be at least " + std::to_string(kMinFrameSide) +
                    " px a side to show the 4 reference tags a fit needs");
  }

  vision::TagDetector detector(setup.detector.params);
  std::vector<vision::TagDetection> detections;
  vision::CalibrationFit fit;
  try {
    detections = detector.detect(frame);
    fit = vision::fit_table_calibration(detections, setup.references, setup.lens, setup.camera_center);
  } catch (const UserError& e) {
    throw UserError(frame_path + ": " + e.what());  // say which frame the tags were missing from
  }
  if (p.has("--overlay")) {
    vision::write_image_file(p.get("--overlay"), vision::draw_calibration_overlay(frame, detections, fit, setup.references));
  }

  std::cout << fmt::format("reference tags: {} found, {} missing\nreprojection error: RMS {:.3f} px, max {:.3f} px\n",
                           fit.used.size(), fit.missing.size(), fit.rms_px, fit.max_px);
  for (int id : fit.missing) std::cout << "  missing reference tag " << id << "\n";
  if (const auto& c = fit.calibration.camera_center()) {
    std::cout << fmt::format("camera centre: ({:.4f}, {:.4f}, {:.4f}) m{}\n", c->x(), c->y(), c->z(),
                             setup.camera_center ? " (given)" : " (from the lens model)");
  } else {
    std::cout << "camera centre: unknown (give a lens model or camera_center to correct the tag height)\n";
  }
  if (fit.rms_px > max_error) {
    std::cerr << "mmc calibrate-camera: RMS error " << fit.rms_px << " px is above --max-error " << max_error
              << " px; nothing written (check the reference positions and the lens model)\n";
    return cli::kExitFailure;
  }
  write_json_document(p.get("--out"), formats::kCameraCalibration, vision::calibration_to_json(fit, frame.cols, frame.rows, setup.references));
  std::cout << "wrote " << p.get("--out") << "\n";
  return cli::kExitOk;
}

}  // namespace mmc::tools
