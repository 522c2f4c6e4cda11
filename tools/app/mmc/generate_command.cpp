// mmc generate target|config|shape ...: planning instances as JSON files.

#include <cstdint>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "core/file_format.hpp"
#include "core/json_io.hpp"
#include "planner/instance_generators.hpp"
#include "planner/shape_library.hpp"
#include "tools/app/cli/arg_parser.hpp"
#include "tools/app/mmc/commands.hpp"

namespace mmc::tools {
namespace {

constexpr const char* kUsage =
    "usage: mmc generate KIND [options]   (mmc generate KIND --help for details)\n\n"
    "Write a planning instance as JSON (to --out, or to standard output).\n\nkinds:\n"
    "  target    a random valid target grown from a seed\n"
    "  config    a random initial configuration of a target's cubes\n"
    "  shape     a named shape of the shapes suite (rectangles HxW, letters, plus)\n";

void add_out_option(cli::ArgParser& p) {
  p.add_option("--out", "FILE.json", "where to write (default: standard output)");
}

int emit(const cli::ArgParser& p, FileFormat format, const nlohmann::json& value) {
  if (p.has("--out")) {
    write_json_document(p.get("--out"), format, value);
  } else {
    std::cout << with_format(value, format).dump(2) << "\n";
  }
  return cli::kExitOk;
}

// --seed is declared with Range::at_least(0).
std::uint64_t seed_of(const cli::ArgParser& p) { return static_cast<std::uint64_t>(p.get_int("--seed")); }

int int_option(const cli::ArgParser& p, const std::string& name) {
  const long long v = p.get_int(name);
  if (v < INT32_MIN || v > INT32_MAX) throw cli::UsageError(name + " is out of range");
  return static_cast<int>(v);
}

int generate_target(const Args& args) {
  cli::ArgParser p("mmc generate target",
                   "A random valid target polyomino of N cubes, R of them red, grown cell by cell "
                   "from one cube (any 0 <= R <= N works: one-colour targets are columns).");
  p.add_option("--cubes", "N", "number of cubes (required)");
  p.add_option("--red", "R", "number of red cubes (default: N/2 rounded down)");
  p.add_required_option("--seed", "S", "random seed", cli::Range::at_least(0));
  add_out_option(p);
  if (!p.parse(args, std::cout)) return cli::kExitOk;
  const int cubes = int_option(p, "--cubes");
  const int red = p.has("--red") ? int_option(p, "--red") : cubes / 2;
  const std::uint64_t seed = seed_of(p);
  const Target target{planner::random_target(cubes, red, seed),
                      "random n=" + std::to_string(cubes) + " red=" + std::to_string(red) +
                          " seed=" + std::to_string(seed)};
  return emit(p, formats::kTarget, to_json(target));
}

int generate_config(const Args& args) {
  cli::ArgParser p("mmc generate config",
                   "A random initial configuration holding the cubes of a target: cubes on a "
                   "lattice of pitch 2 r_C turned to a random field azimuth, without overlap, "
                   "one cube radius clear of the walls; cubes that land side by side connect.");
  p.add_option("--target", "T.json", "target whose cube colours to place (required)");
  p.add_option("--workspace", "WxH", "workspace inside the walls, in multiples of r_C", "50x50");
  p.add_required_option("--seed", "S", "random seed", cli::Range::at_least(0));
  p.add_option("--cube-radius", "M", "cube radius r_C in metres",
               nlohmann::json(planner::kDefaultCubeRadius).dump(), cli::Range::between(kMinCubeRadius, kMaxCubeRadius));
  p.add_flag("--no-contacts", "keep every cube apart (no sub-assemblies at the start)");
  add_out_option(p);
  p.set_epilog("The file is in metres: a 50x50 workspace with r_C = 0.0005 m is 0.025 m square.");
  if (!p.parse(args, std::cout)) return cli::kExitOk;
  const Target target = read_target_file(p.get("--target"));
  const auto [width, height] = cli::parse_size(p.get("--workspace"), "--workspace", kMaxWorkspace);
  planner::RandomConfigurationOptions options;
  options.cube_radius = p.get_double("--cube-radius");
  options.workspace = {width * options.cube_radius, height * options.cube_radius};
  options.allow_contacts = !p.flag("--no-contacts");
  return emit(p, formats::kConfiguration, to_json(planner::random_configuration(target.shape, options, seed_of(p))));
}

int generate_shape(const Args& args) {
  cli::ArgParser p("mmc generate shape", "A named target shape of the shapes suite.");
  p.add_positional("NAME", "3x3, 5x2, 2x5, 10x1, 1x10 (any HxW rectangle, height x width), "
                           "C, S, A, O, I, H or plus");
  p.add_option("--colouring", "C", "checkerboard or columns (columns alternate red and blue)",
               "checkerboard");
  add_out_option(p);
  if (!p.parse(args, std::cout)) return cli::kExitOk;
  const std::string colouring_name = p.get("--colouring");
  const auto colouring = planner::parse_colouring(colouring_name);
  if (!colouring) {
    throw cli::UsageError("--colouring must be checkerboard or columns, got \"" + colouring_name + "\"");
  }
  return emit(p, formats::kTarget, to_json(planner::named_shape(p.positional("NAME"), *colouring)));
}

}  // namespace

int run_generate(const Args& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    (args.empty() ? std::cerr : std::cout) << kUsage;
    return args.empty() ? cli::kExitUsage : cli::kExitOk;
  }
  const Args rest(args.begin() + 1, args.end());
  if (args[0] == "target") return generate_target(rest);
  if (args[0] == "config") return generate_config(rest);
  if (args[0] == "shape") return generate_shape(rest);
  throw cli::UsageError("mmc generate: unknown kind \"" + args[0] + "\" (expected target, config or shape)");
}

}  // namespace mmc::tools
