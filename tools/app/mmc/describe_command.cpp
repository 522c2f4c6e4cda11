// mmc describe TARGET.json: what a target polyomino is and how it walks.

#include <cmath>
#include <iostream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/json_io.hpp"
#include "tools/app/cli/arg_parser.hpp"
#include "tools/app/mmc/commands.hpp"

namespace mmc::tools {
namespace {

nlohmann::json vec_json(const Vec2& v) { return {v.x(), v.y()}; }

std::string vec_text(const Vec2& v) {
  return fmt::format("({:.3f}, {:.3f})", v.x(), v.y());
}

}  // namespace

int run_describe(const Args& args) {
  cli::ArgParser p("mmc describe", "Describe a target polyomino: size, colours, validity, pivot "
                                   "points and axis, and the displacement of one pivot-walking "
                                   "cycle. Lengths are in units of the cube radius r_C unless "
                                   "--cube-radius gives it in metres.");
  p.add_positional("TARGET.json", "target polyomino file ({\"cubes\": [{\"x\", \"y\", \"type\"}]})");
  p.add_option("--alpha", "DEG", "pivot-walking angle for the displacement", "40");
  p.add_option("--cube-radius", "M", "cube radius in metres (lengths printed in metres)", std::nullopt,
               cli::Range::between(kMinCubeRadius, kMaxCubeRadius));
  p.add_flag("--json", "print one JSON object instead of text");
  if (!p.parse(args, std::cout)) return cli::kExitOk;

  const std::string path = p.positional("TARGET.json");
  const Target target = read_target_file(path);
  const double alpha_deg = p.get_double("--alpha");
  if (alpha_deg == 0.0 || std::abs(alpha_deg) >= 180.0) {
    throw cli::UsageError("mmc describe: --alpha must be non-zero and within (-180, 180) degrees");
  }
  const double alpha = radians(alpha_deg);
  const bool metres = p.has("--cube-radius");
  const double r = metres ? p.get_double("--cube-radius") : 1.0;

  const Polyomino& shape = target.shape;
  const GridBox box = shape.bounding_box();
  const PivotEdge north = shape.north_pivot_edge(r);
  const PivotEdge south = shape.south_pivot_edge(r);
  const Vec2 axis = shape.pivot_axis(r);
  const Vec2 walk = shape.walk_displacement(alpha, r);

  if (p.flag("--json")) {
    nlohmann::json out = {
        {"file", path},
        {"name", target.name},
        {"cubes", shape.size()},
        {"red", shape.count(CubeType::kRed)},
        {"blue", shape.count(CubeType::kBlue)},
        {"valid", shape.is_valid()},
        {"connected", shape.is_connected()},
        {"bounding_box", {{"width", box.width()}, {"height", box.height()}}},
        {"unit", metres ? "m" : "r_C"},
        {"center_of_mass", vec_json(shape.center_of_mass(r))},
        {"north_pivot", {{"point", vec_json(north.midpoint())}, {"west", vec_json(north.west_end)}, {"east", vec_json(north.east_end)}}},
        {"south_pivot", {{"point", vec_json(south.midpoint())}, {"west", vec_json(south.west_end)}, {"east", vec_json(south.east_end)}}},
        {"pivot_axis", {{"vector", vec_json(axis)}, {"length", axis.norm()}, {"heading_deg", degrees(heading_of(axis))}}},
        {"walk", {{"alpha_deg", alpha_deg}, {"displacement", vec_json(walk)}, {"length", walk.norm()}}},
    };
    std::cout << out.dump(2) << "\n";
    return cli::kExitOk;
  }

  const char* unit = metres ? "m" : "r_C";
  std::ostringstream s;
  s << "target: " << (target.name.empty() ? "(unnamed)" : target.name) << "  [" << path << "]\n";
  s << "cubes: " << shape.size() << " (red " << shape.count(CubeType::kRed) << ", blue "
    << shape.count(CubeType::kBlue) << ")\n";
  s << "valid: " << (shape.is_valid() ? "yes" : "no (same-type east-west neighbours repel)") << "\n";
  s << "bounding box: " << box.width() << " x " << box.height() << " cells\n";
  s << "shape (north up, R red, B blue):\n";
  std::istringstream rows(shape.to_ascii());
  for (std::string row; std::getline(rows, row);) s << "  " << row << "\n";
  s << "lengths in " << unit << ", origin at the centre of the south-west cell:\n";
  s << "  centre of mass     " << vec_text(shape.center_of_mass(r)) << "\n";
  s << "  north pivot point  " << vec_text(north.midpoint()) << "  edge " << vec_text(north.west_end)
    << " to " << vec_text(north.east_end) << "\n";
  s << "  south pivot point  " << vec_text(south.midpoint()) << "  edge " << vec_text(south.west_end)
    << " to " << vec_text(south.east_end) << "\n";
  s << fmt::format("  pivot axis a       {}  |a| = {:.3f}, heading {:.1f} deg\n", vec_text(axis), axis.norm(),
                   degrees(heading_of(axis)));
  s << fmt::format("  walk per cycle     {}  |d| = {:.3f} at alpha = {:.1f} deg (2 sin(alpha/2) |a|)\n", vec_text(walk),
                   walk.norm(), alpha_deg);
  std::cout << s.str();
  return cli::kExitOk;
}

}  // namespace mmc::tools
