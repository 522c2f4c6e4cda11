#include "core/file_format.hpp"
#include "core/json_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>
#include <tuple>

#include <nlohmann/json.hpp>

#include "core/overloaded.hpp"

namespace mmc {

// Physical ranges of what files may say (docs/formats.md): beyond them the simulator's Box2D world
// asserts or a single motion runs for hours.
namespace {
constexpr double kMaxAngle = 1e4;        // rad (headings, azimuths, one rotation)
constexpr double kMaxSpeed = 1e3;        // cube radii per second
constexpr double kMaxTurnRate = 1e3;     // rad/s
constexpr double kMaxWait = 3600.0;      // s
constexpr int kMaxCycles = 1000;

CubeType read_cube_type(const JsonReader& in) {
  const std::string text = in.string();
  const auto type = parse_cube_type(text);
  if (!type) in.fail("unknown cube type \"" + text + "\" (expected \"red\" or \"blue\")");
  return *type;
}

Elevation read_elevation(const JsonReader& in) {
  const std::string text = in.string();
  const auto e = parse_elevation(text);
  if (!e) {
    in.fail("unknown elevation \"" + text + "\" (expected \"neutral\", \"south-up\" or \"north-up\")");
  }
  return *e;
}

// Cubes may not interpenetrate: their inscribed circles (radius r) must not overlap by more
// than the simulator's contact slop.
constexpr double kMinCenterDistance = 1.9;  // in r_C
// A cube resting against a wall may sink into it by the contact slop.
constexpr double kWallMargin = 0.95;  // in r_C

}  // namespace

nlohmann::json to_json(const Polyomino& shape) {
  nlohmann::json cubes = nlohmann::json::array();
  for (const Cell& c : shape.cells()) {
    cubes.push_back({{"x", c.pos.x}, {"y", c.pos.y}, {"type", to_string(c.type)}});
  }
  return {{"cubes", cubes}};
}

nlohmann::json to_json(const Target& target) {
  nlohmann::json j = to_json(target.shape);
  if (!target.name.empty()) j["name"] = target.name;
  return j;
}

nlohmann::json to_json(const Configuration& config) {
  nlohmann::json cubes = nlohmann::json::array();
  for (const CubeState& c : config.cubes) {
    nlohmann::json cube = {{"type", to_string(c.type)},
                           {"x", c.pose.position.x()},
                           {"y", c.pose.position.y()},
                           {"theta", c.pose.theta}};
    if (c.velocity) {
      cube["vx"] = c.velocity->linear.x();
      cube["vy"] = c.velocity->linear.y();
      cube["omega"] = c.velocity->angular;
    }
    cubes.push_back(std::move(cube));
  }
  nlohmann::json j = {{"workspace", {{"width", config.workspace.width}, {"height", config.workspace.height}}},
                      {"cube_radius", config.cube_radius},
                      {"field",
                       {{"azimuth", config.field.azimuth}, {"elevation", to_string(config.field.elevation)}}},
                      {"cubes", cubes}};
  if (!config.bond_cooldowns.empty()) {
    nlohmann::json cooldowns = nlohmann::json::array();
    for (const BondCooldown& c : config.bond_cooldowns) cooldowns.push_back({{"a", c.a}, {"b", c.b}, {"steps", c.steps}});
    j["bond_cooldowns"] = cooldowns;
  }
  return j;
}

nlohmann::json to_json(const Motion& motion) {
  return std::visit(Overloaded{
                        [](const Rotate& r) { return nlohmann::json{{"rotate", r.angle}}; },
                        [](const PivotWalk& w) {
                          return nlohmann::json{
                              {"pivot_walk", {{"alpha", w.alpha}, {"cycles", w.cycles}}}};
                        },
                        [](const Wait& w) { return nlohmann::json{{"wait", w.seconds}}; },
                        [](const SetElevation& e) {
                          return nlohmann::json{{"elevation", to_string(e.elevation)}};
                        },
                    },
                    motion);
}

nlohmann::json to_json(const std::vector<Motion>& motions) {
  nlohmann::json list = nlohmann::json::array();
  for (const Motion& m : motions) list.push_back(to_json(m));
  return {{"motions", list}};
}

Polyomino polyomino_from_json(const JsonReader& in) {
  in.expect_keys({"cubes"}, {"name"});
  const JsonReader cubes = in.at("cubes");
  std::vector<Cell> cells;
  std::set<GridPos> seen;
  for (const JsonReader& cube : cubes.elements()) {
    cube.expect_keys({"x", "y", "type"});
    const auto coordinate = [](const JsonReader& v) {
      const int k = v.int32();
      if (std::abs(k) > Polyomino::kMaxSpan / 2) v.fail("a cell coordinate must be within ±" + std::to_string(Polyomino::kMaxSpan / 2));
      return k;
    };
    const Cell cell{{coordinate(cube.at("x")), coordinate(cube.at("y"))}, read_cube_type(cube.at("type"))};
    if (!seen.insert(cell.pos).second) {
      cube.fail("overlapping cells: another cube is already at (" + std::to_string(cell.pos.x) +
                ", " + std::to_string(cell.pos.y) + ")");
    }
    cells.push_back(cell);
  }
  if (cells.empty()) cubes.fail("a polyomino needs at least one cube");
  return Polyomino(std::move(cells));
}

Target target_from_json(const JsonReader& in) {
  Target t{polyomino_from_json(in), ""};
  if (!t.shape.is_connected()) in.at("cubes").fail("target is not connected: every cube must share a face with the rest");
  if (const auto name = in.find("name")) t.name = name->string();
  return t;
}

Configuration configuration_from_json(const JsonReader& in) {
  in.expect_keys({"workspace", "cube_radius", "field", "cubes"}, {"bond_cooldowns"});
  Configuration config;
  const JsonReader ws = in.at("workspace");
  ws.expect_keys({"width", "height"});
  config.cube_radius = in.at("cube_radius").number_in(kMinCubeRadius, kMaxCubeRadius, "m");
  const double r = config.cube_radius;
  config.workspace = {ws.at("width").number_in(0.0, kMaxWorkspace * r, "m (10^4 cube radii)"),
                      ws.at("height").number_in(0.0, kMaxWorkspace * r, "m (10^4 cube radii)")};
  const JsonReader field = in.at("field");
  field.expect_keys({"azimuth", "elevation"});
  config.field = {field.at("azimuth").number_in(-kMaxAngle, kMaxAngle, "rad"), read_elevation(field.at("elevation"))};
  if (2.0 * r >= config.workspace.width || 2.0 * r >= config.workspace.height) {
    ws.fail("workspace is smaller than one cube (cube_radius " + std::to_string(r) + " m)");
  }
  const std::vector<JsonReader> cubes = in.at("cubes").elements();
  if (cubes.size() > kMaxCubes) in.at("cubes").fail("more than " + std::to_string(kMaxCubes) + " cubes");
  for (const JsonReader& cube : cubes) {
    cube.expect_keys({"type", "x", "y", "theta"}, {"vx", "vy", "omega"});
    CubeState c;
    c.type = read_cube_type(cube.at("type"));
    c.pose = {{cube.at("x").number(), cube.at("y").number()}, cube.at("theta").number_in(-kMaxAngle, kMaxAngle, "rad")};
    const auto vx = cube.find("vx");
    const auto vy = cube.find("vy");
    const auto omega = cube.find("omega");
    const double max_speed = kMaxSpeed * r;
    if (vx || vy || omega) {
      c.velocity = Twist2{{vx ? vx->number_in(-max_speed, max_speed, "m/s (1000 cube radii per second)") : 0.0,
                           vy ? vy->number_in(-max_speed, max_speed, "m/s (1000 cube radii per second)") : 0.0},
                          omega ? omega->number_in(-kMaxTurnRate, kMaxTurnRate, "rad/s") : 0.0};
    }
    const Vec2& p = c.pose.position;
    const double m = kWallMargin * r;
    if (p.x() < m || p.x() > config.workspace.width - m || p.y() < m ||
        p.y() > config.workspace.height - m) {
      cube.fail("cube centre (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) +
                ") is not inside the walls (a cube needs cube_radius of room)");
    }
    config.cubes.push_back(c);
  }
  // Overlap check by sweeping along x.
  std::vector<std::size_t> order(config.cubes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const auto x_of = [&](std::size_t i) { return config.cubes[i].pose.position.x(); };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x_of(a) < x_of(b); });
  const double min_distance = kMinCenterDistance * r;
  for (std::size_t k = 0; k < order.size(); ++k) {
    for (std::size_t m = k + 1; m < order.size() && x_of(order[m]) - x_of(order[k]) < min_distance; ++m) {
      const double d = (config.cubes[order[k]].pose.position - config.cubes[order[m]].pose.position).norm();
      if (d < min_distance) {
        const std::size_t i = std::min(order[k], order[m]);
        const std::size_t j = std::max(order[k], order[m]);
        cubes[j].fail("cube overlaps cube " + std::to_string(i) + " (centres " + std::to_string(d / r) +
                      " r_C apart)");
      }
    }
  }
  if (const auto cooldowns = in.find("bond_cooldowns")) {
    const auto n = static_cast<int>(config.cubes.size());
    for (const JsonReader& c : cooldowns->elements()) {
      c.expect_keys({"a", "b", "steps"});
      const BondCooldown cooldown{c.at("a").int32(), c.at("b").int32(), c.at("steps").int32()};
      if (cooldown.a < 0 || cooldown.a >= cooldown.b || cooldown.b >= n) {
        c.fail("expected cube indices a < b below the cube count " + std::to_string(n));
      }
      if (cooldown.steps < 1) c.at("steps").fail("expected at least 1 step");
      if (!config.bond_cooldowns.empty() && std::tie(config.bond_cooldowns.back().a, config.bond_cooldowns.back().b) >=
                                                std::tie(cooldown.a, cooldown.b)) {
        c.fail("cooldowns must be sorted by cube pair, each pair once");
      }
      config.bond_cooldowns.push_back(cooldown);
    }
  }
  return config;
}

Motion motion_from_json(const JsonReader& in) {
  in.expect_keys({}, {"rotate", "pivot_walk", "wait", "elevation"});
  if (in.json().size() != 1) in.fail("a motion is an object with exactly one key");
  if (const auto r = in.find("rotate")) return Rotate{r->number_in(-kMaxAngle, kMaxAngle, "rad")};
  if (const auto w = in.find("wait")) return Wait{w->number_in(0.0, kMaxWait, "s")};
  if (const auto e = in.find("elevation")) return SetElevation{read_elevation(*e)};
  const JsonReader walk = in.at("pivot_walk");
  walk.expect_keys({"alpha", "cycles"});
  const double alpha = walk.at("alpha").number();
  if (alpha == 0.0 || std::abs(alpha) >= kPi) walk.at("alpha").fail("alpha must be non-zero and within (-pi, pi)");
  const int cycles = walk.at("cycles").int32();
  if (cycles < 1 || cycles > kMaxCycles) walk.at("cycles").fail("cycles must be from 1 to " + std::to_string(kMaxCycles));
  return PivotWalk{alpha, cycles};
}

std::vector<Motion> motions_from_json(const JsonReader& in) {
  in.expect_keys({"motions"});
  std::vector<Motion> motions;
  for (const JsonReader& m : in.at("motions").elements()) motions.push_back(motion_from_json(m));
  return motions;
}

Target read_target_file(const std::filesystem::path& path) {
  const nlohmann::json doc = read_json_document(path, {formats::kTarget});
  return target_from_json(JsonReader(doc, path.string()));
}

Configuration read_configuration_file(const std::filesystem::path& path) {
  const nlohmann::json doc = read_json_document(path, {formats::kConfiguration});
  return configuration_from_json(JsonReader(doc, path.string()));
}

std::vector<Motion> read_motions_file(const std::filesystem::path& path) {
  const nlohmann::json doc = read_json_document(path, {formats::kMotions});
  return motions_from_json(JsonReader(doc, path.string()));
}

}  // namespace mmc
