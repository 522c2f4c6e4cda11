#pragma once
// The experiment suites (docs/architecture.md, "Experiments") as lists of planning instances.
//
// A suite is a list of parameter points; an instance is one point × one sample × one strategy,
// with its target and start configuration drawn from seeds that depend only on the base seed,
// the suite, the point's label and the sample index. So an instance is the same whatever else
// is run with it (other points, other sample counts, other strategies, shards), and the three
// strategies of one sample plan the very same problem.
//
// The suites (workspace sizes in cube radii r_C, as the literature states them):
//   size         n = 5…12 cubes, n_red = ⌊n/2⌋, 50×50; points "n=5" … "n=12".
//   shapes       the named shapes of shapes_suite() (rectangles in both colourings, the letters
//                and the plus sign in checkerboard), 50×50; points "3x3-columns", "plus-checkerboard".
//   workspace    n = 10, n_red = 5, in squares 30×30, 50×50, 70×70, 100×100 (size) and in
//                rectangles of about the area of 50×50: 70×35, 35×70, 100×25, 25×100 (aspect
//                ratio); points "30x30" … "25x100".
//   ratio        n = 10 with n_red = 0…10, 50×50; points "n_red=0" … "n_red=10".
//   reliability  n = 8 and n = 10, n_red = n/2, 50×50; points "n=8", "n=10". Each plan is then
//                replayed open-loop, as the coils would play it, from its start with every
//                structure moved by at most 0.01, 0.05, 0.2 and 0.5 r_C (kReliabilityPerturbations,
//                planner/plan_robustness.hpp): what a lab needs to know is whether a plan
//                survives the small errors of a real placement or of the camera.
//
// Starts: by default every cube starts alone (allow_contacts = false), as in the literature's
// experiments, so every start is the TCSA graph's node of single cubes and the success rate
// measures planning alone. With allow_contacts cubes may land side by side and connect, as on
// the real table; a start whose structures are not a node of the target's graph then fails at
// once, and the records say so (start_in_graph) so that the report counts those apart.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/configuration.hpp"
#include "core/json_io.hpp"
#include "planner/connection_options.hpp"
#include "planner/instance_generators.hpp"

namespace mmc::planner {

enum class Suite { kSize, kShapes, kWorkspace, kRatio, kReliability };
/// The start displacements (r_C) the reliability suite replays its plans from.
inline constexpr std::array<double, 4> kReliabilityPerturbations = {0.01, 0.05, 0.2, 0.5};
inline constexpr std::array<Suite, 5> kAllSuites = {Suite::kSize, Suite::kShapes, Suite::kWorkspace, Suite::kRatio,
                                                    Suite::kReliability};
std::string_view to_string(Suite suite);  // "size", "shapes", "workspace", "ratio", "reliability"
std::optional<Suite> parse_suite(std::string_view text);
/// "size|shapes|workspace|ratio|reliability", for help texts and errors.
std::string suite_names();

/// One line on what the suite varies, for help texts and reports.
std::string_view suite_description(Suite suite);

/// What one parameter point fixes.
struct InstanceParameters {
  int cubes = 0;                  // n
  int red = 0;                    // n_red
  double workspace_width = 50.0;  // r_C
  double workspace_height = 50.0;  // r_C
  std::string shape;              // a named shape ("3x3", "plus"), empty for a random target
  std::string colouring;          // of the named shape ("columns", "checkerboard")
  bool operator==(const InstanceParameters&) const = default;
};

struct ParameterPoint {
  int index = 0;      // place in the suite's full list of points: the order reports use
  std::string label;  // unique within the suite, without spaces: "n=8", "3x3-columns", "100x25"
  InstanceParameters parameters;
  bool operator==(const ParameterPoint&) const = default;
};

/// Every point of `suite`, in order.
std::vector<ParameterPoint> suite_points(Suite suite);

struct SuiteOptions {
  int samples = 10;  // per parameter point
  std::vector<Strategy> strategies = {Strategy::kMinDist, Strategy::kGrowLargest, Strategy::kGrowSmallest};
  std::uint64_t seed = 1;  // base seed
  bool allow_contacts = false;
  /// Labels of the points to keep (all when empty); an unknown label is a UserError naming the
  /// suite's labels.
  std::vector<std::string> points;
  double cube_radius = kDefaultCubeRadius;  // m; workspaces in r_C scale with it
};

struct Instance {
  Suite suite = Suite::kSize;
  ParameterPoint point;
  int sample = 0;
  std::uint64_t base_seed = 0;
  /// The target is random_target(n, n_red, seed) (named shapes need no seed) and the start is
  /// random_configuration(target, ..., config_seed); open-loop replays of the plan start from
  /// copies of the start moved with seeds drawn from perturbation_seed. Recorded so that any
  /// instance can be rebuilt by hand.
  std::uint64_t seed = 0;
  std::uint64_t config_seed = 0;
  std::uint64_t perturbation_seed = 0;
  bool allow_contacts = false;
  Strategy strategy = Strategy::kMinDist;
  Target target;
  Configuration start;

  /// "size/n=8/3/seed=1/min-dist" (suite/point/sample/base seed/strategy, and "/contacts" when
  /// contacts are allowed): stable, unique within any run, the resume key of result files.
  std::string key() const;
  bool operator==(const Instance&) const = default;
};

/// The instance of `point` of `suite`, sample `sample`, for every strategy of `options` (in
/// the order of `options.strategies`). Throws UserError when the cubes do not fit.
std::vector<Instance> point_instances(Suite suite, const ParameterPoint& point, int sample, const SuiteOptions& options);

/// The instances of a suite: for each sample, for each kept point, the strategies — rotated by
/// one place per (sample, point), so that sharding by index % N (whatever N) mixes the
/// strategies instead of giving one shard all of one strategy.
std::vector<Instance> suite_instances(Suite suite, const SuiteOptions& options);

}  // namespace mmc::planner
