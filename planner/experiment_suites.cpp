#include "planner/experiment_suites.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <utility>

#include "core/error.hpp"
#include "planner/portable_random.hpp"
#include "planner/shape_library.hpp"

namespace mmc::planner {
namespace {

constexpr std::array<std::pair<Suite, std::string_view>, 5> kSuiteNames = {{
    {Suite::kSize, "size"},
    {Suite::kShapes, "shapes"},
    {Suite::kWorkspace, "workspace"},
    {Suite::kRatio, "ratio"},
    {Suite::kReliability, "reliability"},
}};

// Workspace suite, in r_C: squares of growing size, then rectangles of about 50x50's area.
constexpr std::array<std::pair<int, int>, 8> kWorkspaces = {{
    {30, 30}, {50, 50}, {70, 70}, {100, 100}, {70, 35}, {35, 70}, {100, 25}, {25, 100},
}};

ParameterPoint random_point(std::string label, int cubes, int red, double width = 50.0, double height = 50.0) {
  InstanceParameters p;
  p.cubes = cubes;
  p.red = red;
  p.workspace_width = width;
  p.workspace_height = height;
  return {0, std::move(label), std::move(p)};
}

std::vector<ParameterPoint> unnumbered_points(Suite suite) {
  std::vector<ParameterPoint> points;
  switch (suite) {
    case Suite::kSize:
      for (int n = 5; n <= 12; ++n) points.push_back(random_point("n=" + std::to_string(n), n, n / 2));
      break;
    case Suite::kShapes:
      for (const Target& t : shapes_suite()) {
        // shapes_suite names each shape "<name> <colouring>".
        const std::size_t space = t.name.rfind(' ');
        assert(space != std::string::npos);
        ParameterPoint point = random_point(t.name.substr(0, space) + "-" + t.name.substr(space + 1),
                                            static_cast<int>(t.shape.size()),
                                            static_cast<int>(t.shape.count(CubeType::kRed)));
        point.parameters.shape = t.name.substr(0, space);
        point.parameters.colouring = t.name.substr(space + 1);
        points.push_back(std::move(point));
      }
      break;
    case Suite::kWorkspace:
      for (const auto& [w, h] : kWorkspaces) {
        points.push_back(random_point(std::to_string(w) + "x" + std::to_string(h), 10, 5, w, h));
      }
      break;
    case Suite::kRatio:
      for (int red = 0; red <= 10; ++red) points.push_back(random_point("n_red=" + std::to_string(red), 10, red));
      break;
    case Suite::kReliability:
      for (const int n : {8, 10}) points.push_back(random_point("n=" + std::to_string(n), n, n / 2));
      break;
  }
  return points;
}

Target target_of(const InstanceParameters& p, std::uint64_t seed) {
  if (!p.shape.empty()) {
    const auto colouring = parse_colouring(p.colouring);
    if (!colouring) throw UserError("unknown colouring \"" + p.colouring + "\" of shape " + p.shape);
    return named_shape(p.shape, *colouring);
  }
  return {random_target(p.cubes, p.red, seed),
          "random n=" + std::to_string(p.cubes) + " red=" + std::to_string(p.red) + " seed=" + std::to_string(seed)};
}

}  // namespace

std::string_view to_string(Suite suite) {
  for (const auto& [s, name] : kSuiteNames) {
    if (s == suite) return name;
  }
  assert(false && "every suite has a name");
  return "";
}

std::optional<Suite> parse_suite(std::string_view text) {
  for (const auto& [s, name] : kSuiteNames) {
    if (name == text) return s;
  }
  return std::nullopt;
}

std::string_view suite_description(Suite suite) {
  switch (suite) {
    case Suite::kSize: return "random targets of n = 5..12 cubes, n_red = floor(n/2), in a 50x50 r_C workspace";
    case Suite::kShapes:
      return "the named shapes (rectangles HxW in column and checkerboard colourings, letters and plus in "
             "checkerboard) in a 50x50 r_C workspace";
    case Suite::kWorkspace:
      return "random targets of 10 cubes (5 red) in squares of 30x30 to 100x100 r_C and in rectangles of about "
             "50x50's area (70x35 to 25x100)";
    case Suite::kRatio: return "random targets of 10 cubes with n_red = 0..10 in a 50x50 r_C workspace";
    case Suite::kReliability:
      return "random targets of 8 and 10 cubes (n_red = n/2, 50x50 r_C), each plan replayed open-loop from its "
             "start with every structure moved by up to 0.01, 0.05, 0.2 and 0.5 r_C";
  }
  assert(false && "every suite has a description");
  return "";
}

std::string suite_names() {
  std::string names;
  for (const auto& [s, name] : kSuiteNames) names += (names.empty() ? "" : "|") + std::string(name);
  return names;
}

std::vector<ParameterPoint> suite_points(Suite suite) {
  std::vector<ParameterPoint> points = unnumbered_points(suite);
  for (std::size_t i = 0; i < points.size(); ++i) points[i].index = static_cast<int>(i);
  return points;
}

std::string Instance::key() const {
  return std::string(to_string(suite)) + "/" + point.label + "/" + std::to_string(sample) + "/seed=" +
         std::to_string(base_seed) + "/" + std::string(to_string(strategy)) + (allow_contacts ? "/contacts" : "");
}

std::vector<Instance> point_instances(Suite suite, const ParameterPoint& point, int sample, const SuiteOptions& options) {
  const InstanceParameters& p = point.parameters;
  const std::string suite_name(to_string(suite));
  const std::string base_tag = suite_name + "/" + point.label + "/" + std::to_string(sample);
  Instance base;
  base.suite = suite;
  base.point = point;
  base.sample = sample;
  base.base_seed = options.seed;
  base.seed = derive_seed(options.seed, base_tag + "/target");
  base.config_seed = derive_seed(options.seed, base_tag + "/start");
  base.perturbation_seed = derive_seed(options.seed, suite_name + "/" + point.label + "/" + std::to_string(sample) + "/perturbation");
  base.allow_contacts = options.allow_contacts;
  base.target = target_of(p, base.seed);

  const double r = options.cube_radius;
  RandomConfigurationOptions config;
  config.workspace = {p.workspace_width * r, p.workspace_height * r};
  config.cube_radius = r;
  config.allow_contacts = options.allow_contacts;
  base.start = random_configuration(base.target.shape, config, base.config_seed);

  std::vector<Instance> instances;
  for (const Strategy s : options.strategies) {
    instances.push_back(base);
    instances.back().strategy = s;
  }
  return instances;
}

std::vector<Instance> suite_instances(Suite suite, const SuiteOptions& options) {
  if (options.samples < 0) throw UserError("the number of samples must not be negative");
  if (options.strategies.empty()) throw UserError("an experiment needs at least one strategy");
  const std::vector<ParameterPoint> all = suite_points(suite);
  std::string labels;
  for (const ParameterPoint& p : all) labels += (labels.empty() ? "" : ", ") + p.label;
  const auto wanted = [&](const ParameterPoint& p) {
    return options.points.empty() || std::find(options.points.begin(), options.points.end(), p.label) != options.points.end();
  };
  for (const std::string& label : options.points) {
    if (std::none_of(all.begin(), all.end(), [&](const ParameterPoint& p) { return p.label == label; })) {
      throw UserError("the " + std::string(to_string(suite)) + " suite has no point \"" + label + "\" (its points: " + labels + ")");
    }
  }

  std::vector<Instance> instances;
  std::size_t group = 0;
  for (int sample = 0; sample < options.samples; ++sample) {
    for (const ParameterPoint& point : all) {
      if (!wanted(point)) continue;
      std::vector<Instance> strategies = point_instances(suite, point, sample, options);
      const auto turn = static_cast<std::ptrdiff_t>(group++ % strategies.size());
      std::rotate(strategies.begin(), strategies.begin() + turn, strategies.end());
      for (Instance& i : strategies) instances.push_back(std::move(i));
    }
  }
  return instances;
}

}  // namespace mmc::planner
