#include "vision/vision_config.hpp"

#include <nlohmann/json.hpp>

#include "core/file_format.hpp"
#include "core/image_size.hpp"

namespace mmc::vision {
namespace {

std::filesystem::path relative_to(const std::filesystem::path& file, const std::string& path) {
  const std::filesystem::path p(path);
  return p.is_absolute() ? p : file.parent_path() / p;
}

VisionSourceSpec source_from_json(const JsonReader& in, const std::filesystem::path& file) {
  in.expect_keys({}, {"lcm", "camera", "video", "images"});
  if (in.json().size() != 1) in.fail("expected exactly one of \"lcm\", \"camera\", \"video\", \"images\"");
  if (const auto lcm = in.find("lcm")) return LcmFrameSpec{lcm->string()};
  if (const auto camera = in.find("camera")) {
    camera->expect_keys({"device"}, {"width", "height", "fps", "api"});
    CameraSourceSpec spec;
    spec.device = camera->at("device").string();
    if (const auto api = camera->find("api")) {
      spec.api = api->string();
      if (!capture_api(spec.api)) api->fail("unknown capture api (expected \"v4l2\", \"gstreamer\", \"ffmpeg\" or \"any\")");
    }
    if (const auto v = camera->find("width")) spec.width = v->int32();
    if (const auto v = camera->find("height")) spec.height = v->int32();
    if (const auto v = camera->find("fps")) spec.fps = v->positive_number();
    if (spec.width < 0 || spec.height < 0 || spec.width > kMaxImageSide || spec.height > kMaxImageSide) {
      camera->fail("width and height must be from 1 to " + std::to_string(kMaxImageSide) + " px (or left out)");
    }
    return FrameSourceSpec{spec};
  }
  if (const auto video = in.find("video")) return FrameSourceSpec{VideoFileSpec{relative_to(file, video->string())}};
  const JsonReader images = in.at("images");
  images.expect_keys({"path", "fps"});
  return FrameSourceSpec{ImageDirectorySpec{relative_to(file, images.at("path").string()),
                                            images.at("fps").positive_number()}};
}

DetectorSettings detector_or_default(const JsonReader& in, const std::string& family) {
  if (const auto d = in.find("detector")) return detector_settings_from_json(*d, family);
  DetectorSettings s;
  s.params.family = family;
  return s;
}

}  // namespace

VisionConfig read_vision_config(const std::filesystem::path& path) {
  const nlohmann::json doc = read_json_document(path, {formats::kVision});
  const JsonReader in(doc, path.string());
  in.expect_keys({"source", "tag_table", "calibration", "workspace", "cube_radius", "tag_height"},
                 {"lcm_url", "detector", "tracking", "structures", "overlay"});
  VisionConfig config;
  if (const auto url = in.find("lcm_url")) config.lcm_url = url->string();
  config.source = source_from_json(in.at("source"), path);
  PipelineConfig& p = config.pipeline;
  const std::filesystem::path calibration = relative_to(path, in.at("calibration").string());
  p.calibration = read_calibration_file(calibration);
  ReservedTags references{{}, "a reference tag of " + calibration.string()};
  for (const ReferenceTag& r : p.calibration.references) references.ids.push_back(r.id);
  p.tags = read_tag_table_file(relative_to(path, in.at("tag_table").string()), references);
  p.detector = detector_or_default(in, p.tags.family);
  const JsonReader ws = in.at("workspace");
  ws.expect_keys({"width", "height"});
  p.workspace = {ws.at("width").positive_number(), ws.at("height").positive_number()};
  p.cube_radius = in.at("cube_radius").positive_number();
  p.tag_height = in.at("tag_height").non_negative_number();
  if (const auto t = in.find("tracking")) p.tracking = tracker_params_from_json(*t);
  if (const auto s = in.find("structures")) p.structures = connection_tolerance_from_json(*s);
  if (const auto o = in.find("overlay")) {
    o->expect_keys({"path"}, {"period"});
    const auto period = o->find("period");
    config.overlay = OverlaySpec{relative_to(path, o->at("path").string()),
                                 period ? period->positive_number() : OverlaySpec{}.period_s};
  }
  return config;
}

CalibrationSetup read_calibration_setup(const std::filesystem::path& path) {
  const nlohmann::json doc = read_json_document(path, {formats::kCameraSetup});
  const JsonReader in(doc, path.string());
  in.expect_keys({"family", "reference_tags"}, {"lens", "camera_center", "detector"});
  const JsonReader family = in.at("family");
  tag_family_size_from_json(family);
  CalibrationSetup setup;
  setup.references = reference_tags_from_json(in.at("reference_tags"));
  if (setup.references.size() < 4) in.at("reference_tags").fail("at least 4 reference tags are needed");
  if (const auto l = in.find("lens")) setup.lens = lens_from_json(*l);
  if (const auto c = in.find("camera_center")) setup.camera_center = camera_center_from_json(*c);
  setup.detector = detector_or_default(in, family.string());
  return setup;
}

}  // namespace mmc::vision
