#include "tests/support/synthetic_lab.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

#include "core/polyomino.hpp"
#include "vision/tag_detector.hpp"

namespace mmc::testing {
namespace {

constexpr double kCubeRadius = 0.001;
constexpr double kWorkspaceWidth = 0.068;
constexpr double kWorkspaceHeight = 0.052;
constexpr double kReferenceSize = 0.003;   // detection quad edge
constexpr double kReferenceOffset = 0.0025;  // centres outside the walls

Polyomino shape(std::vector<Cell> cells) { return Polyomino(std::move(cells)); }

// Small valid shapes a lab run produces: singles, dominoes, trominoes, tetrominoes.
std::vector<Polyomino> shapes() {
  const CubeType r = CubeType::kRed;
  const CubeType b = CubeType::kBlue;
  return {shape({{{0, 0}, r}}),
          shape({{{0, 0}, b}}),
          shape({{{0, 0}, r}, {{0, 1}, b}}),
          shape({{{0, 0}, r}, {{1, 0}, b}}),
          shape({{{0, 0}, r}, {{1, 0}, b}, {{0, 1}, r}}),
          shape({{{0, 0}, b}, {{0, 1}, r}, {{0, 2}, b}}),
          shape({{{0, 0}, r}, {{1, 0}, b}, {{0, 1}, b}, {{1, 1}, r}}),
          shape({{{0, 0}, r}, {{1, 0}, b}, {{2, 0}, r}, {{1, 1}, b}})};
}

}  // namespace

Configuration random_configuration(int cubes, std::uint64_t seed, const Workspace& workspace, double r) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const std::vector<Polyomino> catalogue = shapes();
  Configuration config;
  config.workspace = workspace;
  config.cube_radius = r;
  config.field = {kPi * (2.0 * unit(rng) - 1.0), Elevation::kNeutral};
  int attempts = 0;
  while (static_cast<int>(config.cubes.size()) < cubes) {
    if (++attempts > 100000) throw std::runtime_error("random_configuration: no room for the cubes");
    const Polyomino& s = catalogue[static_cast<std::size_t>(rng() % catalogue.size())];
    if (static_cast<int>(config.cubes.size() + s.size()) > cubes) continue;
    const double theta = config.field.azimuth + (2.0 * unit(rng) - 1.0) * radians(3.0);
    const Pose2 frame{{unit(rng) * workspace.width, unit(rng) * workspace.height}, theta};
    std::vector<CubeState> placed;
    bool fits = true;
    for (const Cell& c : s.cells()) {
      const Vec2 p = frame.to_world(Polyomino::cell_center(c.pos, r));
      const double wall = 2.0 * r;
      fits = fits && p.x() > wall && p.y() > wall && p.x() < workspace.width - wall &&
             p.y() < workspace.height - wall;
      for (const CubeState& other : config.cubes) {
        fits = fits && (other.pose.position - p).norm() > 4.0 * r;  // one edge of clearance
      }
      placed.push_back({c.type, {p, theta}, std::nullopt});
    }
    if (fits) config.cubes.insert(config.cubes.end(), placed.begin(), placed.end());
  }
  return config;
}

vision::LensModel lens_of(const sim::PinholeCamera& camera, bool with_distortion) {
  vision::LensModel lens;
  lens.camera_matrix = camera.camera_matrix();
  if (with_distortion) lens.distortion.assign(camera.distortion().begin(), camera.distortion().end());
  return lens;
}

SyntheticLab::SyntheticLab(const LabOptions& o)
    : truth_(random_configuration(o.cubes, o.seed, {kWorkspaceWidth, kWorkspaceHeight}, kCubeRadius)),
      camera_(sim::PinholeCamera::overhead({.width = 1280,
                                            .height = 1024,
                                            .focal_px = 4800.0,
                                            .height_m = 0.3,
                                            .aim = {0.5 * kWorkspaceWidth, 0.5 * kWorkspaceHeight},
                                            .tilt = o.tilt,
                                            .yaw = o.yaw,
                                            .distortion = o.distortion})),
      family_(o.family) {
  tag_table_.family = o.family;
  for (std::size_t i = 0; i < truth_.cubes.size(); ++i) {
    tag_table_.cubes.push_back({static_cast<int>(i), truth_.cubes[i].type});
  }
  // Six tags on the frame around the walls, ids from the top of the family's range.
  const double d = kReferenceOffset;
  const std::vector<Vec2> centres = {{-d, -d},
                                     {0.5 * kWorkspaceWidth, -d},
                                     {kWorkspaceWidth + d, -d},
                                     {-d, kWorkspaceHeight + d},
                                     {0.5 * kWorkspaceWidth, kWorkspaceHeight + d},
                                     {kWorkspaceWidth + d, kWorkspaceHeight + d}};
  for (std::size_t k = 0; k < centres.size(); ++k) {
    references_.push_back({family_.size() - 1 - static_cast<int>(k), {centres[k], 0.1 * static_cast<double>(k)},
                           kReferenceSize});
  }
}

sim::CameraScene SyntheticLab::scene() const {
  sim::CameraScene scene;
  for (const vision::CubeTag& c : tag_table_.cubes) scene.cube_tags.push_back(c.tag);
  for (const vision::ReferenceTag& r : references_) scene.table_tags.push_back({r.id, r.pose, r.size});
  return scene;
}

cv::Mat SyntheticLab::render(const Configuration& config, const sim::CameraScene& scene,
                             std::uint64_t noise_seed) const {
  sim::ImagingEffects effects;
  effects.noise_seed = noise_seed;
  return sim::render_camera_frame(config, camera_, family_.family(), scene, effects);
}

vision::CalibrationFit SyntheticLab::calibrate(bool with_lens_distortion) const {
  vision::DetectorParams params;
  params.family = family_.name();
  vision::TagDetector detector(params);
  return vision::fit_table_calibration(detector.detect(render()), references_,
                                       lens_of(camera_, with_lens_distortion), std::nullopt);
}

vision::PipelineConfig SyntheticLab::pipeline_config(const vision::CalibrationFit& fit) const {
  vision::PipelineConfig config;
  config.tags = tag_table_;
  config.calibration = {fit.calibration, camera_.width(), camera_.height(), references_};
  config.detector.params.family = family_.name();
  config.tag_height = 2.0 * truth_.cube_radius;
  config.workspace = truth_.workspace;
  config.cube_radius = truth_.cube_radius;
  return config;
}

}  // namespace mmc::testing
